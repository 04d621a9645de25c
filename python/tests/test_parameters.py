"""Parameter structs: the paper's Table 1 by name, keyword construction, edits that stick, and
InvalidParameter as a ValueError with the C++ message."""
import math
from typing import Any, Callable


import pytest
import unicycle_control as uc

# DeVon & Bretl (IROS 2007), Table 1, typed in from the paper (not read from the library).
TABLE1: dict[str, Any] = {
    "mass": 10.0, "inertia": 15.0,
    "kinematic": {"k1": 0.6, "k2": 0.9, "ks": 2.0, "kp": 0.9},
    "dynamic": {"k1": 0.25, "k2": 0.75, "k3": 0.25, "ks1": 0.3, "ks2": 0.4, "kd": 0.5},
}


def test_defaults_are_table_1() -> None:
    k = uc.KinematicControllerParams()
    assert (k.invariant.k1, k.invariant.k2) == (0.6, 0.9)
    assert (k.singularity.ks, k.singularity.kp) == (2.0, 0.9)
    d = uc.DynamicControllerParams()
    gains = TABLE1["dynamic"]
    assert (d.invariant.k1, d.invariant.k2, d.invariant.k3) == (
        gains["k1"], gains["k2"], gains["k3"])
    assert (d.singularity.ks1, d.singularity.ks2, d.singularity.kd) == (
        gains["ks1"], gains["ks2"], gains["kd"])
    assert (d.model.mass, d.model.inertia) == (TABLE1["mass"], TABLE1["inertia"])
    assert uc.DynamicModel().params.mass == TABLE1["mass"]
    assert uc.table1.KINEMATIC_KP == TABLE1["kinematic"]["kp"]
    assert uc.table1.DYNAMIC_KD == TABLE1["dynamic"]["kd"]
    assert k.eta_bar == 3.0 and k.eta_hysteresis == 0.0  # the paper's experiment, its switch


def test_keyword_construction_sets_the_named_fields_only() -> None:
    p = uc.KinematicInvariantGains(k2=1.7)
    assert (p.k1, p.k2) == (0.6, 1.7)
    with pytest.raises(TypeError):
        # keyword-only: no positional same-typed scalars (mypy refuses it too)
        uc.KinematicInvariantGains(0.6, 0.9)  # type: ignore[misc]
    with pytest.raises(TypeError):
        uc.KinematicInvariantGains(k3=1.0)  # type: ignore[call-arg]


def test_nested_and_optional_edits_reach_the_parent() -> None:
    p = uc.VelocityTrackingParams()
    p.controller.invariant.k1 = 1.25
    assert p.controller.invariant.k1 == 1.25
    assert p.limits is None
    p.limits = uc.WrenchLimits(max_force=10.0)
    p.limits.max_torque = 7.0  # an edit through the optional, not of a copy
    assert (p.limits.max_force, p.limits.max_torque) == (10.0, 7.0)
    p.limits = None
    assert p.limits is None
    loop = uc.ControlLoopParams(safety=uc.SafetyGuard())
    assert loop.safety is not None  # an optional struct: the struct or None
    loop.safety.max_distance_ratio = 2.0
    assert loop.safety.max_distance_ratio == 2.0


def test_equality_and_copies_are_by_value() -> None:
    import copy
    a = uc.PracticalDynamicParams()
    b = copy.deepcopy(a)
    assert a == b and a is not b
    b.kinematic.invariant.noise_floor = 0.2
    assert a != b and a.kinematic.invariant.noise_floor == 0.1
    c = copy.copy(b)
    assert c == b
    assert uc.VelocityTrackingParams(limits=uc.WrenchLimits()) != uc.VelocityTrackingParams()


def test_repr_names_every_field() -> None:
    text = repr(uc.PracticalDynamicParams())
    for name in ("kinematic=", "noise_floor=0.1", "braking_fraction=0.5",
                 "model=DynamicModelParams("):
        assert name in text


