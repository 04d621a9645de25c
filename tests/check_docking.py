#!/usr/bin/env python3
"""ctest check of docking (studies/dock.cpp): the library's DockingLoop in the practical mode
from seeded staging starts (a seed the docs do not use), both robots, both directions, with the
dock seen exactly and at 10 Hz, 100 ms late, with distance-growing noise.

  check_docking.py DOCK [--seed S] [--samples N]

In every cell: every run docked within the dock's tolerance (5 mm sideways, 1 cm along, 1 degree,
at rest, never more than 1 cm past the dock); straight in: p99 of the lateral error 0.2 m before
the dock at most 1 cm; the contact speed at most 0.05 m/s; with exact perception the lateral error
at rest p99 at most 3 mm, and at 10 Hz / 100 ms at most the noise's sigma at the dock (the study's
2 mm + 1 % of the distance, at 0 m: 2 mm). opennav_docking runs on the same starts; its rows must
be there.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

NOISE_SIGMA_AT_DOCK_MM = 2.0  # studies/dock.cpp: Perception::position_sigma(0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dock")
    ap.add_argument("--seed", type=int, default=2027)
    ap.add_argument("--samples", type=int, default=200)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        summary = os.path.join(tmp, "summary.csv")
        subprocess.run([args.dock, "--samples", str(args.samples), "--seed", str(args.seed),
                        "--threads", "2", "--perception", "perfect,10:0.1",
                        "--controllers", "practical,opennav", "--summary", summary],
                       check=True, stdout=subprocess.DEVNULL)
        rows = list(csv.DictReader(open(summary)))
    failures = []
    cells = 0
    for r in rows:
        name = f"{r['robot']} {r['direction']} {r['perception']} {r['controller']}"
        if r["controller"] != "practical":
            continue
        cells += 1
        def need(ok, what):
            if not ok:
                failures.append(f"{name}: {what}")
        need(float(r["success_pct"]) == 100.0, f"success {r['success_pct']} % ({r['failures']})")
        need(float(r["lateral_020_p99_mm"]) <= 10.0,
             f"lateral 0.2 m before the dock p99 {r['lateral_020_p99_mm']} mm > 10")
        need(r["contact_speed_max"] != "" and float(r["contact_speed_max"]) <= 0.05,
             f"contact speed {r['contact_speed_max']} m/s > 0.05")
        if r["perception"] == "perfect":
            need(float(r["lateral_docked_p99_mm"]) <= 3.0,
                 f"lateral docked p99 {r['lateral_docked_p99_mm']} mm > 3")
        else:
            need(float(r["lateral_docked_p99_mm"]) <= NOISE_SIGMA_AT_DOCK_MM,
                 f"lateral docked p99 {r['lateral_docked_p99_mm']} mm > the noise's sigma at "
                 f"the dock, {NOISE_SIGMA_AT_DOCK_MM} mm")
    need_cells = 2 * 2 * 2
    if cells != need_cells:
        failures.append(f"{cells} practical cells, expected {need_cells}")
    if sum(r["controller"] == "opennav" for r in rows) != need_cells:
        failures.append("opennav's rows missing")
    for f in failures:
        print("FAILED:", f)
    if failures:
        sys.exit(1)
    print(f"all docking checks passed ({cells} cells, {args.samples} starts each, seed {args.seed})")


if __name__ == "__main__":
    main()
