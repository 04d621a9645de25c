/// @file
/// @brief Bounds on the dynamic model's inputs |F| and |N| (the "constrained" runs of Fig. 3).
#pragma once

#include <algorithm>

#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Symmetric bounds |F| ≤ max_force, |N| ≤ max_torque. The paper gives no values.
template <typename Scalar>
struct WrenchLimits {
  Scalar max_force = Scalar(50);   ///< [N], > 0 (50 N: Fig. 3's axis range)
  Scalar max_torque = Scalar(50);  ///< [N m], > 0 (50 N m: Fig. 3's axis range)

  /// @throws InvalidParameter if a bound is non-finite or not positive.
  void validate() const {
    detail::require_positive("WrenchLimits::max_force", max_force);
    detail::require_positive("WrenchLimits::max_torque", max_torque);
  }
};

/// @brief Clamps each input to its bound independently (the plain actuator-saturation model).
template <typename Scalar>
Wrench<Scalar> clamp(const Wrench<Scalar>& wrench, const WrenchLimits<Scalar>& limits) noexcept {
  return Wrench<Scalar>(
      std::clamp(wrench[input_index::kLinear], -limits.max_force, limits.max_force),
      std::clamp(wrench[input_index::kAngular], -limits.max_torque, limits.max_torque));
}

using WrenchLimitsd = WrenchLimits<double>;
using WrenchLimitsf = WrenchLimits<float>;

}  // namespace unicycle_control
