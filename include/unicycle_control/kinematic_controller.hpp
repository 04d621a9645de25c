/// @file
/// @brief The switched kinematic controller on the robot: pose → (2), (3) → laws (6)/(7) with
/// the η switch → inverse input transform of (4) → (v, ω).
#pragma once

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/transforms.hpp"

namespace unicycle_control {

/// @brief Parameters of the switched kinematic controller (gain defaults: Table 1).
template <typename Scalar>
struct KinematicControllerParams {
  KinematicInvariantGains<Scalar> invariant;      ///< law (6)
  KinematicSingularityGains<Scalar> singularity;  ///< law (7)
  Scalar eta_bar = Scalar(kDefaultEtaBar);        ///< switching threshold η̄ [-], > 0

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    invariant.validate();
    singularity.validate();
    detail::require_positive("KinematicControllerParams::eta_bar", eta_bar);
  }
};

/// @brief Switched kinematic controller stabilising the kinematic unicycle (1a) at the origin.
template <typename Scalar>
class KinematicController {
 public:
  using State = Pose<Scalar>;
  using Input = Velocity<Scalar>;
  using Params = KinematicControllerParams<Scalar>;
  using Limits = VelocityLimits<Scalar>;
  using Switched = SwitchedLaw<KinematicInvariantLaw<Scalar>, KinematicSingularityLaw<Scalar>>;

  /// @throws InvalidParameter if @p params is invalid.
  explicit KinematicController(const Params& params = {})
      : params_((params.validate(), params)),
        law_(KinematicInvariantLaw<Scalar>(params.invariant),
             KinematicSingularityLaw<Scalar>(params.singularity), params.eta_bar) {}

  /// @brief The active law (the paper's memoryless η rule) and its (v, ω) at @p pose.
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& pose) const noexcept {
    return compute(pose, heading_of(pose));
  }

  /// @brief As compute(pose), with sin θ and cos θ supplied by the caller (an integrator that
  /// shares them with the model).
  /// @param heading θ = pose's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(
      const State& pose, const HeadingTrig<Scalar>& heading) const noexcept {
    return compute_at_threshold(pose, law_.eta_bar(), heading);
  }

  /// @brief As compute(pose), with hysteresis: leaving the invariant law takes |η| ≥ η̄ + h.
  /// @param previous the law active before this call
  /// @param hysteresis h ≥ 0 (0: the paper's rule)
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& pose, Law previous,
                                                       const Scalar& hysteresis) const noexcept {
    return compute_at_threshold(pose, law_.threshold(previous, hysteresis), heading_of(pose));
  }

  /// @brief (v, ω) of the given @p law at @p pose (for holding a law over an integration step).
  UNICYCLE_CONTROL_INLINE Input command(const State& pose, Law law) const noexcept {
    return command(pose, law, heading_of(pose));
  }

  /// @brief As command(pose, law), with sin θ and cos θ supplied by the caller.
  /// @param heading θ = pose's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE Input command(const State& pose, Law law,
                                        const HeadingTrig<Scalar>& heading) const noexcept {
    const PowerForm<Scalar> z = to_power_form(pose, heading);
    return detail::velocity_from_integrator_input(
        z, law_.evaluate(law, detail::integrator_from_power_form(z)));
  }

  /// @brief The law the η rule selects at @p pose.
  Law select_law(const State& pose) const noexcept { return law_.select(to_integrator(pose)); }

  /// @brief The switched command compute(pose).input.
  Input operator()(const State& pose) const noexcept { return compute(pose).input; }

  const Params& params() const noexcept { return params_; }
  const Switched& switched_law() const noexcept { return law_; }

 private:
  UNICYCLE_CONTROL_INLINE static HeadingTrig<Scalar> heading_of(const State& pose) {
    return HeadingTrig<Scalar>::of(pose[state_index::kTheta]);
  }

  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute_at_threshold(
      const State& pose, const Scalar& threshold,
      const HeadingTrig<Scalar>& heading) const noexcept {
    const PowerForm<Scalar> z = to_power_form(pose, heading);
    const IntegratorState<Scalar> x = detail::integrator_from_power_form(z);
    const Law law = unicycle_control::select_law(x, threshold);
    return {detail::velocity_from_integrator_input(z, law_.evaluate(law, x)), law};
  }

  Params params_;
  Switched law_;
};

using KinematicControllerParamsd = KinematicControllerParams<double>;
using KinematicControllerParamsf = KinematicControllerParams<float>;
using KinematicControllerd = KinematicController<double>;
using KinematicControllerf = KinematicController<float>;

}  // namespace unicycle_control
