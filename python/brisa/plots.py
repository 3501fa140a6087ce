"""Figures and report of `brisa validate`: reads DIR/validation.json and
writes one PNG per experiment (its panels side by side, drawn like the
paper's figures) and DIR/report.md embedding them.

    python3 -m brisa.plots DIR
"""
from __future__ import annotations

import json
import math
import pathlib
import sys


def _figure(exp: dict, path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = exp["panels"]
    fig = plt.figure(figsize=(max(7.0, 5.2 * len(panels)), 4.6))
    for i, p in enumerate(panels):
        polar = p["kind"] == "polar"
        ax = fig.add_subplot(1, len(panels), i + 1, projection="polar" if polar else None)
        for s in p["series"]:
            x = [math.nan if v is None else v for v in s["x"]]
            y = [math.nan if v is None else v for v in s["y"]]
            if polar:
                ax.plot([math.radians(a) for a in x], y, marker=".", label=s["label"])
            elif p["kind"] == "scatter":
                ax.plot(x, y, marker="o", linestyle="none", label=s["label"])
            else:
                ax.plot(x, y, label=s["label"], linewidth=1.2)
        if polar:
            ax.set_theta_zero_location("N")
            ax.set_theta_direction(-1)
            ax.set_thetamin(0)
            ax.set_thetamax(180)
            ax.set_title(f"{p['title']}\n(radius: {p['y_label']}, angle: {p['x_label']})", fontsize=9)
        else:
            ax.set_xlabel(p["x_label"])
            ax.set_ylabel(p["y_label"])
            ax.set_title(p["title"], fontsize=10)
            ax.grid(True, alpha=0.3)
            if p["kind"] == "xy":
                ax.set_aspect("equal", adjustable="datalim")
        if len(p["series"]) > 1:
            ax.legend(fontsize=7, loc="best")
    fig.suptitle(f"{exp['title']}\n({exp['figure']})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _fmt(v, unit: str = "") -> str:
    text = "n/a" if v is None else f"{v:.4g}" if isinstance(v, float) else str(v)
    return text if unit in ("", "1") or v is None else f"{text} {unit}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def report(out_dir: str) -> pathlib.Path:
    out = pathlib.Path(out_dir)
    data = json.loads((out / "validation.json").read_text())
    checks = data["checks"]
    passed = sum(c["pass"] for c in checks)
    lines = [
        "# Brisa validation report",
        "",
        f"`brisa validate{' --quick' if data['quick'] else ''}` (Brisa {data['brisa_version']}), boat "
        f"`{pathlib.Path(data['boat']).name}`: **{passed} of {len(checks)} checks pass** "
        f"({data['wall_s']:.1f} s). What each experiment does and why: `docs/validation.md`.",
        "",
        "| | check | value | expected | source |",
        "|---|---|---|---|---|",
    ]
    for c in checks:
        lines.append(f"| {'pass' if c['pass'] else '**FAIL**'} | `{c['name']}` | {_fmt(c['value'], c['unit'])} "
                     f"| {_cell(c['expected'])} | {_cell(c['figure'])} |")
    for exp in data["experiments"]:
        png = f"{exp['id']}.png"
        _figure(exp, out / png)
        lines += ["", f"## {exp['title']}", "", f"Reproduces: {exp['figure']}. Scenario: "
                  f"`{pathlib.Path(exp['scenario']).name}`. {'All checks pass.' if exp['passed'] else '**A check fails.**'}",
                  "", f"![{exp['id']}]({png})", ""]
        if exp["values"]:
            lines += ["| quantity | value |", "|---|---|"]
            lines += [f"| {k} | {_fmt(v['value'], v['unit'])} |" for k, v in exp["values"].items()]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 -m brisa.plots DIR (holding validation.json)")
    print(report(sys.argv[1]))
