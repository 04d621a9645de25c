"""ctest property check: every command-line tool, given any argv, ends with exit 0, or exit 2 and
a message (robustness may also exit 1: a row below --require-reached), never with a signal or an
uncaught exception; and no output file is ever left half written. Seeded random argv built from
each tool's own flags (read from --help) and a pool of awkward values: malformed numbers, +-inf,
nan, huge and tiny magnitudes, lists of the wrong length, repeated and missing values, unknown
flags. A run still going after a few seconds (a valid, long study) is killed: its outputs must
then be absent (each tool writes FILE.partial and renames it when complete).

usage: check_argv.py WORK_DIR SEED CASES_PER_TOOL TOOL_PATH...
"""
import os
import random
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from checklib import check, failures

VALUES = ["", "0", "1", "-1", "2", "3", "7", "0.5", "-0", "1e-9", "1e9", "1e300", "-1e300", "1e-300",
          "1e400", "nan", "NaN", "inf", "-inf", "+inf", "abc", "1e", "2.5.3", "0x10",
          "99999999999999999999999", "1,2", "1,2,3", "0,0,0", "1,,2", ",", "1,nan", "1,inf",
          "1e9,1e9,1e9", "100000,100000,100", "-1,2,3", "0/1", "1/2", "3/2", "-1/2", "1/0", "2/2",
          "kinematic", "dynamic", "all", "nominal", "on", "off", "auto", "paper", "practical",
          "practical,paper", "graceful", "polar", "pid", ",,", "tracking", "1,1,0", "0,0,3.1"]
OUTPUT_FLAGS = {"--csv", "--output", "--summary", "--paths"}
TIMEOUT = 3.0


def tool_flags(path):
    """The tool's flags, from its --help (sweep: the run subcommand's)."""
    name = os.path.basename(path)
    args = [path, "run", "--help"] if name == "sweep" else [path, "--help"]
    text = subprocess.run(args, capture_output=True, text=True, timeout=30).stdout
    return sorted(set(re.findall(r"^\s+(?:-\w, )?(--[a-z][a-z-]*)", text, re.M)) - {"--help"})


def random_argv(rng, name, flags, work, case):
    """argv (without the binary) and the output paths it names."""
    argv, outputs = [], []
    if name == "sweep":
        head = rng.choice(["run", "run", "run", "merge", "", "bogus"])
        if head == "merge":
            out = os.path.join(work, f"{case}-merged.csv")
            ins = [os.path.join(work, rng.choice(["missing.csv", f"{case}-in.csv"]))
                   for _ in range(rng.randint(0, 2))]
            return ["merge", out, *ins], [out]
        if head:
            argv.append(head)
    for _ in range(rng.randint(0, 5)):
        flag = rng.choice(flags + ["--nope", "-x", "--"]) if rng.random() < 0.9 else rng.choice(flags)
        if flag in OUTPUT_FLAGS:
            value = os.path.join(work, f"{case}{flag}.csv")
            if rng.random() < 0.1:
                value = os.path.join(work, "no-such-dir", "x.csv")
            outputs.append(value)
        else:
            value = rng.choice(VALUES)
        form = rng.random()
        if form < 0.6:
            argv += [flag, value]
        elif form < 0.8:
            argv.append(f"{flag}={value}")
        elif form < 0.9:
            argv.append(flag)  # value missing
        else:
            argv += [flag, value, flag, rng.choice(VALUES)]  # repeated
    return argv, outputs


def run_case(binary, argv, outputs):
    name = os.path.basename(binary)
    problems = []
    try:
        r = subprocess.run([binary, *argv], capture_output=True, text=True, timeout=TIMEOUT)
        code, stderr, killed = r.returncode, r.stderr, False
    except subprocess.TimeoutExpired as e:
        code, killed = None, True
        stderr = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
    allowed = {0, 2} | ({1} if name == "robustness" else set())
    if not killed:
        if code not in allowed:
            problems.append(f"exit {code}")
        if code == 2 and not stderr.startswith(name + ":"):
            problems.append(f"exit 2 without a '{name}:' message: {stderr[:200]!r}")
    for marker in ("terminate called", "Aborted", "Segmentation", "runtime error:"):
        if marker in stderr:
            problems.append(f"stderr has {marker!r}")
    for out in outputs:
        if os.path.exists(out):
            with open(out, "rb") as f:
                data = f.read()
            if killed or not data.endswith(b"\n"):
                problems.append(f"{out} left {'after a kill' if killed else 'half written'}")
        if os.path.exists(out + ".partial") and not killed:
            problems.append(f"{out}.partial left after exit {code}")
    return [f"{name} {' '.join(argv)!r}: {p}" for p in problems], killed, code


def main():
    work, seed, cases = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    tools = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rng = random.Random(seed)
    jobs = []
    for binary in tools:
        name = os.path.basename(binary)
        flags = tool_flags(binary)
        check(len(flags) >= 3, f"{name}: flags from --help: {flags}")
        for case in range(cases):
            case_dir = os.path.join(work, f"{name}-{case}")
            os.makedirs(case_dir)
            with open(os.path.join(case_dir, f"{case}-in.csv"), "w") as f:
                f.write("index,a\n0,1\n")
            argv, outputs = random_argv(rng, name, flags, case_dir, case)
            jobs.append((binary, argv, outputs))
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda job: run_case(*job), jobs))
    counts = {}
    for (binary, _, _), (problems, killed, code) in zip(jobs, results):
        for p in problems:
            check(False, p)
        key = (os.path.basename(binary), "killed" if killed else f"exit {code}")
        counts[key] = counts.get(key, 0) + 1
    for key in sorted(counts):
        print(f"{key[0]}: {counts[key]} runs {key[1]}")
    # The generator must reach both outcomes, or the property says little.
    for binary in tools:
        name = os.path.basename(binary)
        check(counts.get((name, "exit 2"), 0) > 0, f"{name}: no case exited 2")
    if failures:
        print(f"{len(failures)} failed")
        return 1
    print("all argv checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
