"""Tutorial 4: a control loop to any goal pose, as robot code runs it.

The Python mirror of 04_control_loop.cpp: ControlLoop.update(t, measured) once per 10 ms with
the paper's dynamic controller, its command held while the "robot" (the dynamic model, here
integrated by a hand-written RK4 at 1 ms) moves, until the loop reports the goal reached.
"""
import math
import sys

import numpy as np
from numpy.typing import NDArray
import unicycle_control as uc

PERIOD = 0.01  # control period [s], 100 Hz
PHYSICS = 1e-3  # the simulated robot's RK4 step [s]
robot = uc.DynamicModel()  # Table 1's m and I


def rk4(state: NDArray[np.float64], command: NDArray[np.float64],
        dt: float) -> NDArray[np.float64]:
    """One classical RK4 step of the robot with the command held."""
    def f(s: NDArray[np.float64]) -> NDArray[np.float64]:
        return robot.derivative(s, command)

    k1 = f(state)
    k2 = f(state + dt / 2 * k1)
    k3 = f(state + dt / 2 * k2)
    k4 = f(state + dt * k3)
    step: NDArray[np.float64] = state + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return step


loop = uc.ControlLoop(uc.DynamicControllerParams())  # the paper's dynamic controller, Table 1
goal = np.array([2.0, 1.0, math.pi / 2])
loop.set_goal(goal)

state = np.zeros(5)  # at the origin, at rest
t = 0.0
for k in range(6001):
    if loop.goal_reached:
        break
    t = k * PERIOD
    out = loop.update(t, state)  # measured = true state in this simulation
    if k % 500 == 0:
        law = "invariant  " if out.law == uc.Law.INVARIANT else "singularity"
        print(f"t = {t:5.1f} s  distance {math.hypot(*(state[:2] - goal[:2])):.6f} m  law {law}  "
              f"(F, N) = ({out.command[0]:.6f}, {out.command[1]:.6f})")
    for _ in range(10):
        state = rk4(state, out.command, PHYSICS)

reached = loop.goal_reached
print(f"goal {'reached' if reached else 'NOT reached'} at t = {t:.2f} s after "
      f"{loop.switch_count} switches of law")
print(f"final ({state[0]:.6f}, {state[1]:.6f}, {state[2]:.6f}) v = {state[3]:.6f} "
      f"omega = {state[4]:.6f}")
sys.exit(0 if reached else 1)
