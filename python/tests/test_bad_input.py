"""Every entry point with each argument replaced by something wrong: only ValueError or TypeError
may come out (no crash, no other exception), and a controller's output stays finite for any
finite input."""
import math
from typing import Any, Callable

import numpy as np
import pytest
import unicycle_control as uc

GARBAGE = [None, "x", b"\x00", 1j, [], [1.0], [[1.0, 2.0, 3.0]], np.zeros((2, 2)),
           np.array(["a", "b", "c"]), {"x": 1}, object(), [math.nan] * 7, 10 ** 400,
           np.zeros(3, dtype=complex), [1, [2], 3], -1, math.inf]

POSE, STATE, INPUT = [0.5, -0.2, 0.3], [0.5, -0.2, 0.3, 0.1, -0.1], [0.2, 0.1]
CALLS = [
    (uc.KinematicModel().derivative, [POSE, INPUT]),
    (uc.DynamicModel().derivative, [STATE, INPUT]),
    (uc.KinematicController().compute, [POSE]),
    (uc.DynamicController().command, [STATE, uc.Law.INVARIANT]),
    (uc.TrackedKinematicController().select_law, [STATE]),
    (uc.PracticalKinematicController().stop, [POSE]),
    (uc.PracticalDynamicController().start_heading, [STATE]),
    (uc.limit, [INPUT, uc.VelocityLimits()]),
    (uc.DifferentialDrive().wheel_speeds, [INPUT]),
    (uc.to_double_integrator, [STATE]),
    (uc.integrator_input_to_wrench, [STATE, INPUT, uc.DynamicModelParams()]),
    (uc.singularity_measure, [POSE]),
    (uc.wrap_angle, [1.0]),
    (uc.tune_practical, [uc.DynamicRobot()]),
    (uc.ControlLoop(uc.PracticalDynamicParams()).update, [0.0, STATE]),
    (uc.ControlLoop(uc.KinematicControllerParams()).set_goal, [POSE]),
    (uc.simulate, [uc.KinematicModel(), uc.KinematicController(), POSE,
                   uc.SimulationOptions(duration=0.01)]),
    (uc.simulate_sampled, [uc.DynamicModel(), uc.ControlLoop(uc.DynamicControllerParams()), STATE,
                           uc.SampledSimulationOptions(duration=0.05)]),
    (uc.KinematicControllerParams, []),
]


@pytest.mark.parametrize("function, args", CALLS)
def test_wrong_arguments_raise_value_or_type_errors_only(function: Callable[..., object],
                                                          args: list[Any]) -> None:
    function(*args)  # the good call works
    for i in range(len(args)):
        for bad in GARBAGE:
            call = list(args)
            call[i] = bad
            try:
                function(*call)
            except (ValueError, TypeError):
                pass
    with pytest.raises(TypeError):
        function(*args, None, None, None, None, None)  # too many arguments


def test_finite_input_gives_finite_output_for_every_controller() -> None:
    rng = np.random.default_rng(99)
    controllers: list[Any] = [uc.KinematicController(), uc.PracticalKinematicController(),
                   uc.DynamicController(), uc.TrackedKinematicController(),
                   uc.PracticalDynamicController()]
    for c in controllers:
        for _ in range(300):
            scale = 10.0 ** rng.integers(-300, 7)
            state = rng.normal(0.0, 1.0, c.state_size) * scale
            state[rng.random(c.state_size) < 0.3] = 0.0  # often on the singular set
            out = c.compute(state)
            assert np.all(np.isfinite(out.input)), (type(c).__name__, state)


# Every field of every parameter struct, set to a value of the wrong type: a TypeError naming the
# struct, the field and the type it takes, and the field keeps its value.
STRUCTS = [uc.KinematicInvariantGains, uc.DynamicControllerParams, uc.PracticalKinematicParams,
           uc.PracticalDynamicParams, uc.ControlLoopParams, uc.GoalTolerance, uc.SafetyGuard,
           uc.VelocityTrackingParams, uc.DifferentialDriveParams, uc.KinematicRobot,
           uc.DynamicRobot, uc.SampledSimulationOptions, uc.WrenchLimits]


def fields(struct: type) -> list[str]:
    return [name for name in dir(struct)
            if isinstance(getattr(struct, name), property) and not name.startswith("_")]


@pytest.mark.parametrize("struct", STRUCTS, ids=[s.__name__ for s in STRUCTS])
def test_setting_a_field_to_a_wrong_type_names_the_field(struct: type) -> None:
    names = fields(struct)
    assert names, f"{struct.__name__} has no fields to check"
    for name in names:
        params = struct()
        before = repr(getattr(params, name))
        for wrong in ("x", object()):
            with pytest.raises(TypeError) as error:
                setattr(params, name, wrong)
            message = str(error.value)
            assert message.startswith(f"{struct.__name__}.{name} must be "), message
            assert message.endswith(f"got {type(wrong).__name__}"), message
            assert repr(getattr(params, name)) == before


def test_field_errors_say_what_the_field_takes() -> None:
    with pytest.raises(TypeError, match=r"^PracticalKinematicParams\.eta_bar must be a float, "
                                        r"got NoneType$"):
        uc.PracticalKinematicParams().eta_bar = None  # type: ignore[assignment]
    with pytest.raises(TypeError, match=r"^ControlLoopParams\.settle_updates must be an int, "
                                        r"got float$"):
        uc.ControlLoopParams().settle_updates = 2.5  # type: ignore[assignment]
    with pytest.raises(TypeError, match=r"^ControlLoopParams\.safety must be a SafetyGuard or "
                                        r"None, got str$"):
        uc.ControlLoopParams().safety = "on"  # type: ignore[assignment]
    p = uc.ControlLoopParams()
    p.settle_updates = 3  # the right types still go in, nested edits still reach the parent
    p.safety = uc.SafetyGuard()
    p.safety.max_distance_ratio = 4.0
    p.tolerance.position = 0.02
    assert (p.settle_updates, p.safety.max_distance_ratio, p.tolerance.position) == (3, 4.0, 0.02)
    p.safety = None
    assert p.safety is None


@pytest.mark.parametrize("hook", ["measure", "actuate"])
def test_a_hook_that_is_not_callable_is_named_before_the_run(hook: str) -> None:
    loop = uc.ControlLoop(uc.KinematicControllerParams())
    with pytest.raises(TypeError, match=rf"^simulate_sampled\(\): {hook} must be callable, .* "
                                        r"or None; got str$"):
        hooks: dict[str, Any] = {hook: "abc"}
        uc.simulate_sampled(uc.KinematicModel(), loop, POSE, **hooks)
    assert loop.switch_count == 0 and not loop.goal_reached  # the loop was not run


def test_without_numpy_the_import_says_so(request: pytest.FixtureRequest) -> None:
    import subprocess
    import sys
    module_dir = request.config.getoption("--module-dir")
    code = ("import sys; sys.modules['numpy'] = None; sys.path.insert(0, sys.argv[1]); "
            "import unicycle_control")
    result = subprocess.run([sys.executable, "-c", code, module_dir], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode != 0
    assert "ImportError: unicycle_control needs NumPy" in result.stderr, result.stderr
    assert "python3-numpy" in result.stderr
