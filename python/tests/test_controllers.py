"""Controllers and ControlLoop: law (6) in closed form, the hysteresis, finite commands on the
singular set, limits kept, and a non-finite measurement answered with zero and its status."""
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray
import pytest
import unicycle_control as uc

rng = np.random.default_rng(7)

KINEMATIC = [(uc.KinematicController, uc.KinematicControllerParams),
             (uc.PracticalKinematicController, uc.PracticalKinematicParams)]
DYNAMIC = [(uc.DynamicController, uc.DynamicControllerParams),
           (uc.TrackedKinematicController, uc.VelocityTrackingParams),
           (uc.PracticalDynamicController, uc.PracticalDynamicParams)]
LIMITS = {uc.KinematicControllerParams: uc.VelocityLimits,
          uc.PracticalKinematicParams: uc.VelocityLimits}


def integrator(pose: NDArray[np.float64]) -> tuple[float, float, float, float]:
    """(3) by hand: x1 = theta, x2 = z2, x3 = theta z2 - 2 z3."""
    x, y, theta = pose
    z2 = x * math.cos(theta) + y * math.sin(theta)
    z3 = x * math.sin(theta) - y * math.cos(theta)
    return theta, z2, theta * z2 - 2 * z3, z3


def test_kinematic_invariant_command_is_law_6() -> None:
    k1, k2 = 0.6, 0.9
    controller = uc.KinematicController()
    for _ in range(50):
        pose = rng.uniform(-2, 2, 3)
        x1, x2, x3, z3 = integrator(pose)
        r2 = x1 * x1 + x2 * x2
        u1 = -k1 * x1 + k2 * x3 / r2 * x2
        u2 = -k1 * x2 - k2 * x3 / r2 * x1
        expected = [u2 + z3 * u1, u1]  # v = u2 + z3 u1, omega = u1
        np.testing.assert_allclose(controller.command(pose, uc.Law.INVARIANT), expected,
                                   rtol=1e-12, atol=1e-12)
        eta = x3 / math.sqrt(r2)
        law = uc.Law.SINGULARITY if abs(eta) >= 3.0 else uc.Law.INVARIANT
        out = controller.compute(pose)
        assert out.law == law == controller.select_law(pose)
        np.testing.assert_array_equal(out.input, controller.command(pose, law))
        np.testing.assert_array_equal(controller(pose), out.input)


def test_hysteresis_needs_the_previous_law() -> None:
    params = uc.KinematicControllerParams(eta_bar=3.0, eta_hysteresis=1.0)
    controller = uc.KinematicController(params)
    pose = uc.pose_from_integrator([0.3, 0.4, 1.75])  # r = 0.5, eta = 3.5
    assert controller.compute(pose).law == uc.Law.SINGULARITY
    assert controller.compute(pose, uc.Law.INVARIANT).law == uc.Law.INVARIANT
    assert controller.compute(pose, previous=uc.Law.SINGULARITY).law == uc.Law.SINGULARITY
    assert controller.select_law(pose) == uc.Law.SINGULARITY
    assert controller.select_law(pose, uc.Law.INVARIANT) == uc.Law.INVARIANT
    assert controller.select_law(pose, previous=uc.Law.SINGULARITY) == uc.Law.SINGULARITY


EDITED = {uc.KinematicControllerParams: {"eta_bar": 2.5},
          uc.PracticalKinematicParams: {"max_speed": 0.5},
          uc.DynamicControllerParams: {"eta_hysteresis": 0.5},
          uc.VelocityTrackingParams: {"force_gain": 150.0},
          uc.PracticalDynamicParams: {"max_force": 15.0}}


@pytest.mark.parametrize("controller, params", KINEMATIC + DYNAMIC)
def test_controller_keeps_its_params(controller: Any, params: Any) -> None:
    p = params(**EDITED[params])
    c = controller(p)
    assert c.params == p != params()
    loop = uc.ControlLoop(p)
    assert loop.controller.params == p and type(loop.controller) is controller


