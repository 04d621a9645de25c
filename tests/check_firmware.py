#!/usr/bin/env python3
"""The Cortex-M4F firmware (examples/cortex_m4) built, run in QEMU and compared with the host.

  check_firmware.py SOURCE_DIR WORK_DIR HOST_FLOAT HOST_DOUBLE

For each of the firmware's build types (Release: -O3, MinSizeRel: -Os) it configures
examples/cortex_m4 with cmake/arm-none-eabi-cortex-m4.cmake, builds `firmware` and
`firmware_harness`, runs both on QEMU's MPS2 AN386 (a Cortex-M4, semihosting, -icount shift=0),
and checks:
- the firmware exits 0: every run reached its goal, and no heap allocation during the runs;
- it links none of the C++ exception machinery (the library built with -fno-exceptions needs
  none);
- each run's outcome equals the host's float runs (HOST_FLOAT, the same parking_runs.hpp) in
  its discrete parts (reached, switches, updates) and, in the rest, within float rounding: four
  times the run's own float-versus-double difference on the host (HOST_DOUBLE), at least 1e-5
  (about 80 float ulps at 1 m, what roughly 3000 RK4 steps of rounding can add up to);
- the instruction count's calibration (a loop of known length) gives 40 instructions per timer
  tick, as -icount shift=0 and the 25 MHz timer make it.
It prints the flash and RAM of the firmware, of the harness without the controllers, and of the
library's part (their difference), and the instructions per control update.
"""
import pathlib
import re
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from checklib import check, failures  # noqa: E402

QEMU = ["qemu-system-arm", "-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic",
        "-semihosting-config", "enable=on,target=native", "-monitor", "none", "-serial", "none",
        "-icount", "shift=0"]
RUN = re.compile(r"^run (\w+) (\d+) reached (\d) time (\S+) x (\S+) y (\S+) theta (\S+) "
                 r"switches (\d+) updates (\d+) peak (\S+)$", re.M)
DISCRETE = ("reached", "switches", "updates")
CONTINUOUS = ("time", "x", "y", "theta", "peak")
FLOOR = 1e-5
INSTRUCTIONS_PER_TICK = 40  # 25 MHz timer, one instruction per virtual ns


def parse_runs(text):
    runs = {}
    for m in RUN.finditer(text):
        runs[(m[1], int(m[2]))] = {
            "reached": int(m[3]), "time": float(m[4]), "x": float(m[5]), "y": float(m[6]),
            "theta": float(m[7]), "switches": int(m[8]), "updates": int(m[9]),
            "peak": float(m[10])}
    return runs


def sizes(elf):
    out = subprocess.run(["arm-none-eabi-size", str(elf)], capture_output=True, text=True,
                         check=True).stdout.splitlines()[1].split()
    text, data, bss = (int(v) for v in out[:3])
    return {"flash": text + data, "ram": data + bss, "text": text, "data": data, "bss": bss}


def qemu(elf):
    return subprocess.run(QEMU + ["-kernel", str(elf)], capture_output=True, text=True,
                          timeout=300)


def compare(label, target, host_float, host_double):
    check(set(target) == set(host_float) and len(target) == 8,
          f"{label}: runs {sorted(target)} are not the host's {sorted(host_float)}")
    worst = 0.0
    for key in sorted(set(target) & set(host_float)):
        t, f, d = target[key], host_float[key], host_double[key]
        for field in DISCRETE:
            check(t[field] == f[field],
                  f"{label} {key}: {field} {t[field]} on the target, {f[field]} on the host")
        for field in CONTINUOUS:
            tolerance = max(4 * abs(f[field] - d[field]), FLOOR)
            diff = abs(t[field] - f[field])
            worst = max(worst, diff / tolerance)
            check(diff <= tolerance,
                  f"{label} {key}: {field} {t[field]!r} on the target, {f[field]!r} on the host "
                  f"(differ by {diff:.3g}, more than {tolerance:.3g})")
    return worst


