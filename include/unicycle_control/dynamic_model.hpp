/// @file
/// @brief The dynamic unicycle, eqs. (1a) + (1b): state (x, y, θ, v, ω), inputs (F, N).
#pragma once

#include <cmath>
#include "unicycle_control/detail/inline.hpp"

#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/table1.hpp"

namespace unicycle_control {

/// @brief Mass and inertia of the dynamic unicycle (defaults: Table 1).
template <typename Scalar>
struct DynamicModelParams {
  Scalar mass = Scalar(table1::kMass);        ///< m [kg], > 0
  Scalar inertia = Scalar(table1::kInertia);  ///< I [kg m²] about the vertical axis, > 0

  /// @throws InvalidParameter if mass or inertia is non-finite or not positive.
  void validate() const {
    detail::require_positive("DynamicModelParams::mass", mass);
    detail::require_positive("DynamicModelParams::inertia", inertia);
  }
};

/// @brief Dynamic unicycle (1a)+(1b): ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, m v̇ = F, I ω̇ = N.
template <typename Scalar>
class DynamicModel {
 public:
  using State = DynamicState<Scalar>;
  using Input = Wrench<Scalar>;

  /// @throws InvalidParameter if @p params is invalid.
  explicit DynamicModel(const DynamicModelParams<Scalar>& params = {}) : params_(params) {
    params_.validate();
  }

  /// @brief The state derivative for pushing force F and steering torque N.
  /// @param state (x, y, θ, v, ω)
  /// @param input (F [N], N [N m])
  UNICYCLE_CONTROL_INLINE State derivative(const State& state, const Input& input) const {
    return derivative(state, input, HeadingTrig<Scalar>::of(state[state_index::kTheta]));
  }

  /// @brief As derivative(state, input), with sin θ and cos θ supplied by the caller.
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE State derivative(const State& state, const Input& input,
                                           const HeadingTrig<Scalar>& heading) const {
    const Scalar v = state[state_index::kV];
    State dot;
    dot << v * heading.cos_theta, v * heading.sin_theta, state[state_index::kOmega],
        input[input_index::kLinear] / params_.mass, input[input_index::kAngular] / params_.inertia;
    return dot;
  }

  const DynamicModelParams<Scalar>& params() const noexcept { return params_; }

 private:
  DynamicModelParams<Scalar> params_;
};

using DynamicModelParamsd = DynamicModelParams<double>;
using DynamicModelParamsf = DynamicModelParams<float>;
using DynamicModeld = DynamicModel<double>;
using DynamicModelf = DynamicModel<float>;

}  // namespace unicycle_control