@pytest.mark.parametrize("controller, params", KINEMATIC + DYNAMIC)
def test_commands_are_finite_on_the_singular_set_and_at_the_origin(controller: Any,
                                                                   params: Any) -> None:
    c = controller(params())
    for pose in ([0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, -1e-300, 0.0], [1e-300, 0.0, 0.0]):
        state = pose if c.state_size == 3 else pose + [0.0, 0.0]
        for law in (uc.Law.SINGULARITY, uc.Law.INVARIANT):
            assert np.all(np.isfinite(c.command(state, law))), (pose, law)
        out = c.compute(state)
        assert np.all(np.isfinite(out.input)) and out.law in (uc.Law.SINGULARITY, uc.Law.INVARIANT)
        assert np.all(np.isfinite(c.stop(state)))


def test_practical_kinematic_keeps_its_limits() -> None:
    params = uc.PracticalKinematicParams(max_speed=0.5, max_turn_rate=1.5)
    c = uc.PracticalKinematicController(params)
    for _ in range(200):
        v, w = c(rng.uniform(-5, 5, 3))
        assert abs(v) <= 0.5 + 1e-12 and abs(w) <= 1.5 + 1e-12


@pytest.mark.parametrize("controller, params", KINEMATIC + DYNAMIC)
def test_non_finite_measurement_commands_zero_with_its_status(controller: Any,
                                                              params: Any) -> None:
    limits = LIMITS.get(params, uc.WrenchLimits)()
    loop = uc.ControlLoop(params(), uc.ControlLoopParams(), limits)
    n = loop.state_size
    start = [1.0, 1.0, 0.0, 0.0, 0.0][:n]
    first = loop.update(0.0, start)
    assert first.status == uc.LoopStatus.RUNNING and np.any(first.command != 0)
    for t, measured in ((0.01, [math.nan] + start[1:]), (0.02, start[:-1] + [math.inf]),
                        (math.nan, start)):
        out = loop.update(t, measured)
        np.testing.assert_array_equal(out.command, [0.0, 0.0])
        assert out.status == uc.LoopStatus.INVALID_MEASUREMENT == loop.status
        np.testing.assert_array_equal(loop.command, [0.0, 0.0])
    assert loop.update(0.03, start).status == uc.LoopStatus.RUNNING


def test_loop_goal_frame_and_state_size_checks() -> None:
    loop = uc.ControlLoop(uc.KinematicControllerParams())
    assert loop.set_goal([1.0, 2.0, 0.5]) and list(loop.goal) == [1.0, 2.0, 0.5]
    assert not loop.set_goal([math.nan, 0.0, 0.0])
    # The robot exactly at the goal: within tolerance, a zero command.
    out = loop.update(0.0, [1.0, 2.0, 0.5])
    assert out.status == uc.LoopStatus.GOAL_REACHED
    np.testing.assert_allclose(out.command, [0.0, 0.0], atol=1e-15)
    with pytest.raises(ValueError, match=r"measured must have shape \(3,\), got \(5,\)"):
        loop.update(0.01, [1.0, 2.0, 0.5, 0.0, 0.0])
    with pytest.raises(TypeError):
        # mypy refuses this too: no overload pairs kinematic params with WrenchLimits
        uc.ControlLoop(uc.KinematicControllerParams(), uc.ControlLoopParams(),
                       uc.WrenchLimits())  # type: ignore[call-overload]


def test_safety_guard_stops_a_run_gone_wrong() -> None:
    loop = uc.ControlLoop(uc.KinematicControllerParams(),
                          uc.ControlLoopParams(safety=uc.SafetyGuard(max_distance_ratio=2.0)))
    assert loop.update(0.0, [1.0, 1.0, 0.0]).status == uc.LoopStatus.RUNNING
    out = loop.update(0.01, [5.0, 0.0, 0.0])  # 5 m away: beyond 2 x max(1.41 m, 1 m)
    assert out.status == uc.LoopStatus.SAFETY_STOP and loop.safety_stopped
    np.testing.assert_array_equal(out.command, [0.0, 0.0])
    loop.reset()
    assert not loop.safety_stopped


