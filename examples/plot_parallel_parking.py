#!/usr/bin/python3
"""Render the counterparts of DeVon & Bretl's Figs. 2-6 from parallel_parking's CSV output.

usage: plot_parallel_parking.py RUN.csv OUTPUT_DIR

RUN.csv is written by `parallel_parking --csv RUN.csv` (all three controllers). Writes
fig2_kinematic_wrench.png, fig3_constrained_dynamic_wrench.png, fig4_paths.png,
fig5_velocities.png and fig6_switching.png into OUTPUT_DIR. Needs matplotlib (Debian:
python3-matplotlib); runs headless.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The paper's colours: kinematic red, constrained kinematic purple, dynamic green.
STYLE = {
    "kinematic": ("tab:red", "kinematic (unconstrained)"),
    "constrained": ("tab:purple", "constrained kinematic"),
    "dynamic": ("tab:green", "dynamic"),
}
COLUMNS = ("t", "x", "y", "theta", "v", "omega", "F", "N", "mode")


def load(path):
    runs = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in ("controller",) + COLUMNS if c not in reader.fieldnames]
        if missing:
            sys.exit(f"{path}: missing columns {missing}")
        for row in reader:
            run = runs.setdefault(row["controller"], {c: [] for c in COLUMNS})
            for c in COLUMNS:
                run[c].append(float(row[c]))
    unknown = set(runs) - set(STYLE)
    if unknown:
        sys.exit(f"{path}: unknown controllers {sorted(unknown)}")
    return runs


def wrench_figure(runs, names, title, path):
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5.5))
    for name in names:
        if name not in runs:
            continue
        colour, label = STYLE[name]
        r = runs[name]
        axes[0].plot(r["t"], r["F"], color=colour, label=label)
        axes[1].plot(r["t"], r["N"], color=colour, label=label)
    axes[0].set_ylabel("pushing force F [N]")
    axes[1].set_ylabel("steering torque N [N m]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best")
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs = load(sys.argv[1])
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    order = [n for n in ("kinematic", "constrained", "dynamic") if n in runs]

    wrench_figure(runs, ["kinematic"], "Fig. 2: force and torque, kinematic controller",
                  os.path.join(out, "fig2_kinematic_wrench.png"))
    wrench_figure(runs, ["constrained", "dynamic"],
                  "Fig. 3: force and torque, constrained kinematic and dynamic",
                  os.path.join(out, "fig3_constrained_dynamic_wrench.png"))

    fig, ax = plt.subplots(figsize=(6.5, 5))
    for name in order:
        colour, label = STYLE[name]
        ax.plot(runs[name]["x"], runs[name]["y"], color=colour, label=label)
    first = runs[order[0]]
    ax.plot(first["x"][0], first["y"][0], "ko", label="start")
    ax.plot(0, 0, "k*", markersize=12, label="goal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("Fig. 4: (x, y) paths")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_paths.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5.5))
    for name in order:
        colour, label = STYLE[name]
        axes[0].plot(runs[name]["t"], runs[name]["v"], color=colour, label=label)
        axes[1].plot(runs[name]["t"], runs[name]["omega"], color=colour, label=label)
    axes[0].set_ylabel("forward speed v [m/s]")
    axes[1].set_ylabel("turning rate ω [rad/s]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best")
    axes[0].set_title("Fig. 5: forward speed and turning rate")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_velocities.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(len(order), 1, sharex=True, figsize=(7, 1.6 + 1.3 * len(order)),
                             squeeze=False)
    for ax, name in zip(axes[:, 0], order):
        colour, label = STYLE[name]
        r = runs[name]
        switches = sum(1 for a, b in zip(r["mode"], r["mode"][1:]) if a != b)
        ax.step(r["t"], r["mode"], where="post", color=colour,
                label=f"{label}: {switches} switch{'es' if switches != 1 else ''}")
        ax.set_yticks([0, 1])
        ax.set_yticklabels(["0 singularity", "1 invariant"])
        ax.set_ylim(-0.2, 1.3)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right")
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title("Fig. 6: active control law")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_switching.png"), dpi=110)
    plt.close(fig)
    print(f"wrote 5 figures to {out}")


if __name__ == "__main__":
    main()
