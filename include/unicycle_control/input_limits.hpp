/// @file
/// @brief Bounds on the robot inputs: |v|, |ω| for the kinematic model and |F|, |N| for the
/// dynamic one (the paper's "constrained kinematic" run limits F and N; it gives no values).
#pragma once

#include <algorithm>
#include <cmath>
#include "unicycle_control/detail/aliases.hpp"

#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief How a two-input command is brought inside its bounds.
enum class LimitMode {
  kClamp,              ///< each input clamped on its own (plain actuator saturation)
  kPreserveDirection,  ///< both scaled by one factor: the direction (curvature) is kept
};

/// @brief Symmetric bounds |F| ≤ max_force, |N| ≤ max_torque.
template <typename Scalar>
struct WrenchLimits {
  Scalar max_force = Scalar(50);       ///< [N], > 0 (default: the range of the paper's Fig. 3)
  Scalar max_torque = Scalar(50);      ///< [N m], > 0 (default: the range of the paper's Fig. 3)
  LimitMode mode = LimitMode::kClamp;  ///< clamp each input, or keep the direction

  /// @throws InvalidParameter if a bound is non-finite or not positive.
  void validate() const {
    detail::require_positive("WrenchLimits::max_force", max_force);
    detail::require_positive("WrenchLimits::max_torque", max_torque);
  }
};

/// @brief Symmetric bounds |v| ≤ max_speed, |ω| ≤ max_turn_rate.
template <typename Scalar>
struct VelocityLimits {
  Scalar max_speed = Scalar(1);        ///< [m/s], > 0
  Scalar max_turn_rate = Scalar(1);    ///< [rad/s], > 0
  LimitMode mode = LimitMode::kClamp;  ///< clamp each input, or keep the direction

  /// @throws InvalidParameter if a bound is non-finite or not positive.
  void validate() const {
    detail::require_positive("VelocityLimits::max_speed", max_speed);
    detail::require_positive("VelocityLimits::max_turn_rate", max_turn_rate);
  }
};

namespace detail {

// Brings (a, b) inside |a| ≤ max_a, |b| ≤ max_b. A NaN input comes out as 0 (std::clamp
// would pass it through), so a limited command is always finite.
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> limit_pair(const Eigen::Matrix<Scalar, 2, 1>& input, Scalar max_a,
                                       Scalar max_b, LimitMode mode) noexcept {
  using std::abs;
  const Scalar a = is_nan(input[0]) ? Scalar(0) : input[0];
  const Scalar b = is_nan(input[1]) ? Scalar(0) : input[1];
  if (mode == LimitMode::kClamp) {
    return {std::clamp(a, -max_a, max_a), std::clamp(b, -max_b, max_b)};
  }
  auto scale = Scalar(1);
  if (abs(a) > max_a) scale = max_a / abs(a);
  if (abs(b) * scale > max_b) scale = max_b / abs(b);
  // ±Inf inputs: scale is 0 there; clamp the product so Inf * 0 never appears.
  return {std::clamp(is_finite(a) ? a * scale : a, -max_a, max_a),
          std::clamp(is_finite(b) ? b * scale : b, -max_b, max_b)};
}

}  // namespace detail

/// @brief (F, N) brought inside @p limits by limits.mode.
template <typename Scalar>
Wrench<Scalar> limit(const Wrench<Scalar>& wrench, const WrenchLimits<Scalar>& limits) noexcept {
  return detail::limit_pair(wrench, limits.max_force, limits.max_torque, limits.mode);
}

/// @brief (v, ω) brought inside @p limits by limits.mode.
template <typename Scalar>
Velocity<Scalar> limit(const Velocity<Scalar>& velocity,
                       const VelocityLimits<Scalar>& limits) noexcept {
  return detail::limit_pair(velocity, limits.max_speed, limits.max_turn_rate, limits.mode);
}

UNICYCLE_CONTROL_SCALAR_ALIASES(WrenchLimits);
UNICYCLE_CONTROL_SCALAR_ALIASES(VelocityLimits);

}  // namespace unicycle_control
