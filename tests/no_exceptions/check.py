#!/usr/bin/env python3
"""The library built without exceptions: the handler path, and the tutorials unchanged.

  check.py REFUSALS REFUSALS_NO_EXCEPTIONS REFUSALS_FORCED [TUTORIAL TUTORIAL_NO_EXCEPTIONS]...

REFUSALS is tests/no_exceptions/refusals.cpp built as usual (it catches InvalidParameter and
prints what()), REFUSALS_NO_EXCEPTIONS the same source with -fno-exceptions -fno-rtti (the
handler prints the message from the three parts it is given), REFUSALS_FORCED with exceptions on
and UNICYCLE_CONTROL_NO_EXCEPTIONS=1. For each refusal case, in each handler build:
- the handler is called with what the exception carries: the same message, case by case, and
  for `gain` the message error.hpp documents, written out here;
- with no handler installed the default prints that message on stderr and aborts (SIGABRT);
- a handler that returns does not resume the construction: the library aborts.
Valid parameters build and compute the same in all three. Each tutorial pair (the tutorial
built as usual and with -fno-exceptions -fno-rtti) exits 0 with the same output.
"""
import pathlib
import signal
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
from checklib import check, failures  # noqa: E402

CASES = ("gain", "eta_exit", "physics_dt", "tuner", "settle", "steps", "record")
DOCUMENTED = ("unicycle_control: KinematicInvariantGains::k1 = -1 is invalid "
              "(must be finite and > 0)")


def run(exe, *args):
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=120)


def main():
    exceptions, no_exceptions, forced = sys.argv[1:4]
    tutorials = sys.argv[4:]
    check(len(tutorials) % 2 == 0 and tutorials, "tutorials come in pairs")
    for case in CASES:
        thrown = run(exceptions, case)
        check(thrown.returncode == 0 and thrown.stdout.startswith("unicycle_control: "),
              f"{case}: the exceptions build did not throw InvalidParameter: {thrown.stdout}")
        for label, exe in (("-fno-exceptions", no_exceptions), ("forced", forced)):
            handled = run(exe, case)
            check(handled.returncode == 0 and handled.stdout == thrown.stdout,
                  f"{case} {label}: the handler got {handled.stdout!r} (exit "
                  f"{handled.returncode}), the exception said {thrown.stdout!r}")
            default = run(exe, case, "default")
            check(default.returncode == -signal.SIGABRT and default.stderr == thrown.stdout
                  and default.stdout == "",
                  f"{case} {label}: the default handler gave exit {default.returncode}, stderr "
                  f"{default.stderr!r}")
            returned = run(exe, case, "returns")
            check(returned.returncode == -signal.SIGABRT
                  and returned.stdout.startswith("handler returning for ")
                  and "not refused" not in returned.stdout,
                  f"{case} {label}: after a handler returned: exit {returned.returncode}, "
                  f"{returned.stdout!r}")
    check(run(exceptions, "gain").stdout == DOCUMENTED + "\n",
          "the gain case's message is not the one error.hpp documents")
    valid = [run(exe, "valid") for exe in (exceptions, no_exceptions, forced)]
    check(all(v.returncode == 0 for v in valid) and len({v.stdout for v in valid}) == 1
          and valid[0].stdout.startswith("valid: command ("),
          f"valid parameters: {[(v.returncode, v.stdout) for v in valid]}")
    for usual, bare in zip(tutorials[0::2], tutorials[1::2]):
        a, b = run(usual), run(bare)
        check(a.returncode == 0 and b.returncode == 0 and a.stdout == b.stdout and a.stdout,
              f"{pathlib.Path(bare).name}: exit {b.returncode}, output differs from the usual "
              f"build's: {a.stdout == b.stdout}")
    if failures:
        print(f"{len(failures)} no-exceptions checks failed")
        return 1
    print(f"{len(CASES)} refusals reach the handler as the exception; "
          f"{len(tutorials) // 2} tutorials run the same without exceptions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
