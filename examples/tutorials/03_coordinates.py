"""Tutorial 3: the coordinates the controllers work in, and back.

The Python mirror of 03_coordinates.cpp: a pose to the power form z (2) and the nonholonomic
integrator x (3), eta, the law the kinematic controller picks, its command as (v, omega) and as
(u1, u2) by (4), the dynamic state's rho (5), and the three round trips.
"""
import sys

import numpy as np
import unicycle_control as uc

pose = np.array([1.0, -0.5, 0.3])  # (x [m], y [m], theta [rad])
z = uc.to_power_form(pose)
x = uc.to_integrator(pose)
print(f"pose  ({pose[0]:.6f}, {pose[1]:.6f}, {pose[2]:.6f})")
print(f"z (2) ({z[0]:.6f}, {z[1]:.6f}, {z[2]:.6f})")
print(f"x (3) ({x[0]:.6f}, {x[1]:.6f}, {x[2]:.6f}), eta = {uc.singularity_measure(x):.6f}")

# The kinematic controller's law choice and command at this pose, in both coordinates.
controller = uc.KinematicController()  # eta_bar = 3
out = controller.compute(pose)
u = uc.velocity_to_integrator_input(pose, out.input)
law = "invariant (6)" if out.law == uc.Law.INVARIANT else "singularity (7)"
print(f"law {law}: (v, omega) = ({out.input[0]:.6f}, {out.input[1]:.6f}), "
      f"(u1, u2) = ({u[0]:.6f}, {u[1]:.6f})")

# The dynamic state adds (v, omega); rho = (x1, x2, x3, x1', x2') of (5).
state = np.array([1.0, -0.5, 0.3, 0.4, -0.2])
rho = uc.to_double_integrator(state)
print("rho (5) (" + ", ".join(f"{c:.6f}" for c in rho) + ")")

# Round trips: pose -> x -> pose, (v, omega) -> u -> (v, omega), state -> rho -> state.
worst = max(np.abs(uc.pose_from_integrator(x) - pose).max(),
            np.abs(uc.integrator_input_to_velocity(pose, u) - out.input).max(),
            np.abs(uc.state_from_double_integrator(rho) - state).max())
print(f"round trips exact to {'1e-12' if worst < 1e-12 else 'LESS THAN 1e-12'}")
sys.exit(0 if worst < 1e-12 else 1)
