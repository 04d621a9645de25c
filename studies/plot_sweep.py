#!/usr/bin/python3
"""Render a sweep's outcome over the start positions: settling time and switch count.

usage: plot_sweep.py SWEEP.csv OUTPUT.png [TITLE]

SWEEP.csv is written by `sweep run` (or `sweep merge`). With several headings per position the
map shows, per position, the worst (largest) settling time and switch count over the headings.
Runs that never reach the goal are drawn in grey. Needs matplotlib (Debian: python3-matplotlib).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rows")
    cells = {}
    for r in rows:
        key = (float(r["x0"]), float(r["y0"]))
        settle = float(r["settling_time"]) if r["reached"] == "1" else math.inf
        worst = cells.get(key, (-math.inf, -1))
        cells[key] = (max(worst[0], settle), max(worst[1], int(r["switches"])))
    xs = sorted({k[0] for k in cells})
    ys = sorted({k[1] for k in cells})
    grid = len(xs) * len(ys) == len(cells)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    settle_cmap = plt.get_cmap("viridis").copy()
    settle_cmap.set_bad("lightgrey")
    for ax, index, label, cmap in ((axes[0], 0, "settling time [s]", settle_cmap),
                                   (axes[1], 1, "law switches", plt.get_cmap("magma"))):
        if grid:
            z = np.full((len(ys), len(xs)), np.nan)
            for (x, y), value in cells.items():
                v = value[index]
                z[ys.index(y), xs.index(x)] = np.nan if math.isinf(v) else v
            mesh = ax.pcolormesh(xs, ys, np.ma.masked_invalid(z), shading="nearest", cmap=cmap)
        else:
            pts = [(x, y, v[index]) for (x, y), v in cells.items() if not math.isinf(v[index])]
            lost = [(x, y) for (x, y), v in cells.items() if math.isinf(v[index])]
            mesh = ax.scatter([p[0] for p in pts], [p[1] for p in pts], c=[p[2] for p in pts],
                              s=8, cmap=cmap)
            if lost:
                ax.scatter([p[0] for p in lost], [p[1] for p in lost], c="lightgrey", s=8,
                           label="not reached")
                ax.legend(loc="upper right")
        fig.colorbar(mesh, ax=ax, label=label)
        ax.plot(0, 0, "r*", markersize=12)
        ax.set_xlabel("start x [m]")
        ax.set_ylabel("start y [m]")
        ax.set_aspect("equal")
        ax.set_title(label + (" (grey: goal not reached)" if index == 0 else ""))
    reached = sum(1 for r in rows if r["reached"] == "1")
    title = sys.argv[3] if len(sys.argv) == 4 else "sweep"
    fig.suptitle(f"{title}: {len(rows)} runs, {reached} reached the goal (1 cm, 1°)")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(sys.argv[2], dpi=110)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
