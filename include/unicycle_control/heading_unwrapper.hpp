/// @file
/// @brief The heading a control loop feeds its controller: followed continuously from a start
/// value, so x1 = θ never jumps by 2π when the robot crosses ±π.
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/goal_frame.hpp"

namespace unicycle_control {

/// @brief Follows a measured heading continuously: each change between two measurements is
/// wrapped into (−π, π] and added, so the result is the start value plus the turns made.
///
/// Measurements θ and θ + 2πk are the same heading; only changes of less than π per update are
/// followed (at 2 rad/s, an update period under 1.5 s). As constructed it is started at 0 with 0
/// as the last measurement.
template <typename Scalar>
class HeadingUnwrapper {
 public:
  /// @brief Starts at @p start [rad] (a value the controller chose for @p measured, such as
  /// @p measured wrapped) with @p measured [rad] as the last measurement.
  /// @return @p start
  Scalar start(const Scalar& start, const Scalar& measured) noexcept {
    heading_ = start;
    last_ = measured;
    return heading_;
  }

  /// @brief Adds the wrapped change from the last measurement to @p measured [rad].
  /// @return the continuous heading
  Scalar update(const Scalar& measured) noexcept {
    heading_ += wrap_angle(Scalar(measured - last_));
    last_ = measured;
    return heading_;
  }

  /// @brief Adds @p delta [rad] to the continuous heading, not to the last measurement: the
  /// heading is measured from a goal heading that moved by −@p delta (ControlLoop::update_goal).
  /// @return the continuous heading
  Scalar shift(const Scalar& delta) noexcept {
    heading_ += delta;
    return heading_;
  }
  /// @brief The continuous heading [rad] after the last start(), update() or shift().
  const Scalar& heading() const noexcept { return heading_; }

 private:
  Scalar heading_ = Scalar(0);
  Scalar last_ = Scalar(0);
};

UNICYCLE_CONTROL_SCALAR_ALIASES(HeadingUnwrapper);

}  // namespace unicycle_control
