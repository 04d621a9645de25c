"""simulate() and simulate_sampled() against the C++ parallel_parking example (its summary and
its CSV), the closed loops of docs/derivations.md (sections 5, 6), and the hooks."""
import csv
import math
import os
import re
import subprocess
from typing import Any

import numpy as np
from numpy.typing import NDArray
import pytest
import unicycle_control as uc

START = [0.0, 2.0, 0.0, 0.0, 0.0]  # Section IV: parallel parking from (0, 2, 0) at rest
COLUMNS = ("t", "x", "y", "theta", "v", "omega", "F", "N", "mode")


Columns = dict[str, NDArray[np.float64]]


def run_example(binary: str, work_dir: str, name: str,
                *args: str) -> tuple[str, dict[str, Columns]]:
    path = os.path.join(work_dir, name)
    result = subprocess.run([binary, "--csv", path, *args], capture_output=True, text=True,
                            check=True)
    columns: dict[str, dict[str, list[float]]] = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            run = columns.setdefault(row["controller"], {c: [] for c in COLUMNS})
            for c in COLUMNS:
                run[c].append(float(row[c]))
    os.remove(path)
    arrays = {k: {c: np.array(v) for c, v in run.items()} for k, run in columns.items()}
    return result.stdout, arrays


def summary(stdout: str, controller: str) -> tuple[int, str, str]:
    """The example's 'switches N at t = ...' and 'settling time' lines for one controller."""
    block = stdout.split("\n" + controller, 1)[1].split("\n\n")[0]
    switches = re.search(r"switches\s+(\d+) at t = (.*) s\n", block)
    settling = re.search(r"settling time\s+([0-9.]+) s", block)
    assert switches and settling, block
    return int(switches.group(1)), switches.group(2), settling.group(1)


def settling_time(trajectory: uc.Trajectory, band: float = 0.02) -> float:
    """As the example defines it: the last time the distance exceeds 2 % of the initial one."""
    distance = np.hypot(trajectory.state[:, 0], trajectory.state[:, 1])
    outside = np.nonzero(distance > band * distance[0])[0]
    return max(0.0, float(trajectory.t[outside[-1]]))


