"""Models, transforms, limits and the differential drive against their closed forms, round trips,
and bad arrays rejected by name."""
import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
import pytest
import unicycle_control as uc

rng = np.random.default_rng(20261215)


def random_pose() -> NDArray[np.float64]:
    return np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-math.pi, math.pi)])


def test_kinematic_model_is_equation_1() -> None:
    for _ in range(20):
        pose, (v, w) = random_pose(), rng.uniform(-2, 2, 2)
        dot = uc.KinematicModel().derivative(pose, [v, w])
        assert dot.shape == (3,) and dot.dtype == np.float64
        np.testing.assert_allclose(dot, [v * math.cos(pose[2]), v * math.sin(pose[2]), w],
                                   rtol=0, atol=1e-15)


def test_dynamic_model_is_equation_2() -> None:
    model = uc.DynamicModel(uc.DynamicModelParams(mass=4.0, inertia=2.5))
    state = np.r_[random_pose(), 0.7, -0.3]
    dot = model.derivative(state, [2.0, -1.0])
    np.testing.assert_allclose(
        dot, [0.7 * math.cos(state[2]), 0.7 * math.sin(state[2]), -0.3, 2.0 / 4.0, -1.0 / 2.5],
        rtol=0, atol=1e-15)


def test_transforms_round_trip() -> None:
    model = uc.DynamicModelParams()
    for _ in range(50):
        pose = random_pose()
        np.testing.assert_allclose(uc.pose_from_integrator(uc.to_integrator(pose)), pose,
                                   rtol=0, atol=1e-12)
        velocity = rng.uniform(-2, 2, 2)
        u = uc.velocity_to_integrator_input(pose, velocity)
        np.testing.assert_allclose(uc.integrator_input_to_velocity(pose, u), velocity,
                                   rtol=0, atol=1e-12)
        state = np.r_[pose, rng.uniform(-1, 1, 2)]
        np.testing.assert_allclose(uc.state_from_double_integrator(uc.to_double_integrator(state)),
                                   state, rtol=0, atol=1e-12)
        wrench = rng.uniform(-20, 20, 2)
        u = uc.wrench_to_integrator_input(state, wrench, model)
        np.testing.assert_allclose(uc.integrator_input_to_wrench(state, u, model), wrench,
                                   rtol=0, atol=1e-11)


def test_coordinates_are_equation_3() -> None:
    x, y, theta = 0.4, -1.3, 0.8
    z2 = x * math.cos(theta) + y * math.sin(theta)
    z3 = x * math.sin(theta) - y * math.cos(theta)
    np.testing.assert_allclose(uc.to_power_form([x, y, theta]), [theta, z2, z3], atol=1e-15)
    np.testing.assert_allclose(uc.to_integrator([x, y, theta]),
                               [theta, z2, theta * z2 - 2 * z3], atol=1e-15)
    assert uc.singularity_measure([3.0, 4.0, 10.0]) == pytest.approx(2.0, abs=1e-15)
    assert uc.singularity_measure([0.0, 0.0, 1.0]) == math.inf
    assert uc.singularity_measure([0.0, 0.0, 0.0]) == 0.0
    assert uc.wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2, abs=1e-15)


def test_limits_clamp_or_keep_the_direction() -> None:
    clamp = uc.VelocityLimits(max_speed=1.0, max_turn_rate=2.0)
    np.testing.assert_array_equal(uc.limit([3.0, -1.0], clamp), [1.0, -1.0])
    keep = uc.VelocityLimits(max_speed=1.0, max_turn_rate=2.0, mode=uc.LimitMode.PRESERVE_DIRECTION)
    np.testing.assert_allclose(uc.limit([3.0, -1.0], keep), [1.0, -1.0 / 3.0], atol=1e-15)
    np.testing.assert_array_equal(uc.limit([math.nan, 80.0], uc.WrenchLimits()), [0.0, 50.0])


def test_differential_drive_round_trips_and_rolls() -> None:
    drive = uc.DifferentialDrive(uc.DifferentialDriveParams(wheel_radius=0.1, track_width=0.5))
    # Turning on the spot at 1 rad/s: the wheels roll 0.25 m/s in opposite directions.
    np.testing.assert_allclose(drive.wheel_speeds([0.0, 1.0]), [-2.5, 2.5], atol=1e-15)
    for _ in range(20):
        velocity, wrench = rng.uniform(-1, 1, 2), rng.uniform(-5, 5, 2)
        np.testing.assert_allclose(drive.velocity(drive.wheel_speeds(velocity)), velocity,
                                   atol=1e-14)
        np.testing.assert_allclose(drive.wrench(drive.wheel_torques(wrench)), wrench, atol=1e-13)
    fast = drive.achievable_velocity([10.0, 0.0])
    assert np.all(np.abs(drive.wheel_speeds(fast)) <= drive.params.max_wheel_speed + 1e-12)


