/// @file
/// @brief The kinematic controller on the dynamic model (Section IV-A): its (v, ω) tracked by
/// proportional feedback F = kF (v_ref − v), N = kN (ω_ref − ω), optionally saturated.
#pragma once

#include <optional>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switched_controller.hpp"
#include "unicycle_control/table1.hpp"

namespace unicycle_control {

/// @brief The gains of proportional velocity feedback, F = kF (v_ref − v), N = kN (ω_ref − ω).
/// Defaults: Table 1's feedback gain, read literally (docs/derivations.md, note 4).
template <typename Scalar>
struct VelocityFeedbackGains {
  Scalar force_gain = Scalar(table1::kVelocityFeedbackGain);   ///< kF [N s/m], > 0
  Scalar torque_gain = Scalar(table1::kVelocityFeedbackGain);  ///< kN [N m s/rad], > 0

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("VelocityFeedbackGains::force_gain", force_gain);
    detail::require_positive("VelocityFeedbackGains::torque_gain", torque_gain);
  }
};

/// @brief Velocity tracking (Section IV-A): the (F, N) that drives the speeds (v, ω) of
/// @p state towards @p reference. The one tracker of the library: the tracked kinematic
/// controller uses it with its gains, the practical dynamic controller with m b_v and I b_ω.
/// @param state the dynamic state; only its (v, ω) is read
/// @param reference (v_ref, ω_ref) [m/s, rad/s]
/// @param gains kF, kN
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Wrench<Scalar> track_velocity(
    const DynamicState<Scalar>& state, const Velocity<Scalar>& reference,
    const VelocityFeedbackGains<Scalar>& gains) noexcept {
  return Wrench<Scalar>(
      gains.force_gain * (reference[input_index::kLinear] - state[state_index::kV]),
      gains.torque_gain * (reference[input_index::kAngular] - state[state_index::kOmega]));
}

/// @brief Velocity-tracking feedback. Table 1's "feedback gain = 200" does not say whether it
/// multiplies m and I (docs/derivations.md, note 4); here each gain carries its own units, so
/// `force_gain = 200` is the literal reading and `force_gain = 200 * m` the scaled one.
template <typename Scalar>
struct VelocityTrackingParams {
  KinematicControllerParams<Scalar> controller;                ///< the tracked kinematic controller
  Scalar force_gain = Scalar(table1::kVelocityFeedbackGain);   ///< kF [N s/m], > 0
  Scalar torque_gain = Scalar(table1::kVelocityFeedbackGain);  ///< kN [N m s/rad], > 0
  std::optional<WrenchLimits<Scalar>>
      limits;  ///< none: unconstrained; set: "constrained kinematic"

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    controller.validate();
    detail::require_positive("VelocityTrackingParams::force_gain", force_gain);
    detail::require_positive("VelocityTrackingParams::torque_gain", torque_gain);
    if (limits) limits->validate();
  }
};

/// @brief The dynamic unicycle seen by the tracked kinematic controller: the kinematic
/// controller's x, laws and (v, ω) on the pose, then (F, N) from tracking that (v, ω).
template <typename ScalarType>
struct TrackedKinematicControllerSpec
    : PaperSpecDefaults<ScalarType, DynamicState<ScalarType>, Wrench<ScalarType>,
                        VelocityTrackingParams<ScalarType>> {
  using Scalar = ScalarType;           ///< float or double
  using State = DynamicState<Scalar>;  ///< (x, y, θ, v, ω)
  using Input = Wrench<Scalar>;        ///< (F, N)
  using Params =
      VelocityTrackingParams<Scalar>;  ///< the kinematic controller's and the tracking gains
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = WrenchLimits<Scalar>;
  /// @brief The integrator coordinates the laws act on.
  using Coordinates = IntegratorState<Scalar>;
  /// @brief The converging law: (6), tracked.
  using InvariantLaw = KinematicInvariantLaw<Scalar>;
  /// @brief The law on D_η̄: (7), tracked.
  using SingularityLaw = KinematicSingularityLaw<Scalar>;

  /// @brief Where the gains, η̄ and hysteresis are: the tracked controller's parameters.
  static const KinematicControllerParams<Scalar>& switched(const Params& params) noexcept {
    return params.controller;
  }
  /// @brief As switched(const Params&), to set them.
  static KinematicControllerParams<Scalar>& switched(Params& params) noexcept {
    return params.controller;
  }

  /// @brief The coordinates the laws act on, from the power form @p z (and the state).

  UNICYCLE_CONTROL_INLINE static Coordinates coordinates(const PowerForm<Scalar>& z,
                                                         const State& /*state*/) noexcept {
    return detail::integrator_from_power_form(z);
  }

  /// @brief The robot input for the laws' output @p u at @p z.

  UNICYCLE_CONTROL_INLINE static Input input(const PowerForm<Scalar>& z, const State& state,
                                             const IntegratorInput<Scalar>& u,
                                             const Params& params) noexcept {
    VelocityFeedbackGains<Scalar> gains;
    gains.force_gain = params.force_gain;
    gains.torque_gain = params.torque_gain;
    const Input wrench = track_velocity(state, detail::velocity_from_integrator_input(z, u), gains);
    return params.limits ? limit(wrench, *params.limits) : wrench;
  }
};

/// @brief The switched kinematic controller driving the dynamic model through velocity tracking.
template <typename Scalar>
class TrackedKinematicController
    : public SwitchedController<TrackedKinematicControllerSpec<Scalar>> {
 public:
  using SwitchedController<TrackedKinematicControllerSpec<Scalar>>::SwitchedController;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(VelocityFeedbackGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(VelocityTrackingParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(TrackedKinematicControllerSpec);
UNICYCLE_CONTROL_SCALAR_ALIASES(TrackedKinematicController);

}  // namespace unicycle_control
