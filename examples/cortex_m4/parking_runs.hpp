// The parking runs the Cortex-M4 firmware makes, shared with the host build that checks it.
//
// Each run is a ControlLoop of the practical mode, tuned by tune_practical() for the robot, closed
// around the model integrated by rk4_step() (10 steps per control period, the command held
// between updates), until the loop says the goal is reached or the time is up. Nothing here
// allocates: the same code runs with newlib's heap untouched.
#pragma once

#include <cmath>

#include "unicycle_control/unicycle_control.hpp"

namespace parking_runs {

namespace uc = unicycle_control;

/// What a run ends with: the numbers the firmware prints and the check compares with the host's.
template <typename Scalar>
struct Outcome {
  bool reached = false;
  Scalar time = Scalar(0);  // [s] when the goal was reached (or the time limit)
  uc::Pose<Scalar> pose = uc::Pose<Scalar>::Zero();  // the end pose in the world
  long switches = 0;                                 // changes of law
  long updates = 0;                                  // control updates made
  Scalar peak_command_ratio = Scalar(0);             // max over the run of |u_i| / bound_i
};

template <typename Scalar>
struct Start {
  Scalar x, y, theta;  // [m], [m], [rad]
};

/// Parallel parking (the paper's problem: sideways offsets, the paper's 0.5 m and a 5 cm one),
/// from behind at an angle, and facing away.
template <typename Scalar>
constexpr Start<Scalar> kStarts[] = {
    {Scalar(0), Scalar(0.5), Scalar(0)},
    {Scalar(0), Scalar(0.05), Scalar(0)},
    {Scalar(-1.2), Scalar(0.4), Scalar(0.6)},
    {Scalar(0.8), Scalar(-0.6), Scalar(3)},
};
constexpr int kStartCount = 4;

template <typename Scalar>
uc::KinematicRobot<Scalar> kinematic_robot() {
  uc::KinematicRobot<Scalar> robot;
  robot.max_speed = Scalar(0.5);        // [m/s]
  robot.max_turn_rate = Scalar(1.5);    // [rad/s]
  robot.control_period = Scalar(0.02);  // 50 Hz
  return robot;
}

template <typename Scalar>
uc::DynamicRobot<Scalar> dynamic_robot() {
  uc::DynamicRobot<Scalar> robot;
  robot.model.mass = Scalar(12);      // [kg]
  robot.model.inertia = Scalar(0.6);  // [kg m^2]
  robot.max_force = Scalar(24);       // [N]
  robot.max_torque = Scalar(2.4);     // [N m]
  robot.max_speed = Scalar(0.5);      // [m/s]
  robot.max_turn_rate = Scalar(1.5);  // [rad/s]
  robot.control_period = Scalar(0.02);
  return robot;
}

constexpr int kSubsteps = 10;       // RK4 steps per control period
constexpr long kMaxUpdates = 3000;  // 60 s at 50 Hz

/// One run of @p loop from @p start to the origin on @p model. @p time_update(fn) calls fn()
/// once (the firmware counts its instructions; the host just calls it).
template <typename Loop, typename Model, typename TimeUpdate>
Outcome<typename Loop::Scalar> run(Loop& loop, const Model& model,
                                   const typename Model::State& start,
                                   const typename Loop::Scalar period,
                                   const typename Model::Input& bound, TimeUpdate&& time_update) {
  using Scalar = typename Loop::Scalar;
  using std::fabs;
  using std::fmax;
  loop.reset();
  loop.set_goal(uc::Pose<Scalar>::Zero());
  typename Model::State state = start;
  const Scalar h = period / Scalar(kSubsteps);
  Outcome<Scalar> outcome;
  long k = 0;
  for (; k < kMaxUpdates && !loop.goal_reached(); ++k) {
    const Scalar t = Scalar(k) * period;
    typename Model::Input command;
    time_update([&] { command = loop.update(t, state).command; });
    for (int i = 0; i < 2; ++i) {
      outcome.peak_command_ratio = fmax(outcome.peak_command_ratio, fabs(command[i]) / bound[i]);
    }
    const auto rhs = [&](Scalar, const typename Model::State& s) {
      return model.derivative(s, command);
    };
    for (int i = 0; i < kSubsteps; ++i) {
      state = uc::rk4_step(rhs, t + Scalar(i) * h, state, h);
    }
  }
  outcome.reached = loop.goal_reached();
  outcome.updates = k;
  outcome.time = Scalar(k) * period;
  outcome.pose = state.template head<3>();
  outcome.switches = loop.switch_count();
  return outcome;
}

/// The kinematic and dynamic practical loops, built once (the firmware keeps them static).
template <typename ScalarType>
struct Loops {
  using Scalar = ScalarType;
  uc::ControlLoop<uc::PracticalKinematicController<Scalar>> kinematic{
      uc::tune_practical(kinematic_robot<Scalar>()), uc::practical_loop_params<Scalar>()};
  uc::ControlLoop<uc::PracticalDynamicController<Scalar>> dynamic{
      uc::tune_practical(dynamic_robot<Scalar>()), uc::practical_loop_params<Scalar>()};
};

/// Every run, kinematic then dynamic, each outcome passed to @p report(name, index, outcome).
/// @p loops: a Loops, or the firmware's stand-in with the same members.
template <typename LoopsT, typename TimeUpdate, typename Report>
void run_all(LoopsT& loops, TimeUpdate&& time_update, Report&& report) {
  using Scalar = typename LoopsT::Scalar;
  const auto kr = kinematic_robot<Scalar>();
  const auto dr = dynamic_robot<Scalar>();
  const uc::KinematicModel<Scalar> kinematic_model;
  const uc::DynamicModel<Scalar> dynamic_model(dr.model);
  for (int i = 0; i < kStartCount; ++i) {
    const Start<Scalar>& s = kStarts<Scalar>[i];
    const uc::Pose<Scalar> pose(s.x, s.y, s.theta);
    report("kinematic", i,
           run(loops.kinematic, kinematic_model, pose, kr.control_period,
               typename uc::KinematicModel<Scalar>::Input(kr.max_speed, kr.max_turn_rate),
               time_update));
  }
  for (int i = 0; i < kStartCount; ++i) {
    const Start<Scalar>& s = kStarts<Scalar>[i];
    typename uc::DynamicModel<Scalar>::State state;
    state << s.x, s.y, s.theta, Scalar(0), Scalar(0);
    report("dynamic", i,
           run(loops.dynamic, dynamic_model, state, dr.control_period,
               typename uc::DynamicModel<Scalar>::Input(dr.max_force, dr.max_torque), time_update));
  }
}

/// The line each run prints, the same on the target and the host.
template <typename Scalar, typename Print>
void print_outcome(Print&& print, const char* name, int index, const Outcome<Scalar>& o) {
  print(
      "run %s %d reached %d time %.9g x %.9g y %.9g theta %.9g switches %ld updates %ld "
      "peak %.9g\n",
      name, index, o.reached ? 1 : 0, static_cast<double>(o.time), static_cast<double>(o.pose[0]),
      static_cast<double>(o.pose[1]), static_cast<double>(o.pose[2]), o.switches, o.updates,
      static_cast<double>(o.peak_command_ratio));
}

}  // namespace parking_runs
