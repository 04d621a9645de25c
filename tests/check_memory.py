"""ctest check that the studies' memory does not grow with the number of runs: peak RSS of
`sweep run` at 10^6 runs within 10 % of that at 10^4, and of `compare` and `robustness` at 10^5
within 10 % of 10^4 (short runs, so the check takes seconds); every output is complete (one row
per run) and no partial file is left.

usage: check_memory.py PATH_TO_sweep PATH_TO_compare PATH_TO_robustness WORK_DIR
"""
import os
import subprocess
import sys

from checklib import check, failures


def peak_rss_kib(args):
    """Run args; return (exit code, the child's own peak resident set in KiB)."""
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(child.pid, 0)
    child.stderr.close()
    return os.waitstatus_to_exitcode(status), usage.ru_maxrss


def rows(path):
    with open(path, "rb") as f:
        return sum(1 for _ in f) - 1


def main():
    sweep, compare, robustness, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "runs.csv")
    tools = [
        ("sweep", (10**4, 10**6), lambda n: [sweep, "run", "--random", str(n), "--duration", "0.001",
                                             "--threads", "2", "--progress", "off", "--output", out], 1),
        ("compare", (10**4, 10**5), lambda n: [compare, "--samples", str(n), "--duration", "0.01",
                                               "--controllers", "practical,paper", "--threads", "2",
                                               "--progress", "off", "--csv", out], 2),
        ("robustness", (10**4, 10**5), lambda n: [robustness, "--samples", str(n), "--duration",
                                                  "0.01", "--scenario", "nominal", "--controller",
                                                  "dynamic", "--threads", "2", "--csv", out], 1),
    ]
    for name, sizes, command, per_run in tools:
        peaks = []
        for n in sizes:
            if os.path.exists(out):
                os.remove(out)
            code, peak = peak_rss_kib(command(n))
            check(code == 0, f"{name} with {n} runs exited {code}")
            check(rows(out) == n * per_run, f"{name} with {n} runs wrote {rows(out)} rows")
            check(not os.path.exists(out + ".partial"), f"{name} left {out}.partial")
            peaks.append(peak)
            print(f"{name}: {n} runs, peak RSS {peak} KiB")
        check(peaks[1] <= 1.10 * peaks[0],
              f"{name}: peak RSS grew from {peaks[0]} KiB to {peaks[1]} KiB")
    if failures:
        print(f"{len(failures)} failed")
        return 1
    print("all memory checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