def main():
    source, work, host_float_exe, host_double_exe = (
        pathlib.Path(a).resolve() for a in sys.argv[1:5])
    host_float = parse_runs(subprocess.run([str(host_float_exe)], capture_output=True, text=True,
                                           check=True).stdout)
    host_double = parse_runs(subprocess.run([str(host_double_exe)], capture_output=True,
                                            text=True, check=True).stdout)
    check(len(host_float) == 8 and set(host_float) == set(host_double),
          "the host runs are not the 8 runs in float and double")
    toolchain = source / "cmake" / "arm-none-eabi-cortex-m4.cmake"
    rows = []
    for build_type in ("Release", "MinSizeRel"):
        build = work / build_type
        shutil.rmtree(build, ignore_errors=True)
        configure = subprocess.run(
            ["cmake", "-S", str(source / "examples" / "cortex_m4"), "-B", str(build),
             f"-DCMAKE_TOOLCHAIN_FILE={toolchain}", f"-DCMAKE_BUILD_TYPE={build_type}"],
            capture_output=True, text=True)
        built = configure.returncode == 0 and subprocess.run(
            ["cmake", "--build", str(build), "-j2"], capture_output=True, text=True).returncode == 0
        check(built, f"{build_type}: the firmware did not build\n{configure.stdout[-2000:]}")
        if not built:
            continue
        firmware, harness = build / "firmware.elf", build / "firmware_harness.elf"
        symbols = subprocess.run(["arm-none-eabi-nm", str(firmware)], capture_output=True,
                                 text=True, check=True).stdout
        for name in ("__cxa_throw", "__gxx_personality_v0", "__cxa_allocate_exception"):
            check(name not in symbols, f"{build_type}: the firmware links {name}")
        result = qemu(firmware)
        print(f"--- {build_type} firmware under QEMU (exit {result.returncode}):")
        print(result.stdout, end="")
        check(result.returncode == 0 and "every run reached its goal" in result.stdout
              and "heap allocations during the runs: 0" in result.stdout,
              f"{build_type}: the firmware failed (exit {result.returncode}){result.stderr}")
        harness_run = qemu(harness)
        check(harness_run.returncode == 0 and "harness only" in harness_run.stdout,
              f"{build_type}: the harness failed (exit {harness_run.returncode})")
        calibration = re.search(r"calibration: (\d+) passes of 4 instructions in (\d+) ticks",
                                result.stdout)
        check(calibration is not None, f"{build_type}: no calibration line")
        if calibration:
            per_tick = 4 * int(calibration[1]) / int(calibration[2])
            check(abs(per_tick - INSTRUCTIONS_PER_TICK) <= 0.01 * INSTRUCTIONS_PER_TICK,
                  f"{build_type}: calibration gives {per_tick:.2f} instructions a tick, not 40")
        worst = compare(build_type, parse_runs(result.stdout), host_float, host_double)
        print(f"{build_type}: target against host float, worst difference "
              f"{worst:.3f} of the tolerance")
        per_update = {}
        empty = re.search(r"empty region (\d+) ticks per 1000", result.stdout)
        for name in ("kinematic", "dynamic"):
            m = re.search(rf"update {name}: (\d+) updates, (\d+) ticks in all", result.stdout)
            check(m is not None and empty is not None, f"{build_type}: no {name} update count")
            if m and empty:
                updates, ticks = int(m[1]), int(m[2])
                net = ticks - int(empty[1]) / 1000 * updates
                per_update[name] = INSTRUCTIONS_PER_TICK * net / updates
        full, bare = sizes(firmware), sizes(harness)
        rows.append((build_type, full, bare, per_update))
        loop_size = re.search(r"sizeof ControlLoop: kinematic (\d+) bytes, dynamic (\d+) bytes",
                              result.stdout)
        if loop_size:
            print(f"{build_type}: sizeof ControlLoop<PracticalKinematicControllerf> "
                  f"{loop_size[1]} B, <PracticalDynamicControllerf> {loop_size[2]} B")
    print("\n| build | firmware flash / RAM | harness flash / RAM | library's part flash / RAM "
          "| instructions per update, kinematic / dynamic |")
    print("|---|---|---|---|---|")
    for build_type, full, bare, per_update in rows:
        print(f"| {build_type} | {full['flash']} / {full['ram']} B | {bare['flash']} / "
              f"{bare['ram']} B | {full['flash'] - bare['flash']} / {full['ram'] - bare['ram']} B "
              f"| {per_update.get('kinematic', float('nan')):.0f} / "
              f"{per_update.get('dynamic', float('nan')):.0f} |")
    if failures:
        print(f"{len(failures)} firmware checks failed")
        return 1
    print("the firmware's runs in QEMU match the host's float runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
