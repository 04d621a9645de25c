#!/usr/bin/python3
"""Figure of studies/dock: the approaches, lateral error against the distance to the dock, for
each controller on each robot, forwards, the dock seen at 10 Hz, 100 ms late, with noise.

  plot_dock.py DOCK OUTPUT.png [--samples N] [--seed S]

DOCK is the built `dock` program; it is run with --paths. Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import os
import subprocess
import tempfile
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CONTROLLERS = ["practical", "paper", "opennav"]
ROBOTS = ["kinematic", "dynamic"]
COLOURS = {"practical": "tab:blue", "paper": "tab:orange", "opennav": "tab:green"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dock")
    ap.add_argument("output")
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    paths = defaultdict(lambda: defaultdict(list))
    with tempfile.TemporaryDirectory() as tmp:
        csv_path = os.path.join(tmp, "paths.csv")
        subprocess.run([args.dock, "--samples", str(args.samples), "--seed", str(args.seed),
                        "--directions", "forward", "--perception", "10:0.1",
                        "--controllers", ",".join(CONTROLLERS), "--paths", csv_path,
                        "--path-runs", str(args.samples)], check=True,
                       stdout=subprocess.DEVNULL)
        for row in csv.DictReader(open(csv_path)):
            paths[(row["robot"], row["controller"])][row["index"]].append(
                (-float(row["x"]), 1e3 * float(row["y"])))
    fig, axes = plt.subplots(len(ROBOTS), len(CONTROLLERS), figsize=(13, 7), sharex=True,
                             sharey=True)
    for i, robot in enumerate(ROBOTS):
        for j, controller in enumerate(CONTROLLERS):
            ax = axes[i][j]
            for run in paths[(robot, controller)].values():
                ax.plot([p[0] for p in run], [p[1] for p in run], color=COLOURS[controller],
                        lw=0.7, alpha=0.6)
            ax.axhspan(-5, 5, color="0.85", zorder=0)  # the dock's 5 mm
            ax.axvline(0.0, color="k", lw=0.8)  # the dock's face
            ax.axvline(0.2, color="0.5", lw=0.6, ls=":")
            ax.set_xlim(2.1, -0.05)
            ax.set_ylim(-60, 60)
            ax.set_title(f"{controller}, {robot} robot", fontsize=10)
            if i == len(ROBOTS) - 1:
                ax.set_xlabel("distance in front of the dock along its axis [m]")
            if j == 0:
                ax.set_ylabel("lateral error [mm]")
    fig.suptitle(f"Docking forwards, {args.samples} staging starts (seed {args.seed}), dock seen "
                 "at 10 Hz, 100 ms late, sigma 2 mm + 1 % of the distance; grey: the dock's 5 mm")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)


if __name__ == "__main__":
    main()
