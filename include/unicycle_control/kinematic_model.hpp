/// @file
/// @brief The kinematic unicycle, eq. (1a): state (x, y, θ), inputs (v, ω).
#pragma once

#include <cmath>
#include "unicycle_control/detail/inline.hpp"

#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Kinematic unicycle (1a): ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω. It has no parameters.
template <typename Scalar>
class KinematicModel {
 public:
  using State = Pose<Scalar>;
  using Input = Velocity<Scalar>;

  /// @brief The pose derivative for forward speed v and turning rate ω.
  /// @param pose (x, y, θ)
  /// @param input (v [m/s], ω [rad/s])
  UNICYCLE_CONTROL_INLINE State derivative(const State& pose, const Input& input) const {
    using std::cos;
    using std::sin;
    const Scalar theta = pose[state_index::kTheta];
    const Scalar v = input[input_index::kLinear];
    State dot;
    dot << v * cos(theta), v * sin(theta), input[input_index::kAngular];
    return dot;
  }
};

using KinematicModeld = KinematicModel<double>;
using KinematicModelf = KinematicModel<float>;

}  // namespace unicycle_control
