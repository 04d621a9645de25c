/// @file
/// @brief The switched dynamic controller on the robot: state → ρ (2), (3) → laws (8)/(9) with
/// the η switch → inverse input transform of (5) → (F, N).
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switched_controller.hpp"

namespace unicycle_control {

/// @brief Parameters of the switched dynamic controller: gains of (8) and (9) (defaults:
/// Table 1), η̄, the switch's hysteresis, and the m and I the input transform of (5) assumes.
template <typename Scalar>
struct DynamicControllerParams
    : SwitchedGains<DynamicInvariantGains<Scalar>, DynamicSingularityGains<Scalar>, Scalar> {
  DynamicModelParams<Scalar> model;  ///< the controller's m and I (may differ from the plant's)

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    this->invariant.validate();
    this->singularity.validate();
    detail::require_positive("DynamicControllerParams::eta_bar", this->eta_bar);
    detail::require_non_negative("DynamicControllerParams::eta_hysteresis", this->eta_hysteresis);
    model.validate();
  }
};

/// @brief The dynamic unicycle (1) seen by a switched controller: ρ from (3) with ẋ1 = ω,
/// ẋ2 = v − ω z3, laws (8)/(9), (F, N) from the inverse input transform of (5).
template <typename ScalarType>
struct DynamicControllerSpec
    : PaperSpecDefaults<ScalarType, DynamicState<ScalarType>, Wrench<ScalarType>,
                        DynamicControllerParams<ScalarType>> {
  using Scalar = ScalarType;                       ///< float or double
  using State = DynamicState<Scalar>;              ///< (x, y, θ, v, ω)
  using Input = Wrench<Scalar>;                    ///< (F, N)
  using Params = DynamicControllerParams<Scalar>;  ///< gains of (8), (9), η̄, m and I
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = WrenchLimits<Scalar>;
  /// @brief The integrator coordinates the laws act on.
  using Coordinates = DoubleIntegratorState<Scalar>;
  /// @brief The converging law: (8).
  using InvariantLaw = DynamicInvariantLaw<Scalar>;
  /// @brief The law on D_η̄: (9).
  using SingularityLaw = DynamicSingularityLaw<Scalar>;

  /// @brief Where the gains, η̄ and hysteresis are: the parameters themselves.
  static const Params& switched(const Params& params) noexcept { return params; }
  /// @brief As switched(const Params&), to set them.
  static Params& switched(Params& params) noexcept { return params; }

  /// @brief The coordinates the laws act on, from the power form @p z (and the state).

  UNICYCLE_CONTROL_INLINE static Coordinates coordinates(const PowerForm<Scalar>& z,
                                                         const State& state) noexcept {
    return detail::double_integrator_from_power_form(z, state);
  }

  /// @brief The robot input for the laws' output @p u at @p z.

  UNICYCLE_CONTROL_INLINE static Input input(const PowerForm<Scalar>& z, const State& state,
                                             const IntegratorInput<Scalar>& u,
                                             const Params& params) noexcept {
    return detail::wrench_from_integrator_input(z, state, u, params.model);
  }
};

/// @brief Switched dynamic controller stabilising the dynamic unicycle (1) at rest at the origin.
template <typename Scalar>
class DynamicController : public SwitchedController<DynamicControllerSpec<Scalar>> {
 public:
  using SwitchedController<DynamicControllerSpec<Scalar>>::SwitchedController;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicControllerParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicControllerSpec);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicController);

}  // namespace unicycle_control