@pytest.mark.parametrize("make, field, value", [
    (lambda: uc.KinematicController(uc.KinematicControllerParams(eta_bar=-1.0)),
     "KinematicControllerParams::eta_bar", "-1"),
    (lambda: uc.DynamicController(
        uc.DynamicControllerParams(model=uc.DynamicModelParams(mass=0.0))),
     "DynamicModelParams::mass", "0"),
    (lambda: uc.TrackedKinematicController(uc.VelocityTrackingParams(force_gain=math.nan)),
     "VelocityTrackingParams::force_gain", "nan"),
    (lambda: uc.PracticalKinematicController(uc.PracticalKinematicParams(max_turn_rate=-2.0)),
     "PracticalKinematicParams::max_turn_rate", "-2"),
    (lambda: uc.PracticalDynamicController(uc.PracticalDynamicParams(braking_fraction=1.5)),
     "PracticalDynamicParams::braking_fraction", "1.5"),
    (lambda: uc.ControlLoop(uc.KinematicControllerParams(), uc.ControlLoopParams(settle_updates=0)),
     "ControlLoopParams::settle_updates", "0"),
    (lambda: uc.DifferentialDrive(uc.DifferentialDriveParams(track_width=-0.5)),
     "DifferentialDriveParams::track_width", "-0.5"),
    (lambda: uc.simulate(uc.KinematicModel(), uc.KinematicController(), [1, 1, 0],
                         uc.SimulationOptions(dt=0.0)),
     "SimulationOptions::dt", "0"),
    (lambda: uc.tune_practical(uc.KinematicRobot(control_period=-0.01)),
     "KinematicRobot::control_period", "-0.01"),
])
def test_invalid_parameter_is_a_value_error_naming_field_and_value(make: Callable[[], object],
                                                                   field: str, value: str) -> None:
    with pytest.raises(ValueError) as info:
        make()
    assert isinstance(info.value, uc.InvalidParameter)
    assert info.value.field == field
    # The C++ message, unchanged: "unicycle_control: <field> = <value> is invalid (<why>)".
    assert str(info.value).startswith(f"unicycle_control: {field} = {value} is invalid (")


def test_validate_reports_without_constructing() -> None:
    uc.KinematicControllerParams().validate()
    with pytest.raises(uc.InvalidParameter, match="EscapeGains::rate"):
        uc.PracticalKinematicParams(singularity=uc.EscapeGains(rate=0.0)).validate()


def test_tuner_keeps_every_rate_within_half_a_period() -> None:
    for period in (0.005, 0.01, 0.05, 0.1):
        p = uc.tune_practical(uc.KinematicRobot(control_period=period))
        for rate in (p.invariant.k1, p.invariant.k2, p.singularity.rate):
            assert rate * period <= 0.5 + 1e-12
        assert p.invariant.k2 > 2 * p.invariant.k1 - 1e-12
    # The practical defaults are the tuner's output for the default robots.
    assert uc.tune_practical(uc.KinematicRobot()) == uc.PracticalKinematicParams()
    assert uc.tune_practical(uc.DynamicRobot()) == uc.PracticalDynamicParams()


def test_tuner_raises_the_noise_floor_with_the_position_noise() -> None:
    # r_f = max(0.1, sqrt(2 k2 (2 sigma) sqrt(T / (2 k1)))): k1 = 2, k2 = 6 for the default robot.
    robot = uc.KinematicRobot(control_period=0.05, position_noise=0.01)
    expected = math.sqrt(2 * 6 * 0.02 * math.sqrt(0.05 / 4))
    assert uc.tune_practical(robot).invariant.noise_floor == pytest.approx(expected, rel=1e-12)
    assert uc.tune_practical(uc.KinematicRobot(control_period=0.05)).invariant.noise_floor == 0.1
    with pytest.raises(uc.InvalidParameter, match="KinematicRobot::position_noise"):
        uc.tune_practical(uc.KinematicRobot(position_noise=0.2))


