#!/usr/bin/python3
"""Time of one 20 s simulation of the parking run (dynamic controller, RK4 at 1 ms, 20 001
records) from Python, against the same C++ call measured by Google Benchmark
(BM_parking_library_recorded in tests/benchmarks).

usage: python/benchmark.py --module-dir build/release/python
           [--cpp-benchmark build/bench/tests/benchmarks/unicycle_control_benchmarks]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--module-dir", required=True)
    parser.add_argument("--cpp-benchmark", help="the Google Benchmark binary, for the C++ time")
    parser.add_argument("--repetitions", type=int, default=20)
    args = parser.parse_args()
    sys.path.insert(0, args.module_dir)
    import unicycle_control as uc

    model, controller = uc.DynamicModel(), uc.DynamicController()
    options = uc.SimulationOptions(dt=1e-3, duration=20.0)
    start = [0.0, 2.0, 0.0, 0.0, 0.0]
    uc.simulate(model, controller, start, options)  # warm-up
    times = []
    for _ in range(args.repetitions):
        begin = time.perf_counter()
        run = uc.simulate(model, controller, start, options)
        times.append(time.perf_counter() - begin)
    assert len(run) == 20001
    python_ms = 1e3 * statistics.median(times)
    print(f"Python uc.simulate, 20 s at 1 ms: {python_ms:.2f} ms "
          f"(median of {args.repetitions}, min {1e3 * min(times):.2f} ms)")
    if args.cpp_benchmark:
        with tempfile.TemporaryDirectory() as work:
            out = os.path.join(work, "out.json")
            subprocess.run([args.cpp_benchmark, "--benchmark_filter=BM_parking_library_recorded$",
                            "--benchmark_repetitions=5", f"--benchmark_out={out}",
                            "--benchmark_out_format=json"], capture_output=True, check=True)
            with open(out) as f:
                benchmarks = json.load(f)["benchmarks"]
        runs = [b for b in benchmarks if b.get("aggregate_name") == "median"]
        cpp_ms = runs[0]["real_time"] / {"ns": 1e6, "us": 1e3, "ms": 1.0}[runs[0]["time_unit"]]
        print(f"C++ uc::simulate (BM_parking_library_recorded): {cpp_ms:.2f} ms (median of 5)")
        print(f"Python / C++: {python_ms / cpp_ms:.2f}")


if __name__ == "__main__":
    main()
