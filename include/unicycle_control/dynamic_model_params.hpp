/// @file
/// @brief The dynamic unicycle's mass and inertia, on their own: the dynamic controller and the
/// input transform of (5) need them without the model.
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/validation.hpp"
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

UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicModelParams);

}  // namespace unicycle_control
