// The robot a study runs its controllers on, and the lower bound on the time to reach the goal
// within its limits that `compare` reports as t90_bound.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/starts.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/state.hpp"

namespace studies {

/// What the robot is commanded in: (v, omega) (the kinematic unicycle) or (F, N) (the dynamic
/// one).
enum class Drive { kVelocity, kForce };

inline const char* drive_name(Drive drive) {
  return drive == Drive::kVelocity ? "kinematic" : "dynamic";
}

/// A simulated robot and what its controllers are told about it.
struct Robot {
  Drive drive = Drive::kVelocity;
  double limit_a = 1, limit_b = 2;             // |v|, |omega| [m/s, rad/s] or |F|, |N| [N, N m]
  double speed_cap = 1, turn_cap = 2;          // force-driven: the |v|, |omega| to keep to
  double mass = 10, inertia = 15;              // force-driven: the plant's m [kg], I [kg m^2]
  double mass_factor = 1, inertia_factor = 1;  // the controllers' m and I over the plant's
  double observer_ratio = 0;  // force-driven practical mode: b_d / min(b_v, b_w), >= 0
  double rate = 100;          // control rate [Hz]
  double position_noise = 0;  // sigma of x, y the tuner is told [m]
  double min_rate = unicycle_control::kMinRate;  // the tuner's KinematicRobot::min_rate [1/s]
  // The practical mode's goal tolerance (its loop stops within it) [m, rad]; 0: that of
  // practical_loop_params() (1 cm, 1 degree).
  double stop_position = 0, stop_heading = 0;

  /// The |v|, |omega| bounds: the limits on a velocity-driven robot, the caps on a force-driven.
  double max_speed() const { return drive == Drive::kVelocity ? limit_a : speed_cap; }
  double max_turn_rate() const { return drive == Drive::kVelocity ? limit_b : turn_cap; }
};

/// Rest to rest over a distance (or angle) d with acceleration a and speed cap v: bang-bang,
/// with a cruise at v where d is long enough; d / v where the acceleration is unbounded.
inline double move_time(double d, double a, double v) {
  if (!(a < std::numeric_limits<double>::infinity())) return d / v;
  return d <= v * v / a ? 2 * std::sqrt(d / a) : d / v + v / a;
}

/// The rotate-drive-rotate time within the robot's limits, forwards or backwards, whichever is
/// shorter: turn towards the goal, drive straight, turn to the goal's heading (rest to rest on
/// the force-driven robot). A reference time of the simplest manoeuvre, not the optimum: turning
/// while driving beats it from small sideways offsets.
inline double time_bound(const Robot& robot, const unicycle_control::Posed& start) {
  using unicycle_control::wrap_angle;
  const double inf = std::numeric_limits<double>::infinity();
  const bool force = robot.drive == Drive::kForce;
  const double v = robot.max_speed(), w = robot.max_turn_rate();
  const double a = force ? robot.limit_a / robot.mass : inf,
               alpha = force ? robot.limit_b / robot.inertia : inf;
  const double d = std::hypot(start[0], start[1]);
  if (d == 0) return move_time(std::abs(start[2]), alpha, w);
  double best = inf;
  for (const double reverse : {0.0, kPi}) {
    const double travel = wrap_angle(std::atan2(-start[1], -start[0]) + reverse);
    const double t = move_time(std::abs(wrap_angle(travel - start[2])), alpha, w) +
                     move_time(d, a, v) + move_time(std::abs(wrap_angle(-travel)), alpha, w);
    best = std::min(best, t);
  }
  return best;
}

}  // namespace studies
