/// @file
/// @brief The singularity measure η = x3 / √(x1² + x2²) and the switching rule on it.
#pragma once

#include <cmath>
#include <limits>
#include "unicycle_control/detail/inline.hpp"

#include <Eigen/Core>

#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Default switching threshold η̄. The paper gives none (docs/derivations.md, note 1);
/// docs/reproduction.md's η̄ sweep is the evidence for this choice.
inline constexpr double kDefaultEtaBar = 3.0;

/// @brief η = x3 / √(x1² + x2²) (Section III-A), from the first three entries of @p x.
///
/// ±∞ on the singular set D∞ = {x1 = x2 = 0, x3 ≠ 0} (also where x1² + x2² underflows to zero
/// or x3 / r overflows: numerically the same set); 0 at the origin, where x3 / r is 0/0.
/// No operation here produces NaN or raises a floating-point exception for finite input.
/// @param x (x1, x2, x3) or ρ = (x1, x2, x3, ẋ1, ẋ2)
template <typename Derived>
typename Derived::Scalar singularity_measure(const Eigen::MatrixBase<Derived>& x) {
  using Scalar = typename Derived::Scalar;
  using std::abs;
  using std::sqrt;
  const Scalar x3 = x[2];
  const Scalar r2 = x[0] * x[0] + x[1] * x[1];
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  if (!(r2 > Scalar(0))) {
    return x3 == Scalar(0) ? Scalar(0) : (x3 > Scalar(0) ? inf : -inf);
  }
  const Scalar r = sqrt(r2);
  if (r < Scalar(1) && abs(x3) > r * std::numeric_limits<Scalar>::max()) {
    return x3 > Scalar(0) ? inf : -inf;
  }
  return x3 / r;
}

/// @brief The paper's switching rule: the singularity law on D_η̄ = {|η| ≥ η̄}, else the
/// invariant-manifold law.
///
/// Evaluated as x3 ≠ 0 and |x3| ≥ η̄ r, which is |η| ≥ η̄ without the division, so the origin
/// (η = 0) selects the invariant law and D∞ (η = ±∞) the singularity law.
/// @param x (x1, x2, x3) or ρ = (x1, x2, x3, ẋ1, ẋ2)
/// @param eta_bar the threshold η̄ > 0
template <typename Derived>
UNICYCLE_CONTROL_INLINE Law select_law(const Eigen::MatrixBase<Derived>& x,
                                       const typename Derived::Scalar& eta_bar) {
  using Scalar = typename Derived::Scalar;
  using std::abs;
  using std::sqrt;
  const Scalar x3 = x[2];
  const Scalar r = sqrt(x[0] * x[0] + x[1] * x[1]);
  return (x3 != Scalar(0) && abs(x3) >= eta_bar * r) ? Law::kSingularity : Law::kInvariant;
}

/// @brief The threshold on |η| for leaving the @p previous law: η̄ + h out of the invariant law,
/// η̄ out of the singularity law. h = 0 is the paper's memoryless rule; h > 0 keeps measurement
/// noise near |η| = η̄ from toggling the laws.
/// @param eta_bar η̄ > 0
/// @param hysteresis h ≥ 0
/// @param previous the law active before
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Scalar switch_threshold(const Scalar& eta_bar, const Scalar& hysteresis,
                                                Law previous) noexcept {
  return previous == Law::kInvariant ? eta_bar + hysteresis : eta_bar;
}

}  // namespace unicycle_control