def test_stopping_state_is_the_state_but_where_the_controller_brakes() -> None:
    moving = np.array([0.1, -0.2, 0.3, 0.02, -0.01])
    for cls, params in DYNAMIC[:2]:
        assert np.array_equal(cls(params()).stopping_state(moving), moving)
    pose = moving[:3]
    for cls, params in KINEMATIC:
        assert np.array_equal(cls(params()).stopping_state(pose), pose)
    # Practical dynamic: straight braking, b = speed_bandwidth, unclamped at these speeds.
    p = uc.PracticalDynamicParams()
    rest = uc.PracticalDynamicController(p).stopping_state(moving)
    s = 0.02 / p.speed_bandwidth
    assert rest[0] == pytest.approx(0.1 + s * math.cos(0.3), abs=1e-12)
    assert rest[1] == pytest.approx(-0.2 + s * math.sin(0.3), abs=1e-12)
    assert rest[2] == pytest.approx(0.3 - 0.01 / p.turn_bandwidth, abs=1e-12)
    assert np.array_equal(rest[3:], moving[3:])


def test_update_goal_keeps_the_run_and_reports_jumps_and_stale_estimates() -> None:
    # An estimate equal to the goal is no update: the same commands as a loop without any.
    goal = (1.0, -0.5, 3.0)
    plain = uc.ControlLoop(uc.KinematicControllerParams())
    updated = uc.ControlLoop(uc.KinematicControllerParams())
    plain.set_goal(goal)
    updated.set_goal(goal)
    pose = (0.2, 0.4, -3.0)
    for k in range(5):
        a = plain.update(0.01 * k, pose)
        assert updated.update_goal(goal, 0.01 * k) == uc.GoalUpdate.UPDATED
        b = updated.update(0.01 * k, pose)
        assert a.command.tolist() == b.command.tolist()
    assert updated.update_goal(goal, 0.001) == uc.GoalUpdate.STALE
    assert updated.update_goal((math.nan, 0.0, 0.0)) == uc.GoalUpdate.REJECTED
    p = uc.ControlLoopParams()
    assert math.isinf(p.goal_jump_distance) and math.isinf(p.tolerance.lateral)
    p.goal_jump_distance = 0.05
    jumpy = uc.ControlLoop(uc.KinematicControllerParams(), p)
    jumpy.set_goal((0.0, 0.0, 0.0))
    assert not jumpy.is_jump((0.04, 0.0, 0.0)) and not jumpy.is_jump((0.0, 0.05, 0.0))
    assert jumpy.is_jump((0.0, 0.0501, 0.0))
    assert jumpy.update_goal((0.04, 0.0, 0.0)) == uc.GoalUpdate.UPDATED
    assert jumpy.update_goal((0.1, 0.0, 0.0)) == uc.GoalUpdate.RESTARTED
    assert jumpy.goal.tolist() == [0.1, 0.0, 0.0]


def test_practical_dynamic_reference_track_and_the_loop_disturbance_estimate() -> None:
    # reference() and track() with no disturbance are compute(); a ControlLoop with the observer
    # on measures F - m dv/dt from its held command and low-passes it at b_d.
    p = uc.PracticalDynamicParams()
    p.model.mass, p.model.inertia = 12.5, 0.8
    p.speed_bandwidth, p.turn_bandwidth, p.disturbance_bandwidth = 9.0, 6.0, 5.0
    c = uc.PracticalDynamicController(p)
    s0 = np.array([0.05, -0.02, 0.03, 0.0, 0.0])
    ref = c.reference(s0)
    out = c.compute(s0)
    assert ref.law == out.law
    assert np.array_equal(c.track(s0, ref.input), out.input)
    p.disturbance_bandwidth = -1.0
    with pytest.raises(ValueError, match="disturbance_bandwidth"):
        uc.PracticalDynamicController(p)
    p.disturbance_bandwidth = 5.0
    loop = uc.ControlLoop(p)
    first = loop.update(0.0, s0)
    assert loop.disturbance is not None and np.array_equal(loop.disturbance, [0, 0])
    s1 = np.array([0.05, -0.02, 0.03, 0.01, -0.02])
    loop.update(0.01, s1)
    gain = 1 - math.exp(-5.0 * 0.01)
    measured = np.asarray(first.command) - np.array([12.5 * 0.01, 0.8 * -0.02]) / 0.01
    assert loop.disturbance is not None
    assert np.allclose(loop.disturbance, gain * measured, rtol=1e-12, atol=1e-12)
    loop.reset()
    assert loop.disturbance is not None and np.array_equal(loop.disturbance, [0, 0])
    assert uc.ControlLoop(uc.KinematicControllerParams()).disturbance is None
