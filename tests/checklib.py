"""Shared helpers of the example checks run by ctest: collect failures, run a binary."""
import subprocess

failures = []


def check(condition, message):
    """Record (and print) a failed check; the run continues so that every failure is listed."""
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def run(binary, *args):
    """Run binary with args, capturing text output; five minutes at most."""
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=300)