def assert_same_run(trajectory: uc.Trajectory, example: Columns) -> None:
    assert trajectory.state.shape == (len(example["t"]), 5)
    np.testing.assert_allclose(trajectory.t, example["t"], rtol=0, atol=1e-12)
    for j, c in enumerate(("x", "y", "theta", "v", "omega")):
        np.testing.assert_allclose(trajectory.state[:, j], example[c], rtol=1e-12, atol=1e-12)
    for j, c in enumerate(("F", "N")):
        np.testing.assert_allclose(trajectory.command[:, j], example[c], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(trajectory.law, example["mode"])


def parking_controllers() -> dict[str, Any]:
    constrained = uc.VelocityTrackingParams(limits=uc.WrenchLimits(max_force=50.0, max_torque=50.0))
    return {"kinematic": uc.TrackedKinematicController(uc.VelocityTrackingParams()),
            "constrained": uc.TrackedKinematicController(constrained),
            "dynamic": uc.DynamicController(uc.DynamicControllerParams(eta_bar=3.0))}


def test_parking_matches_the_cpp_example(parking_binary: str, work_dir: str) -> None:
    stdout, example = run_example(parking_binary, work_dir, "parking.csv", "--duration", "30")
    model = uc.DynamicModel(uc.DynamicModelParams(mass=10.0, inertia=15.0))
    for name, controller in parking_controllers().items():
        run = uc.simulate(model, controller, START, uc.SimulationOptions(dt=1e-3, duration=30.0))
        switches, times, settling = summary(stdout, name)
        assert run.switch_count == switches == 1  # the paper: one switch each
        assert " ".join(f"{t:.3f}" for t in run.switch_times) == times
        assert f"{settling_time(run):.2f}" == settling
        assert_same_run(run, example[name])
        np.testing.assert_array_equal(run.applied, run.command)
        assert np.all(run.status == int(uc.LoopStatus.RUNNING))


def test_sampled_parking_matches_the_cpp_example(parking_binary: str, work_dir: str) -> None:
    stdout, example = run_example(parking_binary, work_dir, "sampled.csv", "--controller",
                                  "dynamic", "--control-period", "0.01", "--duration", "30")
    loop = uc.ControlLoop(uc.DynamicControllerParams())
    run = uc.simulate_sampled(uc.DynamicModel(), loop, START,
                              uc.SampledSimulationOptions(control_period=0.01, physics_dt=1e-3,
                                                          duration=30.0))
    switches, times, settling = summary(stdout, "dynamic")
    assert run.switch_count == loop.switch_count == switches
    assert " ".join(f"{t:.3f}" for t in loop.switch_times) == times
    assert f"{settling_time(run):.2f}" == settling
    assert_same_run(run, example["dynamic"])


def test_kinematic_invariant_closed_loop_is_exponential() -> None:
    # docs/derivations.md, section 5, law (6): r = r0 exp(-k1 t), x3 = x3(0) exp(-k2 t) exactly.
    start = uc.pose_from_integrator([0.8, -0.6, 0.5])  # r0 = 1, eta = 0.5 < eta_bar
    run = uc.simulate(uc.KinematicModel(), uc.KinematicController(), start,
                      uc.SimulationOptions(dt=1e-3, duration=5.0))
    assert run.state.shape == (5001, 3) and np.all(run.law == int(uc.Law.INVARIANT))
    x, y, theta = run.state.T
    z2 = x * np.cos(theta) + y * np.sin(theta)
    z3 = x * np.sin(theta) - y * np.cos(theta)
    r = np.hypot(theta, z2)
    x3 = theta * z2 - 2 * z3
    np.testing.assert_allclose(r, np.exp(-0.6 * run.t), rtol=1e-9, atol=0)
    np.testing.assert_allclose(x3, 0.5 * np.exp(-0.9 * run.t), rtol=1e-9, atol=0)
    lyapunov = 0.5 * (r * r + x3 * x3)
    assert np.all(np.diff(lyapunov) < 0)


def test_dynamic_invariant_closed_loop_is_the_damped_oscillator() -> None:
    # docs/derivations.md, section 6, law (8): x3'' + k2 x3' + k3 x3 = 0; at rest x3'(0) = 0.
    k2, k3 = 0.75, 0.25
    start = np.r_[uc.pose_from_integrator([0.8, -0.6, 0.5]), 0.0, 0.0]
    run = uc.simulate(uc.DynamicModel(), uc.DynamicController(), start,
                      uc.SimulationOptions(dt=1e-3, duration=5.0))
    assert np.all(run.law == int(uc.Law.INVARIANT))
    x, y, theta = run.state[:, 0], run.state[:, 1], run.state[:, 2]
    z2 = x * np.cos(theta) + y * np.sin(theta)
    z3 = x * np.sin(theta) - y * np.cos(theta)
    x3 = theta * z2 - 2 * z3
    a, b = k2 / 2, math.sqrt(k3 - k2 * k2 / 4)
    expected = 0.5 * np.exp(-a * run.t) * (np.cos(b * run.t) + a / b * np.sin(b * run.t))
    np.testing.assert_allclose(x3, expected, rtol=0, atol=1e-9)


def test_arrays_have_their_shapes_and_types() -> None:
    run = uc.simulate(uc.KinematicModel(), uc.PracticalKinematicController(), [1.0, 1.0, 0.5],
                      uc.SimulationOptions(dt=0.01, duration=1.0))
    assert len(run) == 101 and run.t.shape == (101,) and run.state.shape == (101, 3)
    assert run.command.shape == run.applied.shape == (101, 2)
    assert run.t.dtype == run.state.dtype == np.float64 and run.law.dtype == np.int8
    np.testing.assert_allclose(run.t, np.arange(101) * 0.01, rtol=0, atol=1e-12)


def test_wrong_pairs_and_arrays_are_refused() -> None:
    with pytest.raises(TypeError):  # a kinematic controller on the dynamic model
        uc.simulate(uc.DynamicModel(), uc.KinematicController(), START)  # type: ignore[call-overload]
    with pytest.raises(ValueError, match=r"initial must have shape \(5,\), got \(3,\)"):
        uc.simulate(uc.DynamicModel(), uc.DynamicController(), [0.0, 2.0, 0.0])
    with pytest.raises(TypeError, match="initial must hold real numbers"):
        uc.simulate(uc.KinematicModel(), uc.KinematicController(), ["a", "b", "c"])
    loop = uc.ControlLoop(uc.PracticalKinematicParams())
    with pytest.raises(TypeError, match="different state than a DynamicModel"):
        uc.simulate_sampled(uc.DynamicModel(), loop, START)
    with pytest.raises(uc.InvalidParameter, match="SampledSimulationOptions::physics_dt"):
        uc.simulate_sampled(uc.KinematicModel(), loop, [1.0, 1.0, 0.0],
                            uc.SampledSimulationOptions(control_period=0.01, physics_dt=0.02))


def test_hooks_are_called_and_checked() -> None:
    options = uc.SampledSimulationOptions(control_period=0.01, duration=5.0)
    plain = uc.simulate_sampled(uc.KinematicModel(), uc.ControlLoop(uc.PracticalKinematicParams()),
                                [1.0, 1.0, 0.0], options)
    same = uc.simulate_sampled(uc.KinematicModel(), uc.ControlLoop(uc.PracticalKinematicParams()),
                               [1.0, 1.0, 0.0], options, measure=lambda t, x: x,
                               actuate=lambda t, x, u: u)
    np.testing.assert_array_equal(plain.state, same.state)
    frozen = uc.simulate_sampled(uc.KinematicModel(), uc.ControlLoop(uc.PracticalKinematicParams()),
                                 [1.0, 1.0, 0.0], options, actuate=lambda t, x, u: np.zeros(2))
    assert np.all(frozen.state == [1.0, 1.0, 0.0]) and np.any(frozen.command != 0)
    np.testing.assert_array_equal(frozen.applied, 0.0)
    loop = uc.ControlLoop(uc.PracticalKinematicParams())
    with pytest.raises(ValueError, match=r"measure's return value must have shape \(3,\)"):
        uc.simulate_sampled(uc.KinematicModel(), loop, [1.0, 1.0, 0.0], options,
                            measure=lambda t, x: x[:2])
    with pytest.raises(ZeroDivisionError):
        uc.simulate_sampled(uc.KinematicModel(), loop, [1.0, 1.0, 0.0], options,
                            measure=lambda t, x: 1 / 0)


def test_practical_loop_reaches_the_goal_under_noise() -> None:
    rng = np.random.default_rng(3)
    reached = 0
    for _ in range(20):
        start = np.r_[rng.uniform(-2, 2, 2), rng.uniform(-math.pi, math.pi)]
        loop = uc.ControlLoop(uc.PracticalKinematicParams(),
                              uc.ControlLoopParams(stop_at_goal=True, settle_updates=3),
                              uc.VelocityLimits(max_speed=1.0, max_turn_rate=2.0))
        run = uc.simulate_sampled(
            uc.KinematicModel(), loop, start, uc.SampledSimulationOptions(duration=60.0),
            measure=lambda t, x: x + rng.normal(0.0, [0.01, 0.01, math.radians(1)]))
        assert np.all(np.isfinite(run.state))
        assert np.max(np.abs(run.command[:, 1])) <= 2.0 + 1e-12
        end = run.state[-1]
        reached += math.hypot(end[0], end[1]) < 0.05 and abs(uc.wrap_angle(end[2])) < 0.05
    assert reached == 20
