/// @file
/// @brief Stabilising any goal pose: the robot's pose expressed in the goal's frame, θ wrapped.
///
/// The paper stabilises the origin (docs/derivations.md, note 8). The laws see the robot's pose
/// relative to the goal; the commands (v, ω) and (F, N) act in the robot's body frame, so they
/// need no transforming back.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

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

/// @brief A goal pose with the sine and cosine of its heading computed once, for expressing many
/// poses in its frame (a control loop does it every period).
template <typename Scalar>
class GoalFrame {
 public:
  /// @param goal (x_g, y_g, θ_g)
  explicit GoalFrame(const Pose<Scalar>& goal = Pose<Scalar>::Zero()) noexcept
      : goal_(goal), cos_(cos_of(goal)), sin_(sin_of(goal)) {}

  /// @brief @p pose seen from the goal's frame, θ wrapped into (−π, π].
  Pose<Scalar> relative(const Pose<Scalar>& pose) const noexcept {
    const Scalar dx = pose[state_index::kX] - goal_[state_index::kX];
    const Scalar dy = pose[state_index::kY] - goal_[state_index::kY];
    return Pose<Scalar>(cos_ * dx + sin_ * dy, -sin_ * dx + cos_ * dy,
                        wrap_angle(Scalar(pose[state_index::kTheta] - goal_[state_index::kTheta])));
  }

  /// @brief The dynamic state seen from the goal's frame: the pose transformed, (v, ω)
  /// unchanged (they are body-frame rates).
  DynamicState<Scalar> relative(const DynamicState<Scalar>& state) const noexcept {
    DynamicState<Scalar> out = state;
    out.template head<3>() = relative(Pose<Scalar>(state.template head<3>()));
    return out;
  }

  /// @brief The goal pose.
  const Pose<Scalar>& goal() const noexcept { return goal_; }

 private:
  static Scalar cos_of(const Pose<Scalar>& goal) noexcept {
    using std::cos;
    return cos(goal[state_index::kTheta]);
  }
  static Scalar sin_of(const Pose<Scalar>& goal) noexcept {
    using std::sin;
    return sin(goal[state_index::kTheta]);
  }

  Pose<Scalar> goal_;
  Scalar cos_;
  Scalar sin_;
};

/// @brief The pose @p pose seen from the frame of @p goal, with θ wrapped into (−π, π].
template <typename Scalar>
Pose<Scalar> to_goal_frame(const Pose<Scalar>& pose, const Pose<Scalar>& goal) noexcept {
  return GoalFrame<Scalar>(goal).relative(pose);
}

/// @brief The dynamic state seen from the goal's frame: the pose transformed, (v, ω) unchanged.
template <typename Scalar>
DynamicState<Scalar> to_goal_frame(const DynamicState<Scalar>& state,
                                   const Pose<Scalar>& goal) noexcept {
  return GoalFrame<Scalar>(goal).relative(state);
}

UNICYCLE_CONTROL_SCALAR_ALIASES(GoalFrame);

}  // namespace unicycle_control
