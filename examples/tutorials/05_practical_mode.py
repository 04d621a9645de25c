"""Tutorial 5: the practical mode on a slow, sampled robot.

The Python mirror of 05_practical_mode.cpp: tune_practical() for |v| <= 0.5 m/s,
|omega| <= 1 rad/s at 20 Hz, then three starts (5 cm beside the goal, behind it facing away, far
off at an angle), each reached with the commands inside the limits.
"""
import sys

import numpy as np
import unicycle_control as uc

robot = uc.KinematicRobot(max_speed=0.5, max_turn_rate=1.0, control_period=0.05)
loop = uc.ControlLoop(uc.tune_practical(robot), uc.practical_loop_params())
loop.set_goal([0.0, 0.0, 0.0])

options = uc.SampledSimulationOptions(control_period=0.05, physics_dt=1e-3, duration=60)
everything = True
for start in ([0.0, 0.05, 0.0], [-3.0, 1.0, 3.1], [6.0, -4.0, 1.0]):
    loop.reset()  # a new run: forget the last one's law, latch and log (the goal stays)
    run = uc.simulate_sampled(uc.KinematicModel(), loop, start, options)
    at_goal = run.status == int(uc.LoopStatus.GOAL_REACHED)
    reached = run.t[at_goal][0] if at_goal.any() else -1.0
    max_v, max_w = np.abs(run.command).max(axis=0)
    farthest = np.hypot(run.state[:, 0], run.state[:, 1]).max()
    print(f"from ({start[0]:5.2f}, {start[1]:5.2f}, {start[2]:4.1f}): reached at t = {reached:6.2f} s, "
          f"|v| <= {max_v:.4f}, |omega| <= {max_w:.4f}, farthest {farthest:.4f} m, "
          f"switches {loop.switch_count}")
    everything = (everything and reached >= 0 and max_v <= robot.max_speed
                  and max_w <= robot.max_turn_rate)
print("every start reached within the limits" if everything else "NOT every start reached")
sys.exit(0 if everything else 1)
