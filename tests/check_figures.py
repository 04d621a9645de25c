"""ctest check of the Section IV figures: plot_parallel_parking.py renders Figs. 2-6 from the
example's CSV, and each figure shows the runs it is meant to show and no other, told apart by
the paper's colours (kinematic red, constrained kinematic purple, dynamic green).

usage: check_figures.py PLOT_SCRIPT RUN.csv OUTPUT_DIR   (Debian's python3, with matplotlib)
"""
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402

from checklib import check, failures  # noqa: E402

COLOURS = {"kinematic": (0xD6, 0x27, 0x28), "constrained": (0x94, 0x67, 0xBD),
           "dynamic": (0x2C, 0xA0, 0x2C)}
FIGURES = {  # figure: the runs drawn in it
    "fig2_kinematic_wrench.png": {"kinematic"},
    "fig3_constrained_dynamic_wrench.png": {"constrained", "dynamic"},
    "fig4_paths.png": {"kinematic", "constrained", "dynamic"},
    "fig5_velocities.png": {"kinematic", "constrained", "dynamic"},
    "fig6_switching.png": {"kinematic", "constrained", "dynamic"},
}


def main():
    script, csv_path, out = sys.argv[1], sys.argv[2], sys.argv[3]
    proc = subprocess.run([sys.executable, script, csv_path, out], capture_output=True, text=True,
                          timeout=300)
    check(proc.returncode == 0, f"plot script exited {proc.returncode}: {proc.stderr}")
    for name, runs in FIGURES.items():
        path = os.path.join(out, name)
        if not os.path.exists(path):
            check(False, f"{name} was not written")
            continue
        pixels = matplotlib.image.imread(path)[:, :, :3] * 255
        check(pixels.shape[0] >= 300 and pixels.shape[1] >= 300, f"{name}: {pixels.shape}")
        for run, rgb in COLOURS.items():
            # Pixels within 12 levels of the run's line colour (antialiasing blends the rest).
            count = int((numpy.abs(pixels - numpy.array(rgb)).max(axis=2) <= 12).sum())
            if run in runs:
                check(count >= 100, f"{name}: the {run} run is not drawn ({count} pixels)")
            else:
                check(count == 0, f"{name}: a {run} line is drawn but should not be ({count})")
    if failures:
        sys.exit(f"{len(failures)} figure checks failed")
    print("all figure checks passed")


if __name__ == "__main__":
    main()
