// Nav2's graceful controller (Park & Kuipers, "A smooth control law for graceful motion of
// differential wheeled mobile robots in 2D environments", ICRA 2011), written again from
// navigation2 at commit a3a97043ee93d92fe8d70ec56d183933169beb1c (2026-08-21):
//   nav2_graceful_controller/src/smooth_control_law.cpp      curvature law, speed shaping
//   nav2_graceful_controller/include/.../ego_polar_coords.hpp  (r, phi, delta)
//   nav2_graceful_controller/src/graceful_controller.cpp     initial rotation, final rotation,
//                                                            rotateToTarget
//   nav2_graceful_controller/src/parameter_handler.cpp       default parameters
//   nav2_controller/plugins/simple_goal_checker.cpp          stateful xy goal check
// It is a baseline of the comparison, not part of the library's API. What is left out: the
// planner's path and lookahead (the motion target here is the goal pose itself, as in Nav2's
// docking use of the same law), collision checking and footprint scaling (no obstacles), and
// backward motion (Nav2 turns allow_backward off when initial_rotation is on, its default).
#pragma once

#include <algorithm>
#include <cmath>

#include "loop_output.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/state.hpp"

namespace baselines {

namespace uc = unicycle_control;

/// Nav2's parameter defaults (parameter_handler.cpp) and SimpleGoalChecker's stateful xy check;
/// the comparison sets the speed limits and the goal tolerances.
struct GracefulParams {
  double k_phi = 2.0;
  double k_delta = 1.0;
  double beta = 0.4;
  double lambda = 2.0;
  double v_linear_min = 0.1;             // [m/s]
  double v_linear_max = 0.5;             // [m/s]
  double v_angular_max = 1.0;            // [rad/s]
  double v_angular_min_in_place = 0.25;  // [rad/s]
  double slowdown_radius = 1.5;          // [m]
  double deceleration_max = 2.5;         // [m/s^2]
  bool initial_rotation = true;
  double initial_rotation_tolerance = 0.75;  // [rad]
  bool prefer_final_rotation = true;
  double rotation_scaling_factor = 0.5;
  double max_lookahead = 1.0;        // [m]: within it, the final heading is ignored
  double xy_goal_tolerance = 0.25;   // [m] (SimpleGoalChecker)
  double yaw_goal_tolerance = 0.25;  // [rad] (SimpleGoalChecker)
};

/// Egocentric polar coordinates of a target seen from the robot (ego_polar_coords.hpp): r the
/// distance, phi the target's heading and delta the robot's, both from the line of sight (turned
/// by pi when moving backwards).
struct EgoPolar {
  double r, phi, delta;
  static EgoPolar of(const uc::Posed& target, const uc::Posed& current, bool backward = false) {
    const double dx = target[0] - current[0];
    const double dy = target[1] - current[1];
    const double line_of_sight = std::atan2(-dy, dx) + (backward ? EIGEN_PI : 0.0);
    return {std::sqrt(dx * dx + dy * dy), uc::wrap_angle(target[2] + line_of_sight),
            uc::wrap_angle(current[2] + line_of_sight)};
  }
};

/// SmoothControlLaw::calculateCurvature.
inline double graceful_curvature(const GracefulParams& p, double r, double phi, double delta) {
  const double prop_term = p.k_delta * (delta - std::atan(-p.k_phi * phi));
  const double feedback_term =
      (1.0 + (p.k_phi / (1.0 + std::pow(p.k_phi * phi, 2)))) * std::sin(delta);
  return -1.0 / r * (prop_term + feedback_term);
}

/// SmoothControlLaw::calculateRegularVelocity: (v, omega) towards @p target, forwards or (v < 0)
/// backwards.
inline uc::Velocityd graceful_velocity(const GracefulParams& p, const uc::Posed& target,
                                       const uc::Posed& current, bool backward = false) {
  const EgoPolar e = EgoPolar::of(target, current, backward);
  double curvature = graceful_curvature(p, e.r, e.phi, e.delta);
  if (backward) curvature = -curvature;
  double v = p.v_linear_max / (1.0 + p.beta * std::pow(std::fabs(curvature), p.lambda));
  v = std::min(p.v_linear_max * (e.r / p.slowdown_radius), v);
  v = std::min(std::sqrt(2 * e.r * p.deceleration_max), v);
  v = std::clamp(v, p.v_linear_min, p.v_linear_max);
  if (backward) v = -v;
  const double w = std::clamp(curvature * v, -p.v_angular_max, p.v_angular_max);
  v = curvature != 0.0 ? w / curvature : v;
  return {v, w};
}

/// GracefulController::rotateToTarget: turn in place, at least v_angular_min_in_place. Not clamped
/// to v_angular_max, as in Nav2 (its controller server limits the command afterwards).
inline uc::Velocityd rotate_to_target(const GracefulParams& p, double angle) {
  const double w = p.rotation_scaling_factor * angle * p.v_angular_max;
  return {0.0, std::copysign(1.0, w) * std::max(std::fabs(w), p.v_angular_min_in_place)};
}

/// The controller logic around the law, as a control loop on the kinematic state (x, y, theta):
/// an initial rotation towards the goal, the law (with the final heading ignored within
/// max_lookahead when prefer_final_rotation), a rotation in place once the stateful xy check
/// holds, and zero once the heading is within tolerance too.
class GracefulLoop {
 public:
  using State = uc::Posed;
  using Input = uc::Velocityd;
  using Output = baselines::LoopOutput<Input>;