def test_tuner_raises_k1_to_the_min_rate() -> None:
    # The docking robot (0.25 m/s, 0.75 rad/s, 50 Hz): k1 = 1 /s by default, 2 with min_rate 2,
    # and the sampling bound 0.5 / (3 T) at most.
    robot = uc.KinematicRobot(max_speed=0.25, max_turn_rate=0.75, control_period=0.02)
    assert robot.min_rate == 1.0
    assert uc.tune_practical(robot).invariant.k1 == 1.0
    robot.min_rate = 2.0
    assert uc.tune_practical(robot).invariant.k1 == 2.0
    robot.min_rate = 100.0
    assert uc.tune_practical(robot).invariant.k1 == pytest.approx(0.5 / 0.06, rel=1e-12)
    heavy = uc.DynamicRobot(max_speed=0.25, max_turn_rate=0.75, control_period=0.02, min_rate=2.0)
    assert uc.tune_practical(heavy).kinematic.invariant.k1 == 2.0
    with pytest.raises(uc.InvalidParameter, match="DynamicRobot::min_rate"):
        uc.tune_practical(uc.DynamicRobot(min_rate=0.0))


def test_practical_loop_params_stop_on_the_window_mean() -> None:
    p = uc.practical_loop_params()
    assert p.stop_at_goal and p.settle_updates == 3
    assert p.tolerance.speed == 0.03 and p.tolerance.turn_rate == 0.03


def test_driving_first_is_the_default_and_its_fields_are_validated() -> None:
    g = uc.FlooredInvariantGains()
    assert g.drive_first is True
    assert uc.FlooredInvariantGains().line_eta == uc.EscapeGains().eta_exit
    for name in ("turn_threshold", "line_eta"):
        with pytest.raises(uc.InvalidParameter, match=f"FlooredInvariantGains::{name}"):
            gains: dict[str, Any] = {name: 0.0}
            uc.PracticalKinematicParams(invariant=uc.FlooredInvariantGains(**gains)).validate()
    with pytest.raises(TypeError, match="drive_first"):
        g.drive_first = "yes"  # type: ignore[assignment]


def path_of(make: Callable[[], object]) -> tuple[str, str]:
    with pytest.raises(uc.InvalidParameter) as info:
        make()
    return info.value.field, info.value.path


def test_invalid_parameter_path_is_where_the_field_is_in_python() -> None:
    p = uc.PracticalDynamicParams()
    p.kinematic.invariant.k1 = -1.0
    assert path_of(p.validate) == ("FlooredInvariantGains::k1",
                                   "PracticalDynamicParams.kinematic.invariant.k1")
    assert path_of(lambda: uc.PracticalDynamicController(p))[1] == "params.kinematic.invariant.k1"
    assert path_of(lambda: uc.ControlLoop(p))[1] == "controller.kinematic.invariant.k1"
    loop = uc.ControlLoopParams()
    loop.tolerance.position = -1.0
    assert path_of(lambda: uc.ControlLoop(uc.KinematicControllerParams(), loop)) == (
        "GoalTolerance::position", "params.tolerance.position")
    robot = uc.DynamicRobot()
    robot.model.mass = -2.0
    assert path_of(lambda: uc.tune_practical(robot))[1] == "robot.model.mass"
    # refused by the tuner's range, not by validate(): still found by name
    assert path_of(lambda: uc.tune_practical(uc.DynamicRobot(max_force=1e4)))[1] == "robot.max_force"
    assert path_of(lambda: uc.DynamicModel(uc.DynamicModelParams(mass=-1.0)))[1] == "params.mass"


def test_invalid_parameter_path_follows_the_nesting_and_falls_back_to_the_class() -> None:
    gains = uc.PracticalKinematicParams()
    gains.singularity.rate = -1.0  # EscapeGains
    assert path_of(gains.validate)[1] == "PracticalKinematicParams.singularity.rate"
    dynamic = uc.PracticalDynamicParams()
    dynamic.kinematic.singularity.rate = -1.0
    assert path_of(dynamic.validate)[1] == "PracticalDynamicParams.kinematic.singularity.rate"
    # a struct on its own: its class and field
    assert path_of(uc.KinematicInvariantGains(k1=-1.0).validate)[1] == "KinematicInvariantGains.k1"
