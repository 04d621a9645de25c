"""A tutorial and its Python mirror: both run, both succeed, and they print the same thing.

    check_tutorial.py --cpp BINARY --python SCRIPT --interpreter PYTHON --module-dir DIR
    check_tutorial.py --self-test

Each tutorial checks its own outcome and exits 1 when it fails; this adds that the Python mirror
does what the C++ one does: the same lines, word for word, with each number equal to the other's
within one unit of its last printed digit (the two may round differently on another platform).
"""
import argparse
import os
import re
import subprocess
import sys

from checklib import check, failures, run

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?inf|nan")


def last_digit_unit(token):
    """The value of one unit in the last printed digit of a number token."""
    mantissa, _, exponent = token.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (-decimals + (int(exponent) if exponent else 0))


def differences(cpp, python):
    """The lines where the two outputs differ beyond the printing's rounding; [] if none."""
    found = []
    a_lines, b_lines = cpp.splitlines(), python.splitlines()
    if len(a_lines) != len(b_lines):
        found.append(f"{len(a_lines)} lines from C++, {len(b_lines)} from Python")
    for n, (a, b) in enumerate(zip(a_lines, b_lines), start=1):
        if NUMBER.sub("#", a) != NUMBER.sub("#", b):
            found.append(f"line {n} differs in its words:\n  C++:    {a}\n  Python: {b}")
            continue
        for x, y in zip(NUMBER.findall(a), NUMBER.findall(b)):
            if x == y:
                continue
            unit = max(last_digit_unit(x), last_digit_unit(y))
            try:
                close = abs(float(x) - float(y)) <= 1.0001 * unit
            except ValueError:
                close = False
            if not close:
                found.append(f"line {n}: {x} (C++) and {y} (Python)\n  C++:    {a}\n  Python: {b}")
    return found


def self_test():
    """The comparison accepts what it should and rejects what it should."""
    same = "t = 0.731 s, final 1.18e-03 m\nparked\n"
    check(differences(same, same) == [], "identical outputs are accepted")
    check(differences("x 0.7310\n", "x 0.7311\n") == [], "one unit in the last digit is accepted")
    check(differences("x 0.7310\n", "x 0.7312\n") != [], "two units in the last digit are rejected")
    check(differences("x 1.18e-03\n", "x 1.19e-03\n") == [], "a unit of the mantissa is accepted")
    check(differences("x 1.18e-03\n", "x 1.18e-02\n") != [], "a different exponent is rejected")
    check(differences("parked\n", "NOT parked\n") != [], "different words are rejected")
    check(differences("a 1\nb 2\n", "a 1\n") != [], "a missing line is rejected")
    check(differences("eta = inf\n", "eta = 1.0\n") != [], "inf against a number is rejected")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cpp")
    parser.add_argument("--python")
    parser.add_argument("--interpreter", default=sys.executable)
    parser.add_argument("--module-dir")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        self_test()
        print("all tutorial comparison self-tests passed" if not failures else "FAILED")
        return 1 if failures else 0

    cpp = run(args.cpp)
    check(cpp.returncode == 0, f"{args.cpp} exits 0 (got {cpp.returncode}):\n{cpp.stdout}{cpp.stderr}")
    env = dict(os.environ, PYTHONPATH=args.module_dir)
    python = subprocess.run([args.interpreter, args.python], capture_output=True, text=True,
                            timeout=300, env=env)
    check(python.returncode == 0,
          f"{args.python} exits 0 (got {python.returncode}):\n{python.stdout}{python.stderr}")
    check(cpp.stdout.strip() != "", "the C++ tutorial prints its outcome")
    for difference in differences(cpp.stdout, python.stdout):
        check(False, difference)
    print(cpp.stdout, end="")
    print("tutorial and mirror agree" if not failures else f"{len(failures)} check(s) FAILED")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
