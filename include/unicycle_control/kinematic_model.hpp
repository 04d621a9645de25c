/// @file
/// @brief The kinematic unicycle, eq. (1a): state (x, y, θ), inputs (v, ω).
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Kinematic unicycle (1a): ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω. It has no parameters.
template <typename Scalar>
class KinematicModel {
 public:
  using State = Pose<Scalar>;      ///< (x, y, θ)
  using Input = Velocity<Scalar>;  ///< (v, ω)

  /// @brief The pose derivative for forward speed v and turning rate ω.
  /// @param pose (x, y, θ)
  /// @param input (v [m/s], ω [rad/s])
  UNICYCLE_CONTROL_INLINE State derivative(const State& pose, const Input& input) const {
    return derivative(pose, input, HeadingTrig<Scalar>::of(pose[state_index::kTheta]));
  }

  /// @brief As derivative(pose, input), with sin θ and cos θ supplied by the caller.
  /// @param input (v [m/s], ω [rad/s])
  /// @param heading θ = pose's θ with its sine and cosine (the derivative needs nothing else of
  /// the pose)
  UNICYCLE_CONTROL_INLINE State derivative(const State& /*pose*/, const Input& input,
                                           const HeadingTrig<Scalar>& heading) const {
    const Scalar v = input[input_index::kLinear];
    State dot;
    dot << v * heading.cos_theta, v * heading.sin_theta, input[input_index::kAngular];
    return dot;
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicModel);

}  // namespace unicycle_control
