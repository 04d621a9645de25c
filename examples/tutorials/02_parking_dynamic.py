"""Tutorial 2: the same parking with a robot that is pushed, not steered.

The Python mirror of 02_parking_dynamic.cpp: the paper's dynamic controller (laws (8), (9)) and
the kinematic controller tracked in force and torque (Section IV-A), unlimited and with
|F| <= 10 N, |N| <= 10 N m, each parking the dynamic model from (0, 2, 0) at rest.
"""
import sys

import numpy as np
import unicycle_control as uc


def park(name: str,
         controller: uc.DynamicController | uc.TrackedKinematicController) -> bool:
    """Runs one controller on the dynamic model (Table 1's m and I) and reports."""
    start = [0.0, 2.0, 0.0, 0.0, 0.0]  # at rest beside the goal
    run = uc.simulate(uc.DynamicModel(), controller, start,
                      uc.SimulationOptions(dt=1e-3, duration=40))
    max_force = np.abs(run.command[:, 0]).max()
    end = run.state[-1]
    print(f"{name:<12} switches {run.switch_count}, first at t = {run.switch_times[0]:.3f} s, "
          f"max |F| {max_force:.3f} N, final distance {np.hypot(end[0], end[1]):.2e} m")
    return bool(np.linalg.norm(end) < 1e-2)


dynamic = park("dynamic", uc.DynamicController())  # Table 1, eta_bar = 3
tracked = park("tracked", uc.TrackedKinematicController())

bounds = uc.WrenchLimits(max_force=10.0, max_torque=10.0)  # [N], [N m], clamped per channel
constrained = park("constrained", uc.TrackedKinematicController(uc.VelocityTrackingParams(limits=bounds)))

parked = dynamic and tracked and constrained
print("all parked" if parked else "NOT all parked")
sys.exit(0 if parked else 1)
