/// @file
/// @brief The kinematic controller on the dynamic model (Section IV-A): its (v, ω) tracked by
/// proportional feedback F = kF (v_ref − v), N = kN (ω_ref − ω), optionally saturated.
#pragma once

#include <optional>
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/heading_trig.hpp"

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/table1.hpp"

namespace unicycle_control {

/// @brief Velocity-tracking feedback. Table 1's "feedback gain = 200" does not say whether it
/// multiplies m and I (equations.md, note 4); here each gain carries its own units, so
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

/// @brief The switched kinematic controller driving the dynamic model through velocity tracking.
template <typename Scalar>
class TrackedKinematicController {
 public:
  using State = DynamicState<Scalar>;
  using Input = Wrench<Scalar>;
  using Params = VelocityTrackingParams<Scalar>;
  using Limits = WrenchLimits<Scalar>;

  /// @throws InvalidParameter if @p params is invalid.
  explicit TrackedKinematicController(const Params& params = {})
      : params_((params.validate(), params)), kinematic_(params.controller) {}

  /// @brief The active law and the tracking (F, N) at @p state.
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state) const noexcept {
    const ControlOutput<Velocity<Scalar>> reference = kinematic_.compute(state.template head<3>());
    return {track(state, reference.input), reference.law};
  }

  /// @brief As compute(state), with sin θ and cos θ supplied by the caller (an integrator that
  /// shares them with the model).
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(
      const State& state, const HeadingTrig<Scalar>& heading) const noexcept {
    const ControlOutput<Velocity<Scalar>> reference =
        kinematic_.compute(state.template head<3>(), heading);
    return {track(state, reference.input), reference.law};
  }

  /// @brief As compute(state), with hysteresis on the kinematic controller's η switch.
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state, Law previous,
                                                       const Scalar& hysteresis) const noexcept {
    const ControlOutput<Velocity<Scalar>> reference =
        kinematic_.compute(state.template head<3>(), previous, hysteresis);
    return {track(state, reference.input), reference.law};
  }

  /// @brief The tracking (F, N) of the given @p law's (v, ω) at @p state.
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law) const noexcept {
    return track(state, kinematic_.command(state.template head<3>(), law));
  }

  /// @brief As command(state, law), with sin θ and cos θ supplied by the caller.
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law,
                                        const HeadingTrig<Scalar>& heading) const noexcept {
    return track(state, kinematic_.command(state.template head<3>(), law, heading));
  }

  /// @brief The switched command compute(state).input.
  Input operator()(const State& state) const noexcept { return compute(state).input; }

  const Params& params() const noexcept { return params_; }
  const KinematicController<Scalar>& kinematic() const noexcept { return kinematic_; }

 private:
  UNICYCLE_CONTROL_INLINE Input track(const State& state,
                                      const Velocity<Scalar>& reference) const noexcept {
    const Input wrench(
        params_.force_gain * (reference[input_index::kLinear] - state[state_index::kV]),
        params_.torque_gain * (reference[input_index::kAngular] - state[state_index::kOmega]));
    return params_.limits ? limit(wrench, *params_.limits) : wrench;
  }

  Params params_;
  KinematicController<Scalar> kinematic_;
};

using VelocityTrackingParamsd = VelocityTrackingParams<double>;
using VelocityTrackingParamsf = VelocityTrackingParams<float>;
using TrackedKinematicControllerd = TrackedKinematicController<double>;
using TrackedKinematicControllerf = TrackedKinematicController<float>;

}  // namespace unicycle_control
