"""Tutorial 7: sampled data as a robot has it: a noisy measurement and a late command.

The Python mirror of 07_noise_and_delay.cpp: the pose measured with 1 cm and 1 degree of
Gaussian noise (NumPy's RandomState is std::mt19937, and the same Box-Muller, so both see the
same numbers), each command applied one control period late, the practical kinematic mode tuned
for that noise, and the goal held within 3 cm and 3 degrees over the last 10 s.
"""
import math
import sys

import numpy as np
from numpy.typing import NDArray
import unicycle_control as uc

generator = np.random.RandomState(2007)


def gaussian() -> float:
    """One N(0, 1) sample by Box-Muller from two raw 32-bit draws."""
    a, b = generator.randint(0, 2**32, size=2, dtype=np.uint64)
    u1 = (float(a) + 1.0) / 4294967296.0  # (0, 1]
    u2 = float(b) / 4294967296.0  # [0, 1)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


SIGMA_POSITION, SIGMA_HEADING = 0.01, math.pi / 180.0  # 1 cm, 1 degree


def measure(t: float, pose: NDArray[np.float64]) -> list[float]:
    dx, dy = SIGMA_POSITION * gaussian(), SIGMA_POSITION * gaussian()
    return [pose[0] + dx, pose[1] + dy, pose[2] + SIGMA_HEADING * gaussian()]


pending = np.zeros(2)  # the command sent one period ago


def actuate(t: float, pose: NDArray[np.float64],
            command: NDArray[np.float64]) -> NDArray[np.float64]:
    global pending
    applied, pending = pending, command
    return applied


robot = uc.KinematicRobot(control_period=0.05, position_noise=SIGMA_POSITION)  # |v| <= 1, |w| <= 2
loop = uc.ControlLoop(uc.tune_practical(robot), uc.practical_loop_params())
loop.set_goal([0.0, 0.0, 0.0])
run = uc.simulate_sampled(uc.KinematicModel(), loop, [2.0, 1.0, 0.5],
                          uc.SampledSimulationOptions(control_period=0.05, physics_dt=1e-3,
                                                      duration=40),
                          measure=measure, actuate=actuate)

# Held: the true pose within 3 cm and 3 degrees over the last 10 s.
last = run.t >= 30.0
worst_distance = np.hypot(run.state[last, 0], run.state[last, 1]).max()
worst_heading = max(abs(uc.wrap_angle(theta)) for theta in run.state[last, 2])
print(f"over the last 10 s: within {worst_distance:.4f} m and {math.degrees(worst_heading):.4f} deg "
      f"of the goal; switches {loop.switch_count}")
held = worst_distance < 0.03 and worst_heading < 3.0 * math.pi / 180.0
print("held the goal" if held else "did NOT hold the goal")
sys.exit(0 if held else 1)
