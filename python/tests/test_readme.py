"""README's Python section runs as written, and its control loop keeps to the limits it says."""
import pathlib
import re
from typing import Any

import unicycle_control as uc

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def readme_python() -> str:
    section = README.read_text().split("## From Python", 1)[1]
    found = re.search(r"```python\n(.*?)```", section, re.S)
    assert found, "README's Python section has no python block"
    return found.group(1)


def test_readme_python_block_runs_and_its_loop_keeps_the_robots_limits() -> None:
    namespace: dict[str, Any] = {}
    exec(compile(readme_python(), str(README), "exec"), namespace)  # noqa: S102 - our README
    robot, loop, out = namespace["robot"], namespace["loop"], namespace["out"]
    assert namespace["run"].switch_count == 1  # the paper's parking: one switch
    assert abs(out.command[0]) <= robot.max_speed and abs(out.command[1]) <= robot.max_turn_rate
    # and all the way to the goal, from the pose README starts it at
    pose = [1.0, 0.5, 0.2]
    run = uc.simulate_sampled(uc.KinematicModel(), loop, pose,
                              uc.SampledSimulationOptions(control_period=0.02, physics_dt=1e-3,
                                                           duration=30))
    assert abs(run.applied[:, 0]).max() <= robot.max_speed + 1e-12
    assert abs(run.applied[:, 1]).max() <= robot.max_turn_rate + 1e-12
    assert loop.goal_reached
