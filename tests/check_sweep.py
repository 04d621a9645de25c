"""ctest check of the sweep tool: sharded runs merged equal one unsharded run byte for byte, for
any thread count; merge rejects missing and duplicated indices; bad flags exit 2.

usage: check_sweep.py PATH_TO_sweep WORK_DIR
"""
import os
import sys

from checklib import check, failures, run


def main():
    binary, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    path = lambda name: os.path.join(work, name)  # noqa: E731
    common = ["--grid", "4,3,2", "--duration", "20", "--progress", "off"]
    whole = run(binary, "run", *common, "--threads", "2", "--output", path("whole.csv"))
    check(whole.returncode == 0, f"unsharded run exited {whole.returncode}: {whole.stderr}")
    check("24 simulations" in whole.stderr, f"throughput line: {whole.stderr}")
    one_thread = run(binary, "run", *common, "--threads", "1", "--output", path("one.csv"))
    check(one_thread.returncode == 0, "one-thread run")
    for i in range(3):
        r = run(binary, "run", *common, "--shard", f"{i}/3", "--output", path(f"shard{i}.csv"))
        check(r.returncode == 0, f"shard {i} exited {r.returncode}: {r.stderr}")
    merged = run(binary, "merge", path("merged.csv"), *[path(f"shard{i}.csv") for i in (2, 0, 1)])
    check(merged.returncode == 0, f"merge exited {merged.returncode}: {merged.stderr}")
    whole_text = open(path("whole.csv")).read()
    check(open(path("merged.csv")).read() == whole_text, "merged shards differ from one run")
    check(open(path("one.csv")).read() == whole_text, "1 and 2 threads give different rows")
    rows = whole_text.strip().split("\n")
    check(len(rows) == 25 and rows[0].startswith("index,x0,y0,theta0,reached"), "rows/header")
    # A missing shard and a duplicated one are both refused.
    missing = run(binary, "merge", path("bad.csv"), path("shard0.csv"), path("shard1.csv"))
    check(missing.returncode == 2 and "is missing" in missing.stderr, "merge with a shard missing")
    twice = run(binary, "merge", path("bad.csv"), path("shard0.csv"), path("shard0.csv"),
                path("shard1.csv"), path("shard2.csv"))
    check(twice.returncode == 2 and "appears twice" in twice.stderr, "merge with a shard twice")
    for args in (["run", "--shard", "3/3"], ["run", "--grid", "0,1,1"], ["run", "--threads", "0"],
                 ["run", "--random", "1.5"], ["fly"], []):
        r = run(binary, *args)
        check(r.returncode == 2 and "sweep:" in r.stderr, f"{args}: exit {r.returncode}")
    print(f"{len(failures)} failed" if failures else "all sweep checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
