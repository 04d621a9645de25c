/// @file
/// @brief The switched dynamic controller on the robot: state → ρ (2), (3) → laws (8)/(9) with
/// the η switch → inverse input transform of (5) → (F, N).
#pragma once

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/transforms.hpp"

namespace unicycle_control {

/// @brief Parameters of the switched dynamic controller (defaults: Table 1).
template <typename Scalar>
struct DynamicControllerParams {
  DynamicInvariantGains<Scalar> invariant;      ///< law (8)
  DynamicSingularityGains<Scalar> singularity;  ///< law (9)
  Scalar eta_bar = Scalar(kDefaultEtaBar);      ///< switching threshold η̄ [-], > 0
  DynamicModelParams<Scalar> model;  ///< the controller's m and I (may differ from the plant's)

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    invariant.validate();
    singularity.validate();
    detail::require_positive("DynamicControllerParams::eta_bar", eta_bar);
    model.validate();
  }
};

/// @brief Switched dynamic controller stabilising the dynamic unicycle (1) at rest at the origin.
template <typename Scalar>
class DynamicController {
 public:
  using State = DynamicState<Scalar>;
  using Input = Wrench<Scalar>;
  using Params = DynamicControllerParams<Scalar>;
  using Limits = WrenchLimits<Scalar>;
  using Switched = SwitchedLaw<DynamicInvariantLaw<Scalar>, DynamicSingularityLaw<Scalar>>;

  /// @throws InvalidParameter if @p params is invalid.
  explicit DynamicController(const Params& params = {})
      : params_((params.validate(), params)),
        law_(DynamicInvariantLaw<Scalar>(params.invariant),
             DynamicSingularityLaw<Scalar>(params.singularity), params.eta_bar) {}

  /// @brief The active law (the paper's memoryless η rule) and its (F, N) at @p state.
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state) const noexcept {
    return compute(state, heading_of(state));
  }

  /// @brief As compute(state), with sin θ and cos θ supplied by the caller (an integrator that
  /// shares them with the model).
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(
      const State& state, const HeadingTrig<Scalar>& heading) const noexcept {
    return compute_at_threshold(state, law_.eta_bar(), heading);
  }

  /// @brief As compute(state), with hysteresis: leaving the invariant law takes |η| ≥ η̄ + h.
  /// @param previous the law active before this call
  /// @param hysteresis h ≥ 0 (0: the paper's rule)
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state, Law previous,
                                                       const Scalar& hysteresis) const noexcept {
    return compute_at_threshold(state, law_.threshold(previous, hysteresis), heading_of(state));
  }

  /// @brief (F, N) of the given @p law at @p state (for holding a law over an integration step).
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law) const noexcept {
    return command(state, law, heading_of(state));
  }

  /// @brief As command(state, law), with sin θ and cos θ supplied by the caller.
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law,
                                        const HeadingTrig<Scalar>& heading) const noexcept {
    const PowerForm<Scalar> z = to_power_form(state.template head<3>(), heading);
    const DoubleIntegratorState<Scalar> rho = detail::double_integrator_from_power_form(z, state);
    return detail::wrench_from_integrator_input(z, state, law_.evaluate(law, rho), params_.model);
  }

  /// @brief The law the η rule selects at @p state.
  Law select_law(const State& state) const noexcept {
    return law_.select(to_double_integrator(state));
  }

  /// @brief The switched command compute(state).input.
  Input operator()(const State& state) const noexcept { return compute(state).input; }

  const Params& params() const noexcept { return params_; }
  const Switched& switched_law() const noexcept { return law_; }

 private:
  UNICYCLE_CONTROL_INLINE static HeadingTrig<Scalar> heading_of(const State& state) {
    return HeadingTrig<Scalar>::of(state[state_index::kTheta]);
  }

  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute_at_threshold(
      const State& state, const Scalar& threshold,
      const HeadingTrig<Scalar>& heading) const noexcept {
    const PowerForm<Scalar> z = to_power_form(state.template head<3>(), heading);
    const DoubleIntegratorState<Scalar> rho = detail::double_integrator_from_power_form(z, state);
    const Law law = unicycle_control::select_law(rho, threshold);
    return {detail::wrench_from_integrator_input(z, state, law_.evaluate(law, rho), params_.model),
            law};
  }

  Params params_;
  Switched law_;
};

using DynamicControllerParamsd = DynamicControllerParams<double>;
using DynamicControllerParamsf = DynamicControllerParams<float>;
using DynamicControllerd = DynamicController<double>;
using DynamicControllerf = DynamicController<float>;

}  // namespace unicycle_control
