#!/usr/bin/env python3
"""ctest check of the practical mode's targets on robots it was not tuned on: a seeded sample of
robots drawn from the tuner's documented range (TunerRange in practical_tuning.hpp), every start
family of `compare`, practical against Nav2's graceful controller on the same starts in the same
runs (studies/compare_grid.py).

  check_practical_targets.py COMPARE_GRID COMPARE [--seed S] [--samples N] [--robots K]

For practical, in every cell: every start reached; t90 at most graceful's where graceful reaches
90 % of the starts; excursion at most 1.10; winding at most one turn; every command within the
limits. Under 1 cm / 1 degree measurement noise (disc and lateral starts): the goal held in at
least 99 % of the runs and at most 2 law switches at the 99th percentile.
"""
import argparse
import csv
import os
import random
import subprocess
import sys
import tempfile

# TunerRange (include/unicycle_control/practical_tuning.hpp).
SPEED = (0.15, 3.0)
TURN_RATE = (0.3, 6.0)
ACCELERATION = (0.2, 10.0)
FAMILIES = "disc,near,lateral,far,away"


def log_uniform(gen, lo, hi):
    return lo * (hi / lo) ** gen.random()


def draw_robots(gen, count):
    """count robots, alternating kinematic and dynamic, each value log-uniform over the range
    (m in 5..50 kg and I in 1..15 kg m^2, their F/m and N/I from the range)."""
    robots = []
    for i in range(count):
        v = log_uniform(gen, *SPEED)
        w = log_uniform(gen, *TURN_RATE)
        if i % 2 == 0:
            robots.append(f"k{v:.3g},{w:.3g}")
        else:
            m = log_uniform(gen, 5, 50)
            inertia = log_uniform(gen, 1, 15)
            f = m * log_uniform(gen, *ACCELERATION)
            n = inertia * log_uniform(gen, *ACCELERATION)
            robots.append(f"d{m:.3g},{inertia:.3g},{f:.3g},{n:.3g},{v:.3g},{w:.3g}")
    return robots


def grid(script, compare, robots, families, rate, samples, seed, noise=""):
    out = os.path.join(tempfile.mkdtemp(), "grid.csv")
    cmd = [sys.executable, script, compare, "--robots", ";".join(robots), "--families", families,
           "--rates", rate, "--samples", str(samples), "--seed", str(seed), "--threads", "2",
           "--csv", out]
    if noise:
        cmd += ["--noise", noise]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"compare_grid failed: {' '.join(cmd)}\n{r.stderr}")
    cells = {}
    for row in csv.DictReader(open(out)):
        cells.setdefault((row["robot_name"], row["family"], row["rate"]), {})[
            row["controller"]] = row
    return cells


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("grid")
    ap.add_argument("compare")
    ap.add_argument("--seed", type=int, default=2027)
    ap.add_argument("--samples", type=int, default=30)
    ap.add_argument("--robots", type=int, default=4)
    a = ap.parse_args()
    gen = random.Random(a.seed)
    robots = draw_robots(gen, a.robots)
    print("robots:", " ".join(robots))
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)
            print("FAILED:", what)

    cells = {}
    for i, robot in enumerate(robots):  # each robot at one end of the 20-100 Hz range
        cells.update(grid(a.grid, a.compare, [robot], FAMILIES, "20" if i % 2 == 0 else "100",
                          a.samples, a.seed + i))
    for key, rows in sorted(cells.items()):
        p, g = rows["practical"], rows["graceful"]
        name = " ".join(key)
        check(float(p["reached_pct"]) == 100.0, f"{name}: practical reached {p['reached_pct']}")
        if g["t90"]:
            check(p["t90"] != "" and float(p["t90"]) <= float(g["t90"]),
                  f"{name}: practical t90 {p['t90']} > graceful's {g['t90']}")
        check(float(p["max_excursion_ratio"]) <= 1.10,
              f"{name}: excursion {p['max_excursion_ratio']}")
        check(float(p["max_winding_turns"]) <= 1.0, f"{name}: winding {p['max_winding_turns']}")
        check(float(p["max_command_ratio"]) <= 1.0 + 1e-9,
              f"{name}: command ratio {p['max_command_ratio']}")
        print(f"{name}: practical t90 {p['t90']} (graceful {g['t90'] or '-'}), bound "
              f"{p['t90_bound']}, excursion {p['max_excursion_ratio']}, winding "
              f"{p['max_winding_turns']}")
    noisy = grid(a.grid, a.compare, robots, "disc,lateral", "20", a.samples, a.seed + 100,
                 noise="0.01,1")
    for key, rows in sorted(noisy.items()):
        p = rows["practical"]
        name = " ".join(key) + " noise 0.01,1"
        check(float(p["held_pct"]) >= 99.0, f"{name}: held {p['held_pct']}")
        check(float(p["switches_p99"]) <= 2, f"{name}: switches p99 {p['switches_p99']}")
    check(len(cells) == a.robots * 5 and len(noisy) == a.robots * 2,
          f"{len(cells)} and {len(noisy)} cells")
    print(f"{len(failures)} failed" if failures else "all practical targets met")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
