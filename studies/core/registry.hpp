// The controllers `compare` knows: a name and a drive, and how to build its loop for a robot.
// A new baseline is its header in baselines/ and one line per drive in controllers() below.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "baselines/graceful.hpp"
#include "baselines/polar.hpp"
#include "core/robot.hpp"
#include "core/run.hpp"
#include "core/starts.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/velocity_tracking.hpp"

namespace studies {

namespace uc = unicycle_control;

/// A kinematic loop (pose -> (v, omega)) on the force-driven robot: its (v, omega), limited to
/// the speeds the robot keeps to (direction kept), tracked by the library's velocity feedback
/// with Table 1's gain, F = 200 (v_ref - v), N = 200 (omega_ref - omega) (Section IV-A).
template <typename KinematicLoop>
class TrackedLoop {
 public:
  using State = uc::DynamicStated;
  using Input = uc::Wrenchd;
  using Output = baselines::LoopOutput<Input>;
  TrackedLoop(KinematicLoop loop, const Robot& robot) : loop_(std::move(loop)) {
    limits_.max_speed = robot.speed_cap;
    limits_.max_turn_rate = robot.turn_cap;
    limits_.mode = uc::LimitMode::kPreserveDirection;
    gains_.force_gain = uc::table1::kVelocityFeedbackGain;
    gains_.torque_gain = uc::table1::kVelocityFeedbackGain;
  }
  void set_goal(const uc::Posed& goal) { loop_.set_goal(goal); }
  Output update(double t, const State& measured) {
    const auto out = loop_.update(t, uc::Posed(measured.head<3>()));
    return {uc::track_velocity(measured, uc::limit(out.command, limits_), gains_), out.law,
            out.status};
  }
  /// The kinematic loop it tracks (a docking baseline takes its perception there).
  KinematicLoop& inner() { return loop_; }
  const KinematicLoop& inner() const { return loop_; }