  explicit GracefulLoop(const GracefulParams& params = {}) : params_(params) {}

  void set_goal(const uc::Posed& goal) {
    goal_ = uc::GoalFrame<double>(goal);
    do_initial_rotation_ = params_.initial_rotation;
    xy_reached_ = false;
  }

  Output update(double /*t*/, const State& measured) {
    // The goal in the robot's frame, as Nav2 sees the transformed plan.
    const uc::Posed robot_in_goal = goal_.relative(measured);
    const double c = std::cos(robot_in_goal[2]), s = std::sin(robot_in_goal[2]);
    const uc::Posed target(-c * robot_in_goal[0] - s * robot_in_goal[1],
                           s * robot_in_goal[0] - c * robot_in_goal[1], -robot_in_goal[2]);
    const double distance = std::hypot(target[0], target[1]);
    xy_reached_ = xy_reached_ || distance <= params_.xy_goal_tolerance;
    if (xy_reached_) {
      if (std::fabs(target[2]) <= params_.yaw_goal_tolerance) {
        return {Input::Zero(), uc::Law::kInvariant, uc::LoopStatus::kGoalReached};
      }
      return {rotate_to_target(params_, target[2]), uc::Law::kInvariant, uc::LoopStatus::kRunning};
    }
    uc::Posed motion_target = target;
    if (params_.prefer_final_rotation && distance < params_.max_lookahead) {
      motion_target[2] = std::atan2(target[1], target[0]);  // ignore the final heading
    }
    const double angle_to_target = std::atan2(motion_target[1], motion_target[0]);
    if (do_initial_rotation_ && std::fabs(angle_to_target) < params_.initial_rotation_tolerance) {
      do_initial_rotation_ = false;
    }
    if (do_initial_rotation_) {
      return {rotate_to_target(params_, angle_to_target), uc::Law::kInvariant,
              uc::LoopStatus::kRunning};
    }
    return {graceful_velocity(params_, motion_target, uc::Posed::Zero()), uc::Law::kInvariant,
            uc::LoopStatus::kRunning};
  }

  const GracefulParams& params() const { return params_; }

 private:
  GracefulParams params_;
  uc::GoalFrame<double> goal_;
  bool do_initial_rotation_ = true;
  bool xy_reached_ = false;
};

}  // namespace baselines
