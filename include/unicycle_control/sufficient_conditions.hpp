/// @file
/// @brief The paper's sufficient conditions on the gains, reported rather than enforced.
///
/// They are sufficient, not necessary: Table 1's dynamic gains violate the damping conditions
/// and the closed loop is still stable, only underdamped (docs/derivations.md, note 2). Conditions
/// that depend on the initial state (η̄ and kd bounds in Props. 3.3, 3.5) are not covered.
#pragma once

#include <vector>

#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/kinematic_controller.hpp"

namespace unicycle_control {

/// @brief One of the paper's sufficient conditions on the gains.
enum class SufficientCondition {
  kKinematicK2GreaterThanK1,     ///< Prop. 3.2: k2 > k1 makes |η| < η̄ invariant (one switch)
  kDynamicK1BelowQuarterK2Sq,    ///< Prop. 3.4: k2²/4 > k1 (x1, x2 not underdamped on Md)
  kDynamicK3BelowQuarterK2Sq,    ///< Prop. 3.4: k2²/4 > k3 (x3 not underdamped)
  kDynamicKs1BelowQuarterKs2Sq,  ///< Prop. 3.5: ks2²/4 > ks1
};

/// @brief The condition as a formula, e.g. "k2 > k1 (Prop. 3.2)".
inline const char* to_string(SufficientCondition condition) noexcept {
  switch (condition) {
    case SufficientCondition::kKinematicK2GreaterThanK1:
      return "k2 > k1 (Prop. 3.2)";
    case SufficientCondition::kDynamicK1BelowQuarterK2Sq:
      return "k2^2/4 > k1 (Prop. 3.4)";
    case SufficientCondition::kDynamicK3BelowQuarterK2Sq:
      return "k2^2/4 > k3 (Prop. 3.4)";
    case SufficientCondition::kDynamicKs1BelowQuarterKs2Sq:
      return "ks2^2/4 > ks1 (Prop. 3.5)";
  }
  return "unknown condition";
}

/// @brief The sufficient conditions that the kinematic gains violate (empty: none).
template <typename Scalar>
std::vector<SufficientCondition> violated_conditions(const KinematicControllerParams<Scalar>& p) {
  std::vector<SufficientCondition> violated;
  if (!(p.invariant.k2 > p.invariant.k1)) {
    violated.push_back(SufficientCondition::kKinematicK2GreaterThanK1);
  }
  return violated;
}

/// @brief The sufficient conditions that the dynamic gains violate (empty: none).
template <typename Scalar>
std::vector<SufficientCondition> violated_conditions(const DynamicControllerParams<Scalar>& p) {
  std::vector<SufficientCondition> violated;
  const Scalar quarter_k2_sq = p.invariant.k2 * p.invariant.k2 / Scalar(4);
  if (!(quarter_k2_sq > p.invariant.k1)) {
    violated.push_back(SufficientCondition::kDynamicK1BelowQuarterK2Sq);
  }
  if (!(quarter_k2_sq > p.invariant.k3)) {
    violated.push_back(SufficientCondition::kDynamicK3BelowQuarterK2Sq);
  }
  if (!(p.singularity.ks2 * p.singularity.ks2 / Scalar(4) > p.singularity.ks1)) {
    violated.push_back(SufficientCondition::kDynamicKs1BelowQuarterKs2Sq);
  }
  return violated;
}

}  // namespace unicycle_control
