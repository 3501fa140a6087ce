"""Figures and report of a `brisa mission` run: python3 -m brisa.mission_report DIR.

Reads DIR/mission.json and DIR/<controller>.csv; writes trajectories.png
(paper Fig. 27), timeseries.png (surge, rudder, boom, propeller against
time, Fig. 28), points_of_sail.png (Fig. 29), report.md and a
self-contained report.html with the figures embedded.
"""
import base64
import csv
import html
import json
import os
import sys

POINTS = ["in_irons", "close_hauled", "close_reach", "beam_reach", "broad_reach", "running"]
STYLE = {"pid": dict(color="tab:blue"), "ppo": dict(color="tab:orange"), "sac": dict(color="tab:green", ls=":")}


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = {k: [] for k in rows[0]} if rows else {}
    for r in rows:
        for k, v in r.items():
            out[k].append(v if k == "point_of_sail" else float(v))
    return out


def style(name, i):
    return STYLE.get(name, dict(color=f"C{i + 3}"))


def figures(run_dir, mission, series):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    wps = mission["waypoints_ne"]
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    for i, (name, s) in enumerate(series.items()):
        ax.plot(s["east_m"], s["north_m"], label=name, **style(name, i))
    ax.plot([p[1] for p in wps], [p[0] for p in wps], "k^", ms=8, label="waypoints")
    for k, p in enumerate(wps):
        ax.annotate(f"W{k + 1}", (p[1], p[0]), textcoords="offset points", xytext=(6, 6))
        ax.add_patch(plt.Circle((p[1], p[0]), mission["tolerance_m"], fill=False, ls="--", color="gray"))
    ax.plot(*mission["start_ne"][::-1], "ks", label="start")
    # Wind arrow: the wind blows toward from_deg + 180 (compass, north up).
    import math

    to = math.radians(mission["wind"]["from_deg"] + 180.0)
    x0, y0 = min(p[1] for p in wps) - 20, max(p[0] for p in wps) + 10
    ax.annotate("", xy=(x0 + 30 * math.sin(to), y0 + 30 * math.cos(to)), xytext=(x0, y0),
                arrowprops=dict(arrowstyle="->", lw=2, color="tab:red"))
    ax.text(x0, y0 + 6, f"wind {mission['wind']['speed_mps']:.2f} m/s", color="tab:red")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", framealpha=0.8)
    ax.set_title("Trajectories (cf. paper Fig. 27)")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "trajectories.png"), dpi=110)
    plt.close(fig)

    panels = [("surge_mps", "surge [m/s]"), ("rudder_deg", "rudder [deg]"), ("boom_deg", "boom [deg]"),
              ("propeller", "propeller level")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 9), sharex=True)
    for a, (key, label) in zip(axes, panels):
        for i, (name, s) in enumerate(series.items()):
            a.plot(s["t_s"], s[key], label=name, lw=1.2, **style(name, i))
        a.set_ylabel(label)
        a.grid(alpha=0.3)
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title("Mission data (cf. paper Fig. 28)")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "timeseries.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 3.2))
    for i, (name, s) in enumerate(series.items()):
        ax.step(s["t_s"], [POINTS.index(p) for p in s["point_of_sail"]], where="post", label=name, **style(name, i))
    ax.set_yticks(range(len(POINTS)))
    ax.set_yticklabels([p.replace("_", " ") for p in POINTS])
    ax.set_xlabel("time [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    ax.set_title("Points of sail (cf. paper Fig. 29)")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "points_of_sail.png"), dpi=110)
    plt.close(fig)
    return ["trajectories.png", "timeseries.png", "points_of_sail.png"]


def table(mission):
    cs = mission["controllers"]
    names = list(cs)
    rows = [("waypoints reached", lambda c: f"{c['waypoints_reached']} / {c['waypoints']}"),
            ("total time [s]", lambda c: f"{c['total_time_s']:.1f}"),
            ("distance sailed [m]", lambda c: f"{c['distance_m']:.1f}"),
            ("propeller energy [J]", lambda c: f"{c['propeller_energy_j']:.0f}"),
            ("propeller on [s]", lambda c: f"{c['propeller_on_s']:.1f}"),
            ("ended by", lambda c: c["stop_reason"])]
    for k in range(max(len(c["leg_times_s"]) for c in cs.values()) if cs else 0):
        rows.append((f"leg {k + 1} [s]", lambda c, k=k: f"{c['leg_times_s'][k]:.1f}" if k < len(c["leg_times_s"]) else "-"))
    for p in POINTS:
        rows.append((f"{p.replace('_', ' ')}: time [s] / mean surge [m/s]",
                     lambda c, p=p: f"{c['time_by_point_of_sail_s'][p]:.0f} / {c['mean_surge_by_point_of_sail_mps'][p]:.2f}"))
    return names, [(label, [fn(cs[n]) for n in names]) for label, fn in rows]


def report(run_dir):
    with open(os.path.join(run_dir, "mission.json")) as f:
        mission = json.load(f)
    series = {n: read_series(os.path.join(run_dir, c["series"])) for n, c in mission["controllers"].items()}
    pngs = figures(run_dir, mission, series)
    names, rows = table(mission)
    title = f"Mission: {os.path.basename(mission['scenario'])} (seed {mission['seed']})"
    md = [f"# {title}", "", "Written by `brisa mission` (docs/mission.md).", "",
          "| | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    md += [f"| {label} | " + " | ".join(vals) + " |" for label, vals in rows]
    md += [""] + [f"![{p}]({p})" for p in pngs]
    with open(os.path.join(run_dir, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    cells = "".join(f"<tr><th>{html.escape(label)}</th>" + "".join(f"<td>{html.escape(v)}</td>" for v in vals) + "</tr>"
                    for label, vals in rows)
    imgs = ""
    for p in pngs:
        with open(os.path.join(run_dir, p), "rb") as f:
            imgs += f'<p><img alt="{p}" src="data:image/png;base64,{base64.b64encode(f.read()).decode()}"></p>\n'
    page = (f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th{text-align:left}img{max-width:100%}</style>"
            f"</head><body><h1>{html.escape(title)}</h1><p>Written by <code>brisa mission</code>.</p>"
            f"<table><tr><th></th>{''.join(f'<th>{html.escape(n)}</th>' for n in names)}</tr>{cells}</table>"
            f"{imgs}</body></html>\n")
    with open(os.path.join(run_dir, "report.html"), "w") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 -m brisa.mission_report RUN_DIR")
    report(sys.argv[1])
