#!/usr/bin/env python3
"""ctest check of the robustness study's nominal scenario as a property, not a figure:

  check_robustness.py ROBUSTNESS_BINARY WORK_DIR SEED [SEED...]

For each seed: 1000 starts, exact model, 100 Hz. Each controller reaches the goal in at least
97 % of the runs, and every failure is explained by its cause (docs/derivations.md, and
docs/reliability.md, Robustness figures): the run started in the switching set D_eta_bar, |eta| >= 3, where
the singularity law acts first. The start's eta is computed here from the CSV's start pose by
(2), (3) in plain Python, not by the library.
"""
import csv
import math
import os
import subprocess
import sys

ETA_BAR = 3.0  # robustness uses Table 1 gains and eta_bar = 3
MIN_REACHED = 97.0


def start_eta(row):
    x, y, theta = float(row["x0"]), float(row["y0"]), float(row["theta0"])
    z2 = x * math.cos(theta) + y * math.sin(theta)
    z3 = x * math.sin(theta) - y * math.cos(theta)
    x1, x2 = theta, z2
    x3 = -2 * z3 + x1 * x2
    r = math.hypot(x1, x2)
    return abs(x3) / r if r > 0 else math.inf


def main():
    binary, work, seeds = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(work, exist_ok=True)
    failures = []
    for seed in seeds:
        path = os.path.join(work, f"nominal-{seed}.csv")
        result = subprocess.run([binary, "--scenario", "nominal", "--samples", "1000", "--seed",
                                 seed, "--csv", path], capture_output=True, text=True)
        if result.returncode != 0:
            failures.append(f"seed {seed}: exit {result.returncode}: {result.stderr}")
            continue
        rows = list(csv.DictReader(open(path)))
        for controller in ("kinematic", "dynamic"):
            runs = [r for r in rows if r["controller"] == controller]
            missed = [r for r in runs if r["reached"] != "1"]
            unexplained = [r for r in missed if start_eta(r) < ETA_BAR]
            reached = 100.0 * (len(runs) - len(missed)) / len(runs)
            singular = sum(start_eta(r) >= ETA_BAR for r in runs)
            print(f"seed {seed} {controller}: {len(runs)} runs, reached {reached:.1f} %, "
                  f"{len(missed)} missed, all from the {singular} starts in D_eta_bar: "
                  f"{'yes' if not unexplained else 'NO'}")
            if len(runs) != 1000:
                failures.append(f"seed {seed} {controller}: {len(runs)} rows")
            if reached < MIN_REACHED:
                failures.append(f"seed {seed} {controller}: reached {reached:.1f} % < {MIN_REACHED}")
            for r in unexplained:
                failures.append(f"seed {seed} {controller}: run {r['index']} missed from an "
                                f"invariant start (eta {start_eta(r):.3g})")
    for f in failures:
        print("FAILED:", f)
    print(f"{len(failures)} failed" if failures else "all robustness checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
