#!/usr/bin/python3
"""Figures of studies/compare: the fraction of starts that have reached the goal (and stay) by
time t, per controller, and the paths of each controller's three worst runs.

  plot_compare.py RUNS.csv PATHS.csv OUTPUT.png [TITLE]

RUNS.csv is `compare --csv`, PATHS.csv `compare --paths`. Needs Debian's python3-matplotlib.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    runs_path, paths_path, output = sys.argv[1:4]
    title = sys.argv[4] if len(sys.argv) > 4 else ""
    reach = defaultdict(list)
    count = defaultdict(int)
    order = []
    for row in csv.DictReader(open(runs_path)):
        c = row["controller"]
        if c not in order:
            order.append(c)
        count[c] += 1
        if row["reached"] == "1":
            reach[c].append(float(row["reach_time"]))
    paths = defaultdict(lambda: defaultdict(list))
    for row in csv.DictReader(open(paths_path)):
        paths[row["controller"]][row["index"]].append((float(row["x"]), float(row["y"])))

    fig, axes = plt.subplots(1, 1 + len(order), figsize=(4.2 * (1 + len(order)), 4.2))
    ax = axes[0]
    for c in order:
        times = sorted(reach[c])
        xs = [0.0] + [t for t in times for _ in (0, 1)]
        ys = [0.0] + [v for i in range(len(times)) for v in (i / count[c], (i + 1) / count[c])]
        ax.plot(xs, ys, label=f"{c} ({100 * len(times) / count[c]:.1f} %)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fraction reached (1 cm, 1 deg, to the end)")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(title)
    for ax, c in zip(axes[1:], order):
        for index, points in paths[c].items():
            xs, ys = zip(*points)
            ax.plot(xs, ys, lw=0.8, label=f"start {index}")
            ax.plot(xs[0], ys[0], "o", ms=3, color=ax.lines[-1].get_color())
        ax.plot(0, 0, "k*", ms=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"{c}: three worst runs")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(output, dpi=90)
    print(f"wrote {output}")


if __name__ == "__main__":
    sys.exit(main())
