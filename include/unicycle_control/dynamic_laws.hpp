/// @file
/// @brief The dynamic control laws on the extended nonholonomic double integrator (5): the
/// invariant-manifold law (8) and the singularity law (9).
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/law_base.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/table1.hpp"

namespace unicycle_control {

/// @brief Gains of the dynamic invariant-manifold law (8) (defaults: Table 1).
///
/// Any positive gains give a stable closed loop; Prop. 3.4's k2²/4 > k1, k3 (real roots, no
/// overshoot) is reported by violated_conditions(). Table 1 violates it and is accepted.
template <typename Scalar>
struct DynamicInvariantGains {
  Scalar k1 = Scalar(table1::kDynamicK1);  ///< k1 [1/s²], > 0: stiffness of x1, x2
  Scalar k2 = Scalar(table1::kDynamicK2);  ///< k2 [1/s], > 0: damping of x1, x2 and x3
  Scalar k3 = Scalar(table1::kDynamicK3);  ///< k3 [1/s²], > 0: stiffness of x3

  /// @throws InvalidParameter if a gain is non-finite or not positive.
  void validate() const {
    detail::require_positive("DynamicInvariantGains::k1", k1);
    detail::require_positive("DynamicInvariantGains::k2", k2);
    detail::require_positive("DynamicInvariantGains::k3", k3);
  }
};

/// @brief Gains of the dynamic singularity law (9) (defaults: Table 1).
template <typename Scalar>
struct DynamicSingularityGains {
  Scalar ks1 = Scalar(table1::kDynamicKs1);  ///< ks1 [1/s²], > 0: position feedback
  Scalar ks2 = Scalar(table1::kDynamicKs2);  ///< ks2 [1/s], > 0: rate feedback
  Scalar kd = Scalar(table1::kDynamicKd);    ///< kd [x-units/s²], > 0: constant push off G∞

  /// @throws InvalidParameter if a gain is non-finite or not positive.
  void validate() const {
    detail::require_positive("DynamicSingularityGains::ks1", ks1);
    detail::require_positive("DynamicSingularityGains::ks2", ks2);
    detail::require_positive("DynamicSingularityGains::kd", kd);
  }
};

/// @brief Invariant-manifold law (8):
/// u1 = −k1 x1 − k2 ẋ1 + k3 (x3 / r²) x2, u2 = −k1 x2 − k2 ẋ2 − k3 (x3 / r²) x1.
///
/// Closed loop with (5): ẍ3 + k2 ẋ3 + k3 x3 = 0 exactly (Prop. 3.4). Like (6) it is undefined
/// on G∞; there the singular term is dropped, and beyond |η| = 1/ε it saturates.
template <typename Scalar>
class DynamicInvariantLaw
    : public LawBase<DynamicInvariantLaw<Scalar>, DoubleIntegratorState<Scalar>,
                     IntegratorInput<Scalar>, DynamicInvariantGains<Scalar>> {
 public:
  using State = DoubleIntegratorState<Scalar>;  ///< ρ = (x1, x2, x3, ẋ1, ẋ2) of (5)
  using Input = IntegratorInput<Scalar>;        ///< (u1, u2)
  using Gains = DynamicInvariantGains<Scalar>;  ///< k1, k2, k3

  /// @throws InvalidParameter if @p gains is invalid.
  using DynamicInvariantLaw::LawBase::LawBase;

  /// @brief The law with @p gains that the caller has validated (a controller stores its
  /// gains once, in its parameters, and calls this).
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& rho) noexcept {
    const detail::SingularTerm<Scalar> s = detail::singular_term(rho[0], rho[1], rho[2]);
    return Input(-gains.k1 * rho[0] - gains.k2 * rho[3] + gains.k3 * s.t2,
                 -gains.k1 * rho[1] - gains.k2 * rho[4] - gains.k3 * s.t1);
  }
};

/// @brief Singularity law (9): u1 = ks2 ẋ1 + ks1 x1 + kd, u2 = ks2 ẋ2 + ks1 x2 + kd.
///
/// Closed loop: ẍi = ks2 ẋi + ks1 xi + kd, whose roots ½ks2 ± ½√(ks2² + 4 ks1) have one positive
/// (Prop. 3.5 prints a sign slip, docs/derivations.md, note 3): x1, x2 grow and leave G_η̄.
template <typename Scalar>
class DynamicSingularityLaw
    : public LawBase<DynamicSingularityLaw<Scalar>, DoubleIntegratorState<Scalar>,
                     IntegratorInput<Scalar>, DynamicSingularityGains<Scalar>> {
 public:
  using State = DoubleIntegratorState<Scalar>;    ///< ρ = (x1, x2, x3, ẋ1, ẋ2) of (5)
  using Input = IntegratorInput<Scalar>;          ///< (u1, u2)
  using Gains = DynamicSingularityGains<Scalar>;  ///< ks1, ks2, kd

  /// @throws InvalidParameter if @p gains is invalid.
  using DynamicSingularityLaw::LawBase::LawBase;

  /// @brief The law with @p gains that the caller has validated (a controller stores its
  /// gains once, in its parameters, and calls this).
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& rho) noexcept {
    return Input(gains.ks2 * rho[3] + gains.ks1 * rho[0] + gains.kd,
                 gains.ks2 * rho[4] + gains.ks1 * rho[1] + gains.kd);
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicInvariantGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicSingularityGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicInvariantLaw);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicSingularityLaw);

}  // namespace unicycle_control
