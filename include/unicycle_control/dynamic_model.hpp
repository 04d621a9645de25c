/// @file
/// @brief The dynamic unicycle, eqs. (1a) + (1b): state (x, y, θ, v, ω), inputs (F, N).
#pragma once

#include <cmath>
#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"

#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Dynamic unicycle (1a)+(1b): ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, m v̇ = F, I ω̇ = N.
template <typename Scalar>
class DynamicModel {
 public:
  using State = DynamicState<Scalar>;  ///< (x, y, θ, v, ω)
  using Input = Wrench<Scalar>;        ///< (F, N)

  /// @throws InvalidParameter if @p params is invalid.
  explicit DynamicModel(const DynamicModelParams<Scalar>& params = {})
      : params_(detail::validated(params)),
        inverse_mass_(Scalar(1) / params.mass),
        inverse_inertia_(Scalar(1) / params.inertia) {}

  /// @brief The state derivative for pushing force F and steering torque N.
  /// @param state (x, y, θ, v, ω)
  /// @param input (F [N], N [N m])
  UNICYCLE_CONTROL_INLINE State derivative(const State& state, const Input& input) const {
    return derivative(state, input, HeadingTrig<Scalar>::of(state[state_index::kTheta]));
  }

  /// @brief As derivative(state, input), with sin θ and cos θ supplied by the caller.
  /// @param state (x, y, θ, v, ω)
  /// @param input (F [N], N [N m])
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE State derivative(const State& state, const Input& input,
                                           const HeadingTrig<Scalar>& heading) const {
    const Scalar v = state[state_index::kV];
    State dot;
    dot << v * heading.cos_theta, v * heading.sin_theta, state[state_index::kOmega],
        input[input_index::kLinear] * inverse_mass_,
        input[input_index::kAngular] * inverse_inertia_;
    return dot;
  }

  /// @brief The parameters, as validated by the constructor.
  const DynamicModelParams<Scalar>& params() const noexcept { return params_; }

 private:
  DynamicModelParams<Scalar> params_;
  // 1/m [1/kg] and 1/I [1/(kg m²)]: a multiply per stage instead of a division, which is slower
  // (docs/performance.md measures the step); results differ from F/m in the last bit.
  Scalar inverse_mass_;
  Scalar inverse_inertia_;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicModel);

}  // namespace unicycle_control
