"""Pickling, for multiprocessing: parameters, models and controllers go to worker processes and
trajectories come back, equal to what was sent or computed."""
import inspect
import multiprocessing
import pickle

import numpy as np
import unicycle_control as uc

PARAMETER_STRUCTS = [cls for _, cls in inspect.getmembers(uc, inspect.isclass)
                     if hasattr(cls, "validate")]


def test_every_parameter_struct_round_trips():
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


def test_models_and_controllers_round_trip():
    state = [0.3, -0.4, 0.2, 0.1, 0.0]
    for c in (uc.DynamicController(uc.DynamicControllerParams(eta_bar=2.0)),
              uc.PracticalDynamicController(), uc.TrackedKinematicController()):
        back = pickle.loads(pickle.dumps(c))
        assert back.params == c.params
        np.testing.assert_array_equal(back(state), c(state))
    model = uc.DynamicModel(uc.DynamicModelParams(mass=3.0))
    assert pickle.loads(pickle.dumps(model)).params.mass == 3.0
    assert isinstance(pickle.loads(pickle.dumps(uc.KinematicModel())), uc.KinematicModel)
    drive = uc.DifferentialDrive(uc.DifferentialDriveParams(track_width=0.3))
    assert pickle.loads(pickle.dumps(drive)).params == drive.params


def run_one(k1):
    params = uc.KinematicControllerParams(invariant=uc.KinematicInvariantGains(k1=k1))
    return uc.simulate(uc.KinematicModel(), uc.KinematicController(params), [1.0, 1.0, 0.2],
                       uc.SimulationOptions(dt=0.01, duration=2.0))


def test_a_pool_of_workers_gives_what_one_process_gives():
    gains = [0.3, 0.6, 0.9, 1.2]
    with multiprocessing.get_context("fork").Pool(2) as pool:
        remote = pool.map(run_one, gains)
    for k1, run in zip(gains, remote):
        local = run_one(k1)
        for name in ("t", "state", "command", "applied", "law", "status"):
            np.testing.assert_array_equal(getattr(run, name), getattr(local, name))
        assert run.switch_count == local.switch_count
