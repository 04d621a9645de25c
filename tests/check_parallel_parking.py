"""ctest check of the parallel_parking example: exit codes, CSV header, convergence of the
dynamic and unconstrained kinematic runs, the switch counts docs/reproduction.md documents, bad flags.

usage: check_parallel_parking.py PATH_TO_parallel_parking WORK_DIR
"""
import csv
import math
import os
import sys

from checklib import check, failures, run


def read_runs(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames
        runs = {}
        for row in reader:
            runs.setdefault(row["controller"], []).append(row)
    return header, runs


def switches(rows):
    modes = [int(r["mode"]) for r in rows]
    return sum(1 for a, b in zip(modes, modes[1:]) if a != b)


def main():
    binary, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    csv_path = os.path.join(work, "parking.csv")

    # Default experiment, long enough for the dynamic run to settle (docs/reproduction.md: 21 s).
    result = run(binary, "--duration", "40", "--csv", csv_path)
    check(result.returncode == 0, f"default run exited {result.returncode}: {result.stderr}")
    header, runs = read_runs(csv_path)
    for column in ("t", "x", "y", "theta", "v", "omega", "F", "N", "mode"):
        check(column in header, f"CSV header lacks {column}: {header}")
    check(sorted(runs) == ["constrained", "dynamic", "kinematic"], f"controllers {sorted(runs)}")
    dt_rows = 40 / 1e-3 + 1
    for name, rows in runs.items():
        check(len(rows) == dt_rows, f"{name}: {len(rows)} rows, expected {dt_rows:.0f}")
        check(rows[0]["mode"] == "0", f"{name}: does not start in the singularity law")
        check(all(math.isfinite(float(r[c])) for r in rows for c in ("x", "y", "F", "N")),
              f"{name}: non-finite values")
    # docs/reproduction.md: at the default eta_bar = 3 every controller switches exactly once.
    for name in ("kinematic", "constrained", "dynamic"):
        check(switches(runs[name]) == 1, f"{name}: {switches(runs[name])} switches, expected 1")
        check(f"switches          1 at" in result.stdout.split(name, 1)[1].split("\n\n")[0],
              f"{name}: summary does not report 1 switch")
    for name in ("kinematic", "dynamic"):
        last = runs[name][-1]
        distance = math.hypot(float(last["x"]), float(last["y"]))
        heading = abs(math.remainder(float(last["theta"]), 2 * math.pi))
        check(distance < 1e-2 and heading < 1e-2,
              f"{name}: final distance {distance} m, heading {heading} rad")
        check(abs(float(last["v"])) < 1e-2 and abs(float(last["omega"])) < 1e-2,
              f"{name}: not at rest at the end")

    # docs/reproduction.md: at eta_bar = 1.2 the constrained kinematic run switches three times and still
    # converges; at eta_bar = 1 it chatters and does not converge; the dynamic one switches 3
    # times at eta_bar = 1.
    sweep = run(binary, "--sweep", "1,1.2", "--duration", "40")
    check(sweep.returncode == 0, f"sweep exited {sweep.returncode}")
    table = {}
    for line in sweep.stdout.splitlines()[1:]:
        fields = line.split()
        table[(fields[0], fields[1])] = int(fields[2])
    check(table.get(("1.2", "constrained")) == 3, f"eta_bar 1.2 constrained: {table}")
    check(table.get(("1", "dynamic")) == 3, f"eta_bar 1 dynamic: {table}")
    check(table.get(("1", "constrained"), 0) > 100, f"eta_bar 1 constrained: {table}")

    # Help and bad input: a message and exit status 2, never a crash or a silent default.
    help_run = run(binary, "--help")
    check(help_run.returncode == 0 and "--eta-bar" in help_run.stdout, "--help")
    bad = [
        ["--controller", "pid"], ["--eta-bar", "0"], ["--eta-bar", "nan"], ["--eta-bar", "-1"],
        ["--dt", "abc"], ["--dt", "1e400"], ["--duration", "0"], ["--start", "1,2"],
        ["--start", "1,2,x"], ["--force-limit", "-5"], ["--sweep", "1,,2"], ["--bogus"],
        ["--dt"], ["--tracking", "fast"], ["--csv", os.path.join(work, "no", "such", "dir.csv")],
    ]
    for args in bad:
        r = run(binary, *args)
        check(r.returncode == 2, f"{args}: exit {r.returncode}, expected 2")
        check("parallel_parking:" in r.stderr, f"{args}: no message on stderr")

    print(f"{len(failures)} failed" if failures else "all parallel_parking checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
