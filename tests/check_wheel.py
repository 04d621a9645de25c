#!/usr/bin/env python3
"""The wheel as a Python user gets it: `python3 -m build --no-isolation --wheel` from a copy of
the source tree, installed into a fresh virtual environment (--system-site-packages, for
Debian's NumPy and pytest), then the module's pytest suite run against that copy alone, and
mypy --strict finding the shipped stubs.

  check_wheel.py SOURCE_DIR SCRATCH_DIR [--parallel-parking BINARY]
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

# What the wheel's build reads (setup.py's sources, headers, metadata); nothing else is copied,
# so a file the build needs and the tree does not ship fails here.
SHIPPED = ["pyproject.toml", "setup.py", "README.md", "LICENSE", "include", "python"]

# A user's file: passes mypy --strict only with the stubs found (an untyped module is an error).
USER_CODE = """\
import numpy as np
import unicycle_control as uc
from numpy.typing import NDArray

robot = uc.KinematicRobot(max_speed=0.5, max_turn_rate=1.0)
loop = uc.ControlLoop(uc.tune_practical(robot), uc.practical_loop_params())
loop.set_goal([0.0, 0.0, 0.0])
out: uc.LoopOutput = loop.update(0.0, [1.0, 0.5, 0.2])
command: NDArray[np.float64] = out.command
speed: float = robot.max_speed
print(command, speed)
"""
WRONG_CODE = "import unicycle_control as uc\nspeed: str = uc.KinematicRobot().max_speed\n"


def run(*command, **kwargs):
    print("+", " ".join(str(c) for c in command), flush=True)
    return subprocess.run([str(c) for c in command], check=True, **kwargs)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("source")
    parser.add_argument("scratch")
    parser.add_argument("--parallel-parking", default="")
    args = parser.parse_args()

    shutil.rmtree(args.scratch, ignore_errors=True)
    tree = os.path.join(args.scratch, "tree")
    os.makedirs(tree)
    for name in SHIPPED:
        source = os.path.join(args.source, name)
        if os.path.isdir(source):
            shutil.copytree(source, os.path.join(tree, name),
                            ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(source, tree)
    dist = os.path.join(args.scratch, "dist")
    env = dict(os.environ, NPY_NUM_BUILD_JOBS=str(os.cpu_count() or 1))
    run(sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir", dist, tree,
        env=env, stdout=subprocess.DEVNULL)
    wheels = glob.glob(os.path.join(dist, "unicycle_control-*.whl"))
    if len(wheels) != 1:
        sys.exit(f"expected one wheel, got {wheels}")

    venv = os.path.join(args.scratch, "venv")
    run(sys.executable, "-m", "venv", "--system-site-packages", venv)
    python = os.path.join(venv, "bin", "python")
    run(python, "-m", "pip", "install", "--no-deps", "--no-index", "--quiet", wheels[0])
    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['platlib'])"],
                          check=True, capture_output=True, text=True).stdout.strip()
    if not os.path.realpath(site).startswith(os.path.realpath(venv)):
        sys.exit(f"the venv's site-packages {site} is not in {venv}")
    for shipped in ("unicycle_control.pyi", "unicycle_control-stubs/__init__.pyi"):
        if not os.path.isfile(os.path.join(site, shipped)):
            sys.exit(f"the wheel did not install {shipped}")

    # The module's own tests, against the installed copy (conftest refuses any other).
    parking = ["--parallel-parking", os.path.abspath(args.parallel_parking)] if args.parallel_parking else []
    run(python, "-m", "pytest", "-q", "-p", "no:cacheprovider",
        os.path.join(args.source, "python", "tests"), "--module-dir", site, *parking,
        "--work-dir", os.path.join(args.scratch, "work"), cwd=args.scratch)

    # The stubs as mypy finds them from the installed wheel: a typed user file passes, a wrong
    # type is caught.
    user, wrong = os.path.join(args.scratch, "user.py"), os.path.join(args.scratch, "wrong.py")
    with open(user, "w") as f:
        f.write(USER_CODE)
    with open(wrong, "w") as f:
        f.write(WRONG_CODE)
    mypy = [sys.executable, "-m", "mypy", "--strict", "--no-incremental",
            "--python-executable", python]
    run(*mypy, user, cwd=args.scratch)
    caught = subprocess.run(mypy + [wrong], cwd=args.scratch, capture_output=True, text=True)
    if caught.returncode == 0 or "Incompatible types in assignment" not in caught.stdout:
        sys.exit(f"mypy did not catch a str field read as float:\n{caught.stdout}")
    run(python, user, stdout=subprocess.DEVNULL, cwd=args.scratch)
    print(f"wheel built, installed and tested: {os.path.basename(wheels[0])}")


if __name__ == "__main__":
    main()
