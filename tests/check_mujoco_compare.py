#!/usr/bin/env python3
"""ctest check of `compare --plant mujoco` (studies/compare.cpp, studies/mujoco/): the practical
dynamic controller, its m and I identified on the MuJoCo robot by compare itself, from seeded
starts in a 5 m disc (a seed the docs do not use).

  check_mujoco_compare.py COMPARE [--seed S] [--samples N]

The practical mode's guarantees on a plant it was not derived for: every run held near the goal
(within 3 cm and 3 degrees over the last 10 s), the excursion at most 1.1 of the start distance,
every command within the robot's limits; the identified mass between the chassis' rigid-body
mass and that plus twice it (the wheels' spin inertia adds to it, nothing takes away); the summary
and the per-run CSV carry the plant's columns (wheel slip, saturation) with values in range.
With the disturbance observer on (--observer 1), every run reaches the goal (within 1 cm and 1
degree from some time on), which friction keeps proportional tracking from.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("compare")
    ap.add_argument("--seed", type=int, default=2027)
    ap.add_argument("--samples", type=int, default=8)
    args = ap.parse_args()
    failures = []

    def need(ok, what):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        summary = os.path.join(tmp, "summary.csv")
        runs = os.path.join(tmp, "runs.csv")
        out = subprocess.run(
            [args.compare, "--robot", "dynamic", "--plant", "mujoco", "--samples",
             str(args.samples), "--seed", str(args.seed), "--starts", "disc", "--radius", "0,5",
             "--controllers", "practical", "--threads", "2", "--summary", summary, "--csv", runs],
            check=True, stdout=subprocess.PIPE, text=True).stdout
        rows = list(csv.DictReader(open(summary)))
        per_run = list(csv.DictReader(open(runs)))
        observed = os.path.join(tmp, "observed.csv")
        subprocess.run(
            [args.compare, "--robot", "dynamic", "--plant", "mujoco", "--samples",
             str(args.samples), "--seed", str(args.seed), "--starts", "disc", "--radius", "0,5",
             "--controllers", "practical", "--observer", "1", "--threads", "2",
             "--summary", observed],
            check=True, stdout=subprocess.DEVNULL)
        with_observer = list(csv.DictReader(open(observed)))
        # --summarize on the plant's per-run CSV (its extra columns too) gives the run's own
        # summary, byte for byte (the saturation share summed as the CSV holds it).
        again = os.path.join(tmp, "summarized.csv")
        subprocess.run(
            [args.compare, "--robot", "dynamic", "--plant", "mujoco", "--samples",
             str(args.samples), "--seed", str(args.seed), "--starts", "disc", "--radius", "0,5",
             "--controllers", "practical", "--summarize", runs, "--summary", again],
            check=True, stdout=subprocess.DEVNULL)
        summarized_equal = open(again, "rb").read() == open(summary, "rb").read()
    m = re.search(r"identified on \S+: m ([0-9.]+) kg", out)
    need(m is not None, "no identification line in the output")
    if m:
        mass = float(m.group(1))
        need(12.2 <= mass <= 24.4, f"identified m {mass} kg outside [12.2, 24.4]")
    need(len(rows) == 1 and rows[0]["controller"] == "practical", f"summary rows {rows}")
    for r in rows:
        need(float(r["held_pct"]) == 100.0, f"held {r['held_pct']} %")
        need(float(r["max_excursion_ratio"]) <= 1.1, f"excursion {r['max_excursion_ratio']}")
        need(float(r["max_command_ratio"]) <= 1.0 + 1e-9, f"command {r['max_command_ratio']}")
        need(0 <= float(r["saturated_pct"]) <= 100, f"saturated {r['saturated_pct']}")
        need(0 <= float(r["wheel_slip_max"]) < 1, f"wheel slip {r['wheel_slip_max']} m/s")
    need(len(per_run) == args.samples, f"{len(per_run)} runs in the CSV")
    # With the disturbance observer the friction no longer stops it short: every run reaches.
    for r in with_observer:
        need(float(r["reached_pct"]) == 100.0, f"with --observer 1: reached {r['reached_pct']} %")
        need(float(r["held_pct"]) == 100.0, f"with --observer 1: held {r['held_pct']} %")
        need(float(r["max_command_ratio"]) <= 1.0 + 1e-9,
             f"with --observer 1: command {r['max_command_ratio']}")
    need(summarized_equal, "--summarize of the plant's per-run CSV differs from its summary")
    for r in per_run:
        need("wheel_slip" in r and "saturated_pct" in r, "per-run plant columns missing")
        break
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("all mujoco compare checks passed")


if __name__ == "__main__":
    main()
