#!/usr/bin/env python3
"""ctest check of studies/compare: the summary has exactly the documented columns and one row
per controller, with values in their ranges; shards merged by `sweep merge` equal the unsharded
per-run CSV byte for byte; bad flags exit 2 naming the flag and write nothing.

  check_compare.py COMPARE SWEEP WORK_DIR
"""
import csv
import os
import subprocess
import sys

COLUMNS = ("robot,controller,samples,reached_pct,t50,t90,max_excursion_ratio,max_turn_rate,"
           "max_winding_turns,switches_p99,final_error_p90,held_pct,t90_bound,t90_over_bound,"
           "max_command_ratio").split(",")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED:", what)


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def main():
    compare, sweep, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    path = lambda name: os.path.join(work, name)
    for robot, controllers in (("kinematic", ["practical", "paper", "graceful", "polar"]),
                               ("dynamic", ["practical", "paper", "paper-tracked", "graceful",
                                            "polar"])):
        summary, runs = path(f"{robot}-summary.csv"), path(f"{robot}-runs.csv")
        paths = path(f"{robot}-paths.csv")
        r = run(compare, "--robot", robot, "--samples", "24", "--duration", "20", "--threads", "2",
                "--progress", "off", "--summary", summary, "--csv", runs, "--paths", paths)
        check(r.returncode == 0, f"{robot}: exit {r.returncode}: {r.stderr}")
        with open(summary) as f:
            header = f.readline().strip().split(",")
            rows = list(csv.DictReader(f, fieldnames=header))
        check(header == COLUMNS, f"{robot}: summary columns {header}")
        check([row["controller"] for row in rows] == controllers, f"{robot}: rows {rows}")
        for row in rows:
            check(row["robot"] == robot and row["samples"] == "24", f"{robot}: {row}")
            check(0 <= float(row["reached_pct"]) <= 100, f"{robot}: reached_pct {row}")
            check(0 <= float(row["held_pct"]) <= 100, f"{robot}: held_pct {row}")
            check(float(row["max_excursion_ratio"]) >= 0, f"{robot}: excursion {row}")
            # t50 and t90 are empty exactly when too few runs reached.
            reached = float(row["reached_pct"])
            check((row["t90"] == "") == (reached < 90), f"{robot}: t90 vs reached {row}")
            check((row["t50"] == "") == (reached < 50), f"{robot}: t50 vs reached {row}")
            check(float(row["t90_bound"]) > 0, f"{robot}: t90_bound {row}")
            if row["t90"]:
                check(abs(float(row["t90_over_bound"]) * float(row["t90_bound"]) -
                          float(row["t90"])) <= 0.01 * float(row["t90"]) + 0.01,
                      f"{robot}: t90_over_bound {row}")
            if row["controller"] == "practical":
                check(float(row["max_command_ratio"]) <= 1.0, f"{robot}: practical over limits")
        # --paths: each controller's three worst runs, from t = 0 at 10 Hz.
        traced = {}
        for row in csv.DictReader(open(paths)):
            traced.setdefault(row["controller"], set()).add(row["index"])
        check({c: len(i) for c, i in traced.items()} == {c: 3 for c in controllers},
              f"{robot}: paths {traced}")
        with open(runs) as f:
            lines = f.read().strip().split("\n")
        check(len(lines) == 1 + 24 * len(controllers), f"{robot}: {len(lines)} run rows")
        # Shards merged equal the whole, byte for byte.
        shards = []
        for i in range(3):
            shard = path(f"{robot}-shard{i}.csv")
            r = run(compare, "--robot", robot, "--samples", "24", "--duration", "20", "--shard",
                    f"{i}/3", "--threads", "1", "--progress", "off", "--csv", shard)
            check(r.returncode == 0, f"{robot} shard {i}: exit {r.returncode}")
            shards.append(shard)
        merged = path(f"{robot}-merged.csv")
        r = run(sweep, "merge", merged, *shards)
        check(r.returncode == 0, f"{robot}: merge exit {r.returncode}: {r.stderr}")
        check(open(merged, "rb").read() == open(runs, "rb").read(), f"{robot}: merged != whole")
        # --summarize: the merged runs' summary and table are the whole run's, byte for byte.
        again = path(f"{robot}-summarized.csv")
        r = run(compare, "--robot", robot, "--samples", "24", "--duration", "20",
                "--progress", "off", "--summarize", merged, "--summary", again)
        check(r.returncode == 0, f"{robot}: --summarize exit {r.returncode}: {r.stderr}")
        check(open(again, "rb").read() == open(summary, "rb").read(),
              f"{robot}: summarized != whole")
        whole = run(compare, "--robot", robot, "--samples", "24", "--duration", "20",
                    "--threads", "2", "--progress", "off")
        check(r.stdout == whole.stdout, f"{robot}: --summarize table differs:\n{r.stdout}")
        # ... and a set that is not every run exactly once is refused by name.
        for rows_kept, words in ((lambda k: k != 7, "has run 8 where run 7 belongs"),
                                 (lambda k: k < 30, "has 30 of the")):
            cut = path(f"{robot}-cut.csv")
            with open(merged) as f, open(cut, "w") as out:
                lines = f.readlines()
                out.write(lines[0])
                out.writelines(l for k, l in enumerate(lines[1:]) if rows_kept(k))
            r = run(compare, "--robot", robot, "--samples", "24", "--duration", "20",
                    "--progress", "off", "--summarize", cut, "--summary", again)
            check(r.returncode == 2 and words in r.stderr, f"{robot}: cut set: {r.stderr}")
    # Start families: lateral starts are beside the goal at its heading, within --radius; near
    # and far starts lie in their annuli; away starts face away from the goal's heading. The
    # per-run t_bound is the rotate-drive-rotate time computed here from the start alone.
    import math
    for family, lo, hi in (("lateral", 0.001, 1.0), ("near", 0.02, 0.5), ("far", 20, 50),
                           ("away", 0, 10), ("lateral", 0.2, 0.3)):
        runs = path(f"{family}-{hi}.csv")
        extra = ["--radius", f"{lo},{hi}"] if (family, hi) == ("lateral", 0.3) else []
        r = run(compare, "--starts", family, "--samples", "20", "--duration", "5",
                "--controllers", "graceful", "--threads", "2", "--progress", "off", "--csv", runs,
                *extra)
        check(r.returncode == 0, f"{family}: exit {r.returncode}: {r.stderr}")
        for row in csv.DictReader(open(runs)):
            x, y, th = float(row["x0"]), float(row["y0"]), float(row["theta0"])
            d = math.hypot(x, y)
            if family == "lateral":
                check(x == 0 and th == 0 and lo <= abs(y) <= hi, f"{family}: start {row}")
            else:
                check(lo <= d <= hi, f"{family}: distance {d}")
            if family == "away":
                check(abs(th) >= 0.75 * math.pi - 1e-9, f"away: heading {th}")
            best = math.inf
            for rev in (0, math.pi):
                travel = math.atan2(-y, -x) + rev
                wrap = lambda a: math.atan2(math.sin(a), math.cos(a))
                best = min(best, (abs(wrap(travel - th)) + abs(wrap(-travel))) / 2 + d / 1)
            if d == 0:
                best = abs(th) / 2
            check(abs(float(row["t_bound"]) - best) <= 0.006, f"{family}: t_bound {row} vs {best}")
    # studies/compare_grid.py: one table row per robot, family, rate and controller, and on
    # lateral starts (the paper's parking problem) the practical mode reaches every start.
    grid_md = path("grid.md")
    grid = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "studies",
                        "compare_grid.py")
    r = run(sys.executable, grid, compare, "--samples", "6", "--families", "lateral,near",
            "--rates", "50", "--robots", "k1,2;d10,15,20,20", "--threads", "2", "--out", grid_md)
    check(r.returncode == 0, f"compare_grid: exit {r.returncode}: {r.stderr}")
    rows = [l.split("|")[1:-1] for l in open(grid_md).read().splitlines()[2:]]
    check(len(rows) == 2 * 2 * 2, f"compare_grid: {len(rows)} rows")
    for cells in rows:
        cells = [c.strip() for c in cells]
        if cells[3] == "practical":
            check(cells[4] == "100.0", f"compare_grid: practical row {cells}")
    # Noise and delay reach the runs: the same starts give other outcomes, and a seeded run
    # repeats exactly.
    plain, noisy, again = path("plain.csv"), path("noisy.csv"), path("noisy2.csv")
    for out_path in (plain, noisy, again):
        extra = [] if out_path == plain else ["--noise", "0.01,1", "--delay", "1"]
        r = run(compare, "--samples", "12", "--duration", "20", "--threads", "2", "--progress",
                "off", "--csv", out_path, *extra)
        check(r.returncode == 0, f"{extra}: exit {r.returncode}: {r.stderr}")
    check(open(plain).read() != open(noisy).read(), "noise and delay changed nothing")
    check(open(noisy).read() == open(again).read(), "a seeded noisy run does not repeat")
    # Bad input: exit 2, the flag named, nothing written.
    out = path("bad.csv")
    for args, flag in ((["--robot", "boat"], "--robot"), (["--controllers", "pid"], "--controllers"),
                       (["--controllers", "paper-tracked"], "--controllers"),
                       (["--rate", "0"], "--rate"), (["--samples", "0"], "--samples"),
                       (["--duration", "-1"], "--duration"), (["--limits", "1,0"], "--limits"),
                       (["--limits", "1"], "--limits"), (["--noise", "-0.1,1"], "--noise"),
                       (["--shard", "3/3"], "--shard"), (["--shard", "x"], "--shard"),
                       (["--starts", "ring"], "--starts"), (["--radius", "2,1"], "--radius"),
                       (["--speeds", "0,1"], "--speeds"), (["--mass", "-1"], "--mass"),
                       (["--inertia", "0"], "--inertia"),
                       (["--tolerance", "0,1"], "--tolerance"),
                       # refused by the tuner inside a worker thread: reported, not aborted
                       (["--robot", "dynamic", "--mass", "1000", "--threads", "2"],
                        "DynamicRobot::max_force"),
                       (["--bogus", "1"], "--bogus")):
        if os.path.exists(out):
            os.remove(out)
        r = run(compare, *args, "--samples" if "--samples" not in args else "--seed", "2",
                "--csv", out, "--progress", "off")
        check(r.returncode == 2 and "compare:" in r.stderr and flag in r.stderr,
              f"{args}: exit {r.returncode}, stderr {r.stderr!r}")
        check(not os.path.exists(out), f"{args}: wrote {out}")
    # --tolerance: the practical loop stops only where the measurement and its predicted rest
    # are within the tolerance, a convex set, so every run ends within it; the default 1 cm
    # leaves some further than the tighter bound.
    finals = {}
    for name, extra in (("tight", ["--tolerance", "0.003,1"]), ("default", [])):
        out = path(f"tolerance-{name}.csv")
        r = run(compare, "--robot", "dynamic", "--controllers", "practical", "--samples", "12",
                "--seed", "5", "--threads", "2", "--progress", "off", "--csv", out, *extra)
        check(r.returncode == 0, f"--tolerance {name}: exit {r.returncode}: {r.stderr}")
        with open(out) as f:
            finals[name] = [float(row["final_error"]) for row in csv.DictReader(f)]
    check(len(finals["tight"]) == 12 and max(finals["tight"]) <= 0.003 + 1e-9,
          f"--tolerance 0.003,1: final errors {finals['tight']}")
    check(max(finals["default"]) > 0.003, f"default tolerance: final errors {finals['default']}")
    print(f"{len(failures)} failed" if failures else "all compare checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
