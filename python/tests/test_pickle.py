"""Pickling, for multiprocessing: parameters, models and controllers go to worker processes and
trajectories come back, equal to what was sent or computed."""
import inspect
import multiprocessing
import pickle
from typing import Any

import numpy as np
import pytest
import unicycle_control as uc

PARAMETER_STRUCTS = [cls for _, cls in inspect.getmembers(uc, inspect.isclass)
                     if hasattr(cls, "validate")]


def test_every_parameter_struct_round_trips() -> None:
    names = {cls.__name__ for cls in PARAMETER_STRUCTS}
    assert {"DynamicModelParams", "PracticalDynamicParams", "ControlLoopParams",
            "SampledSimulationOptions", "DifferentialDriveParams", "DynamicRobot"} <= names
    for cls in PARAMETER_STRUCTS:
        value = cls()
        assert pickle.loads(pickle.dumps(value)) == value, cls.__name__
    edited = uc.VelocityTrackingParams(limits=uc.WrenchLimits(max_torque=7.0))
    edited.controller.invariant.k2 = 1.1
    back = pickle.loads(pickle.dumps(edited))
    assert back == edited and back.limits.max_torque == 7.0
    assert back.controller.invariant.k2 == 1.1


def test_models_and_controllers_round_trip() -> None:
    state = [0.3, -0.4, 0.2, 0.1, 0.0]
    controllers: tuple[Any, ...] = (uc.DynamicController(uc.DynamicControllerParams(eta_bar=2.0)),
                                    uc.PracticalDynamicController(),
                                    uc.TrackedKinematicController())
    for c in controllers:
        back = pickle.loads(pickle.dumps(c))
        assert back.params == c.params
        np.testing.assert_array_equal(back(state), c(state))
    model = uc.DynamicModel(uc.DynamicModelParams(mass=3.0))
    assert pickle.loads(pickle.dumps(model)).params.mass == 3.0
    assert isinstance(pickle.loads(pickle.dumps(uc.KinematicModel())), uc.KinematicModel)
    drive = uc.DifferentialDrive(uc.DifferentialDriveParams(track_width=0.3))
    assert pickle.loads(pickle.dumps(drive)).params == drive.params


def run_one(k1: float) -> uc.Trajectory:
    params = uc.KinematicControllerParams(invariant=uc.KinematicInvariantGains(k1=k1))
    return uc.simulate(uc.KinematicModel(), uc.KinematicController(params), [1.0, 1.0, 0.2],
                       uc.SimulationOptions(dt=0.01, duration=2.0))


def test_a_pool_of_workers_gives_what_one_process_gives() -> None:
    gains = [0.3, 0.6, 0.9, 1.2]
    with multiprocessing.get_context("fork").Pool(2) as pool:
        remote = pool.map(run_one, gains)
    for k1, run in zip(gains, remote):
        local = run_one(k1)
        for name in ("t", "state", "command", "applied", "law", "status"):
            np.testing.assert_array_equal(getattr(run, name), getattr(local, name))
        assert run.switch_count == local.switch_count


# repr: every model and controller shows what it was built from, and reads back as Python.
BUILT = [uc.KinematicModel(), uc.DynamicModel(uc.DynamicModelParams(mass=12.0, inertia=3.0)),
         uc.KinematicController(), uc.DynamicController(), uc.TrackedKinematicController(),
         uc.PracticalKinematicController(uc.tune_practical(uc.KinematicRobot(max_speed=0.5))),
         uc.PracticalDynamicController()]


@pytest.mark.parametrize("thing", BUILT, ids=lambda t: type(t).__name__)
def test_repr_of_models_and_controllers_rebuilds_them(thing: object) -> None:
    text = repr(thing)
    assert text.startswith(type(thing).__name__ + "(")
    again = eval(text, vars(uc))  # noqa: S307 - our own repr, into our own namespace
    assert type(again) is type(thing)
    if hasattr(thing, "params"):
        assert again.params == thing.params


def test_repr_of_drive_loop_and_trajectory_say_what_they_hold() -> None:
    drive = uc.DifferentialDrive(uc.DifferentialDriveParams(wheel_radius=0.07))
    assert repr(drive).startswith("DifferentialDrive(DifferentialDriveParams(wheel_radius=0.07,")
    loop = uc.ControlLoop(uc.PracticalKinematicParams(), uc.practical_loop_params())
    loop.set_goal([1.0, 2.0, 0.5])
    assert repr(loop).startswith("ControlLoop(PracticalKinematicController, goal=(1.0, 2.0, 0.5),")
    run = uc.simulate(uc.KinematicModel(), uc.KinematicController(), [0, 2, 0],
                      uc.SimulationOptions(duration=2))
    assert repr(run) == f"Trajectory({len(run)} records, t 0..2.0 s, state size 3, switch_count=1)"


def test_a_control_loop_refuses_to_pickle_and_says_what_to_send() -> None:
    loop = uc.ControlLoop(uc.DynamicControllerParams(), uc.ControlLoopParams(settle_updates=2))
    loop.set_goal([1.0, 0.0, 0.0])
    with pytest.raises(TypeError, match=r"loop\.controller\.params, loop\.params and loop\.goal"):
        pickle.dumps(loop)
    # What it says to send is enough to build the same loop again.
    sent = pickle.loads(pickle.dumps((loop.controller.params, loop.params, loop.goal)))
    again = uc.ControlLoop(sent[0], sent[1])
    again.set_goal(sent[2])
    state = [0.3, -0.4, 0.2, 0.0, 0.0]
    assert np.array_equal(again.update(0.0, state).command, loop.update(0.0, state).command)
