/// @file
/// @brief Stabilising any goal pose: the robot's pose expressed in the goal's frame, θ wrapped.
///
/// The paper stabilises the origin (equations.md, note 8). The laws see the robot's pose
/// relative to the goal; the commands (v, ω) and (F, N) act in the robot's body frame, so they
/// need no transforming back.
#pragma once

#include <cmath>

#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief @p angle [rad] wrapped into (−π, π].
template <typename Scalar>
Scalar wrap_angle(const Scalar& angle) noexcept {
  using std::remainder;
  const auto pi = Scalar(EIGEN_PI);
  const Scalar wrapped = remainder(angle, Scalar(2) * pi);  // in [−π, π]
  return wrapped <= -pi ? wrapped + Scalar(2) * pi : wrapped;
}

/// @brief The pose @p pose seen from the frame of @p goal, with θ wrapped into (−π, π].
template <typename Scalar>
Pose<Scalar> to_goal_frame(const Pose<Scalar>& pose, const Pose<Scalar>& goal) noexcept {
  using std::cos;
  using std::sin;
  const Scalar c = cos(goal[state_index::kTheta]);
  const Scalar s = sin(goal[state_index::kTheta]);
  const Scalar dx = pose[state_index::kX] - goal[state_index::kX];
  const Scalar dy = pose[state_index::kY] - goal[state_index::kY];
  return Pose<Scalar>(c * dx + s * dy, -s * dx + c * dy,
                      wrap_angle(Scalar(pose[state_index::kTheta] - goal[state_index::kTheta])));
}

/// @brief The dynamic state seen from the goal's frame: the pose transformed, (v, ω) unchanged
/// (they are body-frame rates).
template <typename Scalar>
DynamicState<Scalar> to_goal_frame(const DynamicState<Scalar>& state,
                                   const Pose<Scalar>& goal) noexcept {
  DynamicState<Scalar> relative = state;
  relative.template head<3>() = to_goal_frame(Pose<Scalar>(state.template head<3>()), goal);
  return relative;
}

}  // namespace unicycle_control
