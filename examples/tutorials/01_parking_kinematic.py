"""Tutorial 1: the paper's kinematic controller parks a unicycle sideways.

The Python mirror of 01_parking_kinematic.cpp (read that one for the idea): parallel parking
from (0, 2, 0), which starts on the singular set x1 = x2 = 0 where eta is infinite, so the
singularity law (7) acts first and the invariant-manifold law (6) finishes.
"""
import sys

import numpy as np
import unicycle_control as uc

controller = uc.KinematicController()  # Table 1's gains, eta_bar = 3
start = [0.0, 2.0, 0.0]  # (x [m], y [m], theta [rad])

x = uc.to_integrator(start)
first = "singularity (7)" if controller.select_law(start) == uc.Law.SINGULARITY else "invariant (6)"
print(f"start x = ({x[0]:.6f}, {x[1]:.6f}, {x[2]:.6f}), eta = {uc.singularity_measure(x):f}, "
      f"first law: {first}")

# The closed loop (1a) with the controller, RK4 at 1 ms for 20 s, every step recorded.
run = uc.simulate(uc.KinematicModel(), controller, start, uc.SimulationOptions(dt=1e-3, duration=20))

print(f"switches: {run.switch_count}")
for t in run.switch_times:
    print(f"  to the other law at t = {t:.3f} s")

# Settling: the first time after which the robot stays within 2 cm of the goal.
outside = np.hypot(run.state[:, 0], run.state[:, 1]) > 0.02
settled = run.t[outside][-1] if outside.any() else 0.0
end = run.state[-1]
print(f"within 2 cm from t = {settled:.3f} s")
print(f"at t = {run.t[-1]:.1f} s: ({end[0]:.6f}, {end[1]:.6f}, {end[2]:.6f})")

parked = np.linalg.norm(end) < 1e-3
print("parked" if parked else "NOT parked")
sys.exit(0 if parked else 1)
