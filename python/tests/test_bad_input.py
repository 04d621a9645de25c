"""Every entry point with each argument replaced by something wrong: only ValueError or TypeError
may come out (no crash, no other exception), and a controller's output stays finite for any
finite input."""
import math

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
def test_wrong_arguments_raise_value_or_type_errors_only(function, args):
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


def test_finite_input_gives_finite_output_for_every_controller():
    rng = np.random.default_rng(99)
    controllers = [uc.KinematicController(), uc.PracticalKinematicController(),
                   uc.DynamicController(), uc.TrackedKinematicController(),
                   uc.PracticalDynamicController()]
    for c in controllers:
        for _ in range(300):
            scale = 10.0 ** rng.integers(-300, 7)
            state = rng.normal(0.0, 1.0, c.state_size) * scale
            state[rng.random(c.state_size) < 0.3] = 0.0  # often on the singular set
            out = c.compute(state)
            assert np.all(np.isfinite(out.input)), (type(c).__name__, state)
