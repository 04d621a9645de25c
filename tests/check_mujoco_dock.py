#!/usr/bin/env python3
"""ctest check of `dock --plant mujoco` (studies/dock.cpp, studies/mujoco/): the practical
dynamic controller docking the MuJoCo robot, its m and I identified by dock itself, from seeded
staging starts (a seed the docs do not use), forwards and backwards, perception perfect.

  check_mujoco_dock.py DOCK [--seed S] [--samples N]

With the disturbance observer (--observer 1) every run docks within the dock's tolerance
(lateral 5 mm, along 1 cm, 1 degree, at rest), and at contact the lateral error is within the
target for perfect perception (p99 <= 3 mm); the contact is slow (at most the docking loop's
contact speed, 0.05 m/s, with margin for the braking). --plant with a velocity-driven robot is
refused by name.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dock")
    ap.add_argument("--seed", type=int, default=2027)
    ap.add_argument("--samples", type=int, default=4)
    args = ap.parse_args()
    failures = []

    def need(ok, what):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        summary = os.path.join(tmp, "summary.csv")
        out = subprocess.run(
            [args.dock, "--plant", "mujoco", "--robots", "dynamic", "--controllers", "practical",
             "--samples", str(args.samples), "--seed", str(args.seed), "--perception", "perfect",
             "--observer", "1", "--duration", "60", "--threads", "2", "--summary", summary],
            check=True, stdout=subprocess.PIPE, text=True).stdout
        rows = list(csv.DictReader(open(summary)))
        refused = subprocess.run(
            [args.dock, "--plant", "mujoco", "--robots", "kinematic", "--samples", "1"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    need("identified on" in out, "no identification line in the output")
    need(sorted(r["direction"] for r in rows) == ["backward", "forward"], f"rows {rows}")
    for r in rows:
        d = r["direction"]
        need(int(r["samples"]) == args.samples, f"{d}: {r['samples']} samples")
        need(float(r["success_pct"]) == 100.0, f"{d}: success {r['success_pct']} % "
             f"(failures {r.get('failures')})")
        need(r["lateral_1cm_p99_mm"] != "" and float(r["lateral_1cm_p99_mm"]) <= 3.0,
             f"{d}: lateral p99 at 1 cm {r['lateral_1cm_p99_mm']} mm")
        need(r["contact_speed_max"] != "" and float(r["contact_speed_max"]) <= 0.06,
             f"{d}: contact speed {r['contact_speed_max']} m/s")
    need(refused.returncode != 0 and "--plant" in refused.stdout,
         f"--plant with a kinematic robot: exit {refused.returncode}, {refused.stdout!r}")
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("all mujoco dock checks passed")


if __name__ == "__main__":
    main()
