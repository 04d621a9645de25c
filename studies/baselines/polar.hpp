// The polar-coordinate move-to-pose law of Astolfi, as in P. Corke, "Robotics, Vision & Control"
// (Springer 2017) and PythonRobotics, written again from AtsushiSakai/PythonRobotics at commit
// b38c510e083d69a5755d98d0680bd50f3d9a91fa (2026-06-21),
// PathTracking/move_to_pose/move_to_pose.py (PathFinderController(9, 15, 3)): v = k_rho rho,
// w = k_alpha alpha - k_beta beta, and, when the goal is behind (|alpha| > pi/2), alpha taken
// from the reversed line of sight and v negated; each command clipped to its limit, as there.
// A baseline of the comparison, not part of the library's API.
#pragma once

#include <cmath>

#include "loop_output.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/state.hpp"

namespace baselines {

namespace uc = unicycle_control;

struct PolarParams {
  double k_rho = 9.0;
  double k_alpha = 15.0;
  double k_beta = 3.0;         // PythonRobotics' sign: w = k_alpha alpha - k_beta beta (Corke's -3)
  double max_speed = 15.0;     // [m/s] (move_to_pose.py's MAX_LINEAR_SPEED)
  double max_turn_rate = 7.0;  // [rad/s] (MAX_ANGULAR_SPEED)
  double goal_distance = 0.001;  // [m]: move_to_pose.py stops below it (0: never stop)
};

constexpr double kPi = EIGEN_PI;  // in double, as numpy's np.pi

/// PythonRobotics' angle_mod: into [-pi, pi), in double arithmetic as numpy does it.
inline double angle_mod(double angle) {
  const double two_pi = 2 * kPi;
  double a = std::fmod(angle + kPi, two_pi);
  if (a < 0) a += two_pi;
  return a - kPi;
}

/// PathFinderController.calc_control_command, then the per-command clipping of move_to_pose().
/// @param x_diff, y_diff the goal minus the robot position [m]
inline uc::Velocityd polar_command(const PolarParams& p, double x_diff, double y_diff, double theta,
                                   double theta_goal) {
  const double rho = std::hypot(x_diff, y_diff);
  double v = p.k_rho * rho;
  double alpha = angle_mod(std::atan2(y_diff, x_diff) - theta);
  double beta = angle_mod(theta_goal - theta - alpha);
  if (alpha > kPi / 2 || alpha < -kPi / 2) {
    alpha = angle_mod(std::atan2(-y_diff, -x_diff) - theta);
    beta = angle_mod(theta_goal - theta - alpha);
    v = -v;
  }
  double w = p.k_alpha * alpha - p.k_beta * beta;
  if (std::fabs(v) > p.max_speed) v = std::copysign(p.max_speed, v);
  if (std::fabs(w) > p.max_turn_rate) w = std::copysign(p.max_turn_rate, w);
  return {v, w};
}

/// The law as a control loop on (x, y, theta) towards a goal pose; zero once within
/// goal_distance, as move_to_pose() stops.
class PolarLoop {
 public:
  using State = uc::Posed;
  using Input = uc::Velocityd;
  using Output = baselines::LoopOutput<Input>;

  explicit PolarLoop(const PolarParams& params = {}) : params_(params) {}

  void set_goal(const uc::Posed& goal) { goal_ = goal; }

  Output update(double /*t*/, const State& measured) {
    const double x_diff = goal_[0] - measured[0];
    const double y_diff = goal_[1] - measured[1];
    if (std::hypot(x_diff, y_diff) <= params_.goal_distance) {
      return {Input::Zero(), uc::Law::kInvariant, uc::LoopStatus::kGoalReached};
    }
    return {polar_command(params_, x_diff, y_diff, measured[2], goal_[2]), uc::Law::kInvariant,
            uc::LoopStatus::kRunning};
  }

 private:
  PolarParams params_;
  uc::Posed goal_ = uc::Posed::Zero();
};

}  // namespace baselines
