#!/usr/bin/env python3
"""The comparison grid: `compare` on every robot, start family and control rate of the practical
mode's targets, practical against graceful (and whatever --controllers names), one Markdown table
row per cell and controller, with t90 over the rotate-drive-rotate bound.

  compare_grid.py COMPARE [--samples N] [--seed S] [--controllers a,b] [--rates 20,100]
                  [--families disc,near,lateral,far,away] [--robots k1,k2,...] [--noise SXY,STH]
                  [--out FILE.md] [--csv FILE.csv]

Robots: kinematic |v|,|w| (0.22,2.84) (1,2) (2,4) (1,0.3); dynamic (m 10, I 15, |F|,|N| <= 20)
and (m 50, I 5, |F| <= 100, |N| <= 10), both keeping to 1 m/s and 2 rad/s. --robots also takes
any robot by the same spelling: kV,W (kinematic, |v|, |w|) or dM,I,F,N[,V,W] (dynamic: m, I,
|F|, |N|, and the |v|, |w| it keeps to, default 1,2).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

ROBOTS = ["k0.22,2.84", "k1,2", "k2,4", "k1,0.3", "d10,15,20,20", "d50,5,100,10"]


def robot_flags(name):
    """compare's flags for a robot named kV,W or dM,I,F,N[,V,W]; None if it is neither."""
    if len(name) < 2:
        return None
    try:
        values = [float(v) for v in name[1:].split(",")]
    except ValueError:
        return None
    text = name[1:].split(",")
    if name[0] == "k" and len(values) == 2:
        return ["--robot", "kinematic", "--limits", ",".join(text)]
    if name[0] == "d" and len(values) in (4, 6):
        flags = ["--robot", "dynamic", "--mass", text[0], "--inertia", text[1], "--limits",
                 ",".join(text[2:4])]
        return flags + (["--speeds", ",".join(text[4:6])] if len(values) == 6 else [])
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("compare")
    ap.add_argument("--samples", default="1000")
    ap.add_argument("--seed", default="1")
    ap.add_argument("--controllers", default="practical,graceful")
    ap.add_argument("--rates", default="20,100")
    ap.add_argument("--families", default="disc,near,lateral,far,away")
    ap.add_argument("--robots", default=";".join(ROBOTS),
                    help="';'-separated robots, kV,W or dM,I,F,N[,V,W] (default: " +
                    " ".join(ROBOTS) + ")")
    ap.add_argument("--noise", default="")
    ap.add_argument("--threads", default="")
    ap.add_argument("--out", default="")
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    robots = a.robots.split(";")
    for r in robots:
        if robot_flags(r) is None:
            ap.error(f"--robots: '{r}' is neither kV,W nor dM,I,F,N[,V,W]")
    rows = []
    summary = os.path.join(tempfile.mkdtemp(), "summary.csv")
    for robot in robots:
        for family in a.families.split(","):
            for rate in a.rates.split(","):
                cmd = [a.compare, *robot_flags(robot), "--starts", family, "--rate", rate,
                       "--samples", a.samples, "--seed", a.seed, "--controllers", a.controllers,
                       "--progress", "off", "--summary", summary]
                if a.noise:
                    cmd += ["--noise", a.noise]
                if a.threads:
                    cmd += ["--threads", a.threads]
                out = subprocess.run(cmd, capture_output=True, text=True)
                if out.returncode != 0:
                    sys.exit(f"compare failed: {' '.join(cmd)}\n{out.stderr}")
                with open(summary) as f:
                    cell = list(csv.DictReader(f))
                for row in cell:
                    row.update(robot_name=robot, family=family, rate=rate)
                    rows.append(row)
                    print(f"{robot:14s} {family:8s} {rate:>4s} Hz {row['controller']:10s} "
                          f"reached {row['reached_pct']:>5s} t90 {row['t90']:>6s} "
                          f"bound {row['t90_bound']:>6s} ratio {row['t90_over_bound']:>5s} "
                          f"exc {row['max_excursion_ratio']} wind {row['max_winding_turns']} "
                          f"sw {row['switches_p99']} held {row['held_pct']} "
                          f"cmd {row['max_command_ratio']}", flush=True)
    cols = ["robot_name", "family", "rate", "controller", "reached_pct", "t90", "t90_bound",
            "t90_over_bound", "max_excursion_ratio", "max_winding_turns", "switches_p99",
            "held_pct", "max_command_ratio"]
    md = ["| robot | starts | Hz | controller | reached % | t90 [s] | t90_bound [s] | t90 / bound "
          "| excursion | winding | switches p99 | held % | max command / limit |",
          "|" + "---|" * len(cols)]
    for row in rows:
        md.append("| " + " | ".join(row[c] for c in cols) + " |")
    if a.out:
        with open(a.out, "w") as f:
            f.write("\n".join(md) + "\n")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