@pytest.mark.parametrize("value, error, words", [
    ([1.0, 2.0], ValueError, "pose must have shape (3,), got (2,)"),
    (np.zeros((3, 1)), ValueError, "pose must have shape (3,), got (3, 1)"),
    ([[1, 2], [3]], ValueError, "pose must be 3 real numbers"),
    ("abc", TypeError, "pose must hold real numbers"),
    (None, TypeError, "pose must hold real numbers"),
    (np.zeros(3, dtype=complex), TypeError, "pose must hold real numbers, got dtype complex128"),
])
def test_bad_arrays_are_refused_by_argument_name(value: Any, error: type[Exception],
                                                 words: str) -> None:
    with pytest.raises(error) as info:
        uc.KinematicModel().derivative(value, [0.0, 0.0])
    assert words in str(info.value)


def test_any_real_array_like_is_accepted() -> None:
    expected = uc.to_integrator(np.array([1.0, 2.0, 0.5]))
    values: tuple[ArrayLike, ...] = ([1, 2, 0.5], (1.0, 2.0, 0.5),
                                     np.array([1, 2, 0.5], dtype=np.float32))
    for value in values:
        np.testing.assert_allclose(uc.to_integrator(value), expected, atol=1e-7)


Record = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64],
               NDArray[np.float64], NDArray[np.float64]]


def exact_record(mass: float, linear_drag: float, inertia: float, angular_drag: float,
                 samples: int = 2000, period: float = 0.01) -> Record:
    """Piecewise-constant commands on m dv/dt = F - d v (and the same in omega), integrated in
    closed form over each held interval."""
    gen = np.random.default_rng(7)
    t = np.arange(samples) * period
    force = np.repeat(gen.uniform(-20, 20, samples // 40 + 1), 40)[:samples]
    torque = np.repeat(gen.uniform(-4, 4, samples // 40 + 1), 40)[:samples]

    def response(u: NDArray[np.float64], m: float, d: float) -> NDArray[np.float64]:
        x = np.zeros(samples)
        for k in range(samples - 1):
            rest = u[k] / d
            x[k + 1] = rest + (x[k] - rest) * math.exp(-d / m * period)
        return x

    return t, force, torque, response(force, mass, linear_drag), response(torque, inertia,
                                                                          angular_drag)


def test_identify_dynamics_recovers_the_plant() -> None:
    t, f, n, v, w = exact_record(14.0, 0.6, 0.79, 0.3)
    fit = uc.identify_dynamics(time=t, force=f, torque=n, speed=list(v), turn_rate=w)
    assert fit.linear.inertia == pytest.approx(14.0, rel=1e-5)
    assert fit.linear.drag == pytest.approx(0.6, rel=1e-5)
    assert fit.angular.inertia == pytest.approx(0.79, rel=1e-5)
    assert fit.angular.drag == pytest.approx(0.3, rel=1e-5)
    assert abs(fit.linear.coulomb) < 1e-5 and abs(fit.angular.coulomb) < 1e-5  # none in the plant
    assert "coulomb=" in repr(fit.linear)
    assert fit.model().mass == fit.linear.inertia and fit.model().inertia == fit.angular.inertia
    assert repr(fit).startswith("DynamicsFit(linear=ChannelFit(inertia=14.0")
    robot = uc.DynamicRobot(model=fit.model(), max_force=30.0, max_torque=4.0)
    assert uc.tune_practical(robot).model.mass == pytest.approx(14.0, rel=1e-5)


def test_identify_dynamics_names_what_it_refuses() -> None:
    t, f, n, v, w = exact_record(14.0, 0.6, 0.79, 0.3, samples=200)
    with pytest.raises(uc.InvalidParameter) as e:
        uc.identify_dynamics(t, f, n, v[:-1], w)
    assert e.value.field == "ExcitationRecord::speed"
    with pytest.raises(uc.InvalidParameter) as e:
        uc.identify_dynamics(t, np.zeros_like(f), n, np.zeros_like(v), w)
    assert e.value.field == "ExcitationRecord::force"
    with pytest.raises(ValueError, match="turn_rate must be 1-D"):
        uc.identify_dynamics(t, f, n, v, np.c_[w, w])
    with pytest.raises(TypeError, match="time must hold real numbers"):
        uc.identify_dynamics(["a"] * 200, f, n, v, w)
