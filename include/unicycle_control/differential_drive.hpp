/// @file
/// @brief A differential-drive base as a unicycle: (v, ω) ↔ wheel angular speeds and
/// (F, N) ↔ wheel torques, with per-wheel speed and torque limits.
///
/// Wheels of radius r on an axle of length b (track width), left and right:
/// v = r (φ̇R + φ̇L) / 2, ω = r (φ̇R − φ̇L) / b; F = (τR + τL) / r, N = b (τR − τL) / (2 r).
/// Wheel inertia and friction are not modelled (lump them into m and I).
#pragma once

#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

namespace quantity {
struct WheelSpeeds;
struct WheelTorques;
}  // namespace quantity

/// @brief (φ̇L, φ̇R): left and right wheel angular speeds [rad/s].
template <typename Scalar>
using WheelSpeeds = TaggedVector<quantity::WheelSpeeds, Scalar, 2>;

/// @brief (τL, τR): left and right wheel torques [N m].
template <typename Scalar>
using WheelTorques = TaggedVector<quantity::WheelTorques, Scalar, 2>;

UNICYCLE_CONTROL_SCALAR_ALIASES(WheelSpeeds);
UNICYCLE_CONTROL_SCALAR_ALIASES(WheelTorques);

/// @brief Indices into WheelSpeeds and WheelTorques.
namespace wheel_index {
inline constexpr int kLeft = 0;   ///< the left wheel's entry
inline constexpr int kRight = 1;  ///< the right wheel's entry
}  // namespace wheel_index

/// @brief Geometry and per-wheel limits of a differential-drive base. The paper has no wheels;
/// the defaults are a small indoor base.
template <typename Scalar>
struct DifferentialDriveParams {
  Scalar wheel_radius = Scalar(0.1);               ///< r [m], > 0
  Scalar track_width = Scalar(0.5);                ///< b [m], distance between the wheels, > 0
  Scalar max_wheel_speed = Scalar(20);             ///< |φ̇| bound [rad/s], > 0
  Scalar max_wheel_torque = Scalar(5);             ///< |τ| bound [N m], > 0
  LimitMode mode = LimitMode::kPreserveDirection;  ///< how both limits are applied

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("DifferentialDriveParams::wheel_radius", wheel_radius);
    detail::require_positive("DifferentialDriveParams::track_width", track_width);
    detail::require_positive("DifferentialDriveParams::max_wheel_speed", max_wheel_speed);
    detail::require_positive("DifferentialDriveParams::max_wheel_torque", max_wheel_torque);
  }
};

/// @brief The wheel transforms and limits of a differential-drive base.
template <typename Scalar>
class DifferentialDrive {
 public:
  using Params = DifferentialDriveParams<Scalar>;  ///< r, b and the wheel limits

  /// @throws InvalidParameter if @p params is invalid.
  explicit DifferentialDrive(const Params& params = {}) : params_(detail::validated(params)) {}

  /// @brief (v, ω) → (φ̇L, φ̇R) = ((v − ω b/2) / r, (v + ω b/2) / r).
  WheelSpeeds<Scalar> wheel_speeds(const Velocity<Scalar>& velocity) const noexcept {
    const Scalar v = velocity[input_index::kLinear];
    const Scalar half_turn = velocity[input_index::kAngular] * params_.track_width / Scalar(2);
    return WheelSpeeds<Scalar>((v - half_turn) / params_.wheel_radius,
                               (v + half_turn) / params_.wheel_radius);
  }

  /// @brief (φ̇L, φ̇R) → (v, ω).
  Velocity<Scalar> velocity(const WheelSpeeds<Scalar>& speeds) const noexcept {
    const Scalar left = speeds[wheel_index::kLeft];
    const Scalar right = speeds[wheel_index::kRight];
    return Velocity<Scalar>(params_.wheel_radius * (right + left) / Scalar(2),
                            params_.wheel_radius * (right - left) / params_.track_width);
  }

  /// @brief (F, N) → (τL, τR) = (r/2 (F − 2N/b), r/2 (F + 2N/b)).
  WheelTorques<Scalar> wheel_torques(const Wrench<Scalar>& wrench) const noexcept {
    const Scalar f = wrench[input_index::kLinear];
    const Scalar n = Scalar(2) * wrench[input_index::kAngular] / params_.track_width;
    const Scalar half_r = params_.wheel_radius / Scalar(2);
    return WheelTorques<Scalar>(half_r * (f - n), half_r * (f + n));
  }

  /// @brief (τL, τR) → (F, N).
  Wrench<Scalar> wrench(const WheelTorques<Scalar>& torques) const noexcept {
    const Scalar left = torques[wheel_index::kLeft];
    const Scalar right = torques[wheel_index::kRight];
    return Wrench<Scalar>(
        (right + left) / params_.wheel_radius,
        params_.track_width * (right - left) / (Scalar(2) * params_.wheel_radius));
  }

  /// @brief Wheel speeds inside ±max_wheel_speed. kPreserveDirection scales both wheels by one
  /// factor, which keeps the direction of (v, ω) (the map is linear); kClamp clamps each.
  WheelSpeeds<Scalar> limit_speeds(const WheelSpeeds<Scalar>& speeds) const noexcept {
    return detail::limit_pair(speeds, params_.max_wheel_speed, params_.max_wheel_speed,
                              params_.mode);
  }

  /// @brief Wheel torques inside ±max_wheel_torque, keeping the direction of (F, N) or clamping.
  WheelTorques<Scalar> limit_torques(const WheelTorques<Scalar>& torques) const noexcept {
    return detail::limit_pair(torques, params_.max_wheel_torque, params_.max_wheel_torque,
                              params_.mode);
  }

  /// @brief (v, ω) as the base can execute it: through the wheels and their speed limits.
  Velocity<Scalar> achievable_velocity(const Velocity<Scalar>& command) const noexcept {
    return velocity(limit_speeds(wheel_speeds(command)));
  }

  /// @brief (F, N) as the base can apply it: through the wheels and their torque limits.
  Wrench<Scalar> achievable_wrench(const Wrench<Scalar>& command) const noexcept {
    return wrench(limit_torques(wheel_torques(command)));
  }

  /// @brief The parameters, as validated by the constructor.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DifferentialDriveParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(DifferentialDrive);

}  // namespace unicycle_control