 private:
  KinematicLoop loop_;
  uc::VelocityLimitsd limits_;
  uc::VelocityFeedbackGainsd gains_;
};

// The loops, built for a robot (goal at the origin).

/// The practical mode's parameters tuned for a velocity-driven robot.
inline uc::PracticalKinematicParamsd tuned_kinematic(const Robot& r) {
  uc::KinematicRobotd robot;
  robot.max_speed = r.limit_a;
  robot.max_turn_rate = r.limit_b;
  robot.control_period = 1.0 / r.rate;
  robot.position_noise = r.position_noise;  // the tuner raises the noise floor with it
  robot.min_rate = r.min_rate;
  return uc::tune_practical(robot);
}

/// The practical mode's parameters tuned for a force-driven robot, its m and I then scaled by
/// the robot's model-error factors (the estimate's error).
inline uc::PracticalDynamicParamsd tuned_dynamic(const Robot& r) {
  uc::DynamicRobotd robot;
  robot.model.mass = r.mass;
  robot.model.inertia = r.inertia;
  robot.max_force = r.limit_a;
  robot.max_torque = r.limit_b;
  robot.max_speed = r.speed_cap;
  robot.max_turn_rate = r.turn_cap;
  robot.control_period = 1.0 / r.rate;
  robot.position_noise = r.position_noise;
  robot.min_rate = r.min_rate;
  uc::PracticalDynamicParamsd params = uc::tune_practical(robot);
  params.model.mass *= r.mass_factor;
  params.model.inertia *= r.inertia_factor;
  params.disturbance_bandwidth =
      r.observer_ratio * std::min(params.speed_bandwidth, params.turn_bandwidth);
  return params;
}

/// The practical mode's loop parameters, with the robot's stop tolerance where it has one.
inline uc::ControlLoopParamsd practical_loop(const Robot& r) {
  uc::ControlLoopParamsd p = uc::practical_loop_params<double>();
  if (r.stop_position > 0) p.tolerance.position = r.stop_position;
  if (r.stop_heading > 0) p.tolerance.heading = r.stop_heading;
  return p;
}

inline uc::ControlLoop<uc::PracticalKinematicControllerd> practical_kinematic(const Robot& r) {
  return uc::ControlLoop<uc::PracticalKinematicControllerd>(tuned_kinematic(r), practical_loop(r));
}

inline uc::ControlLoop<uc::PracticalDynamicControllerd> practical_dynamic(const Robot& r) {
  return uc::ControlLoop<uc::PracticalDynamicControllerd>(tuned_dynamic(r), practical_loop(r));
}

inline uc::ControlLoop<uc::DynamicControllerd> paper_dynamic(const Robot& r) {
  uc::DynamicControllerParamsd p;  // Table 1's gains with the robot's (estimated) m and I
  p.model.mass = r.mass * r.mass_factor;
  p.model.inertia = r.inertia * r.inertia_factor;
  return uc::ControlLoop<uc::DynamicControllerd>(p);
}

inline baselines::GracefulLoop graceful(const Robot& r) {
  baselines::GracefulParams p;
  p.v_linear_max = r.max_speed();
  p.v_angular_max = r.max_turn_rate();
  p.xy_goal_tolerance = 0.01;
  p.yaw_goal_tolerance = kPi / 180;
  baselines::GracefulLoop loop(p);
  loop.set_goal(uc::Posed::Zero());
  return loop;
}

// PythonRobotics' own clipping (15 m/s, 7 rad/s) stays; the robot's limits apply to it as to
// every controller. Its 1 mm stop belongs to move_to_pose.py's simulation, not to the law.
inline baselines::PolarLoop polar(const Robot& /*robot*/) {
  baselines::PolarParams p;
  p.goal_distance = 0;
  baselines::PolarLoop loop(p);
  loop.set_goal(uc::Posed::Zero());
  return loop;
}

/// Runs the loop @p make builds for the robot, directly or (Tracked) through velocity tracking.
template <auto make, bool kTracked = false>
Outcome run(const Scenario& scenario, const Robot& robot, const uc::Posed& start, long index,
            Path* path) {
  if constexpr (kTracked) {
    TrackedLoop<decltype(make(robot))> loop(make(robot), robot);
    return run_start(scenario, robot, loop, start, index, path);
  } else {
    auto loop = make(robot);
    return run_start(scenario, robot, loop, start, index, path);
  }
}

/// A controller of the comparison on one drive.
struct Controller {
  const char* name;
  Drive drive;
  Outcome (*run)(const Scenario&, const Robot&, const uc::Posed&, long, Path*);
  const char* description;
};

inline uc::ControlLoop<uc::KinematicControllerd> paper_kinematic(const Robot& /*robot*/) {
  return uc::ControlLoop<uc::KinematicControllerd>();  // Table 1
}
inline uc::ControlLoop<uc::TrackedKinematicControllerd> paper_tracked(const Robot& /*robot*/) {
  return uc::ControlLoop<uc::TrackedKinematicControllerd>();  // Table 1
}

/// Every controller on every drive, in the order of the tables (a drive's default list).
inline const std::vector<Controller>& controllers() {
  static const std::vector<Controller> list = {
      {"practical", Drive::kVelocity, run<practical_kinematic>, "the practical mode, tuned"},
      {"paper", Drive::kVelocity, run<paper_kinematic>, "laws (6), (7), Table 1"},
      {"graceful", Drive::kVelocity, run<graceful>, "Nav2's graceful controller"},
      {"polar", Drive::kVelocity, run<polar>, "the polar move-to-pose law"},
      {"practical", Drive::kForce, run<practical_dynamic>, "the practical mode, tuned"},
      {"paper", Drive::kForce, run<paper_dynamic>, "laws (8), (9), Table 1"},
      {"paper-tracked", Drive::kForce, run<paper_tracked>, "laws (6), (7), velocity-tracked"},
      {"graceful", Drive::kForce, run<graceful, true>, "Nav2's graceful, velocity-tracked"},
      {"polar", Drive::kForce, run<polar, true>, "the polar law, velocity-tracked"},
  };
  return list;
}

/// The controllers of one drive, in table order.
inline std::vector<const Controller*> controllers(Drive drive) {
  std::vector<const Controller*> out;
  for (const Controller& c : controllers()) {
    if (c.drive == drive) out.push_back(&c);
  }
  return out;
}

}  // namespace studies
