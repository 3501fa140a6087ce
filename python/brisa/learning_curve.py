"""Learning curve of a `brisa train` run: python3 -m brisa.learning_curve DIR.

Reads DIR/monitor.csv (one row per episode: r, l, t, is_success) and writes
DIR/learning_curve.png: episode return and success rate (rolling means over
100 episodes) against env steps (cumulative episode lengths).
"""
import csv
import sys


def read_monitor(path):
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    rows = list(csv.DictReader(lines))
    return ([float(r["r"]) for r in rows], [int(r["l"]) for r in rows], [float(r["is_success"]) for r in rows])


def rolling(values, window=100):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def plot(run_dir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    returns, lengths, success = read_monitor(f"{run_dir}/monitor.csv")
    steps, s = [], 0
    for n in lengths:
        s += n
        steps.append(s)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    ax[0].plot(steps, returns, ".", ms=2, alpha=0.25, color="tab:blue", label="episode")
    ax[0].plot(steps, rolling(returns), color="tab:blue", label="mean of 100")
    ax[0].set_xlabel("env steps")
    ax[0].set_ylabel("episode return")
    ax[0].legend(loc="lower right")
    ax[1].plot(steps, [100 * x for x in rolling(success)], color="tab:green")
    ax[1].set_xlabel("env steps")
    ax[1].set_ylabel("success rate, mean of 100 [%]")
    ax[1].set_ylim(-2, 102)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle(run_dir)
    fig.tight_layout()
    fig.savefig(f"{run_dir}/learning_curve.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 -m brisa.learning_curve RUN_DIR")
    plot(sys.argv[1])
