/// @file
/// @brief The switched kinematic controller on the robot: pose → (2), (3) → laws (6)/(7) with
/// the η switch → inverse input transform of (4) → (v, ω).
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switched_controller.hpp"

namespace unicycle_control {

/// @brief Parameters of the switched kinematic controller: gains of (6) and (7) (defaults:
/// Table 1), η̄ and the switch's hysteresis.
template <typename Scalar>
struct KinematicControllerParams
    : SwitchedGains<KinematicInvariantGains<Scalar>, KinematicSingularityGains<Scalar>, Scalar> {
  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    this->invariant.validate();
    this->singularity.validate();
    detail::require_positive("KinematicControllerParams::eta_bar", this->eta_bar);
    detail::require_non_negative("KinematicControllerParams::eta_hysteresis", this->eta_hysteresis);
  }
};

/// @brief The kinematic unicycle (1a) seen by a switched controller: x from (3), laws (6)/(7),
/// (v, ω) from the inverse input transform of (4).
template <typename ScalarType>
struct KinematicControllerSpec
    : PaperSpecDefaults<ScalarType, Pose<ScalarType>, Velocity<ScalarType>,
                        KinematicControllerParams<ScalarType>> {
  using Scalar = ScalarType;                         ///< float or double
  using State = Pose<Scalar>;                        ///< (x, y, θ)
  using Input = Velocity<Scalar>;                    ///< (v, ω)
  using Params = KinematicControllerParams<Scalar>;  ///< gains of (6), (7) and η̄
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = VelocityLimits<Scalar>;
  /// @brief The integrator coordinates the laws act on.
  using Coordinates = IntegratorState<Scalar>;
  /// @brief The converging law: (6).
  using InvariantLaw = KinematicInvariantLaw<Scalar>;
  /// @brief The law on D_η̄: (7).
  using SingularityLaw = KinematicSingularityLaw<Scalar>;

  /// @brief Where the gains, η̄ and hysteresis are: the parameters themselves.
  static const Params& switched(const Params& params) noexcept { return params; }
  /// @brief As switched(const Params&), to set them.
  static Params& switched(Params& params) noexcept { return params; }

  /// @brief The coordinates the laws act on, from the power form @p z (and the state).

  UNICYCLE_CONTROL_INLINE static Coordinates coordinates(const PowerForm<Scalar>& z,
                                                         const State& /*pose*/) noexcept {
    return detail::integrator_from_power_form(z);
  }

  /// @brief The robot input for the laws' output @p u at @p z.

  UNICYCLE_CONTROL_INLINE static Input input(const PowerForm<Scalar>& z, const State& /*pose*/,
                                             const IntegratorInput<Scalar>& u,
                                             const Params& /*params*/) noexcept {
    return detail::velocity_from_integrator_input(z, u);
  }
};

/// @brief Switched kinematic controller stabilising the kinematic unicycle (1a) at the origin.
template <typename Scalar>
class KinematicController : public SwitchedController<KinematicControllerSpec<Scalar>> {
 public:
  using SwitchedController<KinematicControllerSpec<Scalar>>::SwitchedController;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicControllerParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicControllerSpec);
UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicController);

}  // namespace unicycle_control
