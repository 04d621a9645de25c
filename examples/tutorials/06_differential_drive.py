"""Tutorial 6: a differential-drive base, its wheels in the loop.

The Python mirror of 06_differential_drive.cpp: the practical dynamic controller tuned to the
largest |F|, |N| box inside the wheels' torque diamond, the wheels applied by the actuator hook,
which counts the updates where they could not deliver the command.
"""
import sys

import numpy as np
from numpy.typing import NDArray
import unicycle_control as uc

wheels = uc.DifferentialDriveParams(wheel_radius=0.1, track_width=0.5, max_wheel_torque=2.0)
drive = uc.DifferentialDrive(wheels)

# Both wheels at +-max: F = 2 tau / r, N = b tau / r. The box inside the diamond has half of each.
robot = uc.DynamicRobot(  # Table 1's m = 10 kg, I = 15 kg m^2
    max_force=0.5 * 2.0 * wheels.max_wheel_torque / wheels.wheel_radius,  # 20 N
    max_torque=0.5 * wheels.track_width * wheels.max_wheel_torque / wheels.wheel_radius,  # 5 N m
    control_period=0.02)
loop = uc.ControlLoop(uc.tune_practical(robot), uc.practical_loop_params())
loop.set_goal([1.0, 0.5, 0.0])

saturated = 0
max_tau = 0.0


def actuate(t: float, state: NDArray[np.float64],
            command: NDArray[np.float64]) -> NDArray[np.float64]:
    """What the wheels deliver of the command; counts the updates they could not."""
    global saturated, max_tau
    applied = drive.achievable_wrench(command)
    if np.linalg.norm(applied - command) > 1e-12:
        saturated += 1
    max_tau = max(max_tau, np.abs(drive.wheel_torques(applied)).max())
    return applied


run = uc.simulate_sampled(uc.DynamicModel(), loop, [0.0, 0.0, 0.0, 0.0, 0.0],
                          uc.SampledSimulationOptions(control_period=0.02, physics_dt=1e-3,
                                                      duration=60),
                          actuate=actuate)
at_goal = run.status == int(uc.LoopStatus.GOAL_REACHED)
reached = run.t[at_goal][0] if at_goal.any() else -1.0
print(f"reached (1, 0.5, 0) at t = {reached:.2f} s; wheels saturated in {saturated} of {len(run)} "
      f"updates; largest wheel torque {max_tau:.4f} N m")
ok = reached >= 0 and saturated == 0
print("reached, the wheels never saturated" if ok else "NOT as expected")
sys.exit(0 if ok else 1)
