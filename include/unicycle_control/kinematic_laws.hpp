/// @file
/// @brief The kinematic control laws on the nonholonomic integrator (4): the invariant-manifold
/// law (6) and the singularity law (7).
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/law_base.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/table1.hpp"

namespace unicycle_control {

/// @brief Gains of the kinematic invariant-manifold law (6) (defaults: Table 1).
///
/// Prop. 3.2 needs k2 > k1 for |η| < η̄ to be invariant; that is reported by
/// violated_conditions(), not enforced here.
template <typename Scalar>
struct KinematicInvariantGains {
  Scalar k1 = Scalar(table1::kKinematicK1);  ///< k1 [1/s], > 0: decay rate of r = √(x1² + x2²)
  Scalar k2 = Scalar(table1::kKinematicK2);  ///< k2 [1/s], > 0: decay rate of x3

  /// @throws InvalidParameter if a gain is non-finite or not positive.
  void validate() const {
    detail::require_positive("KinematicInvariantGains::k1", k1);
    detail::require_positive("KinematicInvariantGains::k2", k2);
  }
};

/// @brief Gains of the kinematic singularity law (7) (defaults: Table 1).
template <typename Scalar>
struct KinematicSingularityGains {
  Scalar ks = Scalar(table1::kKinematicKs);  ///< ks [1/s], > 0: growth rate of x1, x2
  Scalar kp = Scalar(table1::kKinematicKp);  ///< kp [x-units/s], > 0: constant push off D∞

  /// @throws InvalidParameter if a gain is non-finite or not positive.
  void validate() const {
    detail::require_positive("KinematicSingularityGains::ks", ks);
    detail::require_positive("KinematicSingularityGains::kp", kp);
  }
};

/// @brief Invariant-manifold law (6): u1 = −k1 x1 + k2 (x3 / r²) x2, u2 = −k1 x2 − k2 (x3 / r²) x1.
///
/// Closed loop with (4): ẋ3 = −k2 x3, ṙ = −k1 r, η̇ = −(k2 − k1) η,
/// V = ½|x|² has V̇ = −k1 r² − k2 x3² (Prop. 3.1).
/// The law is undefined on D∞; there it returns −k1 (x1, x2) (the singular term dropped), and
/// for |η| beyond 1/ε the term saturates, so the output is finite for every finite input.
template <typename Scalar>
class KinematicInvariantLaw
    : public LawBase<KinematicInvariantLaw<Scalar>, IntegratorState<Scalar>,
                     IntegratorInput<Scalar>, KinematicInvariantGains<Scalar>> {
 public:
  using State = IntegratorState<Scalar>;          ///< (x1, x2, x3) of (3)
  using Input = IntegratorInput<Scalar>;          ///< (u1, u2)
  using Gains = KinematicInvariantGains<Scalar>;  ///< k1, k2

  /// @throws InvalidParameter if @p gains is invalid.
  using KinematicInvariantLaw::LawBase::LawBase;

  /// @brief The law with @p gains that the caller has validated (a controller stores its
  /// gains once, in its parameters, and calls this).
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& x) noexcept {
    const detail::SingularTerm<Scalar> s = detail::singular_term(x[0], x[1], x[2]);
    return Input(-gains.k1 * x[0] + gains.k2 * s.t2, -gains.k1 * x[1] - gains.k2 * s.t1);
  }
};

/// @brief Singularity law (7): u1 = ks x1 + kp, u2 = ks x2 + kp; drives r up exponentially
/// (ẋ3 = kp (x1 − x2)), out of D_η̄.
template <typename Scalar>
class KinematicSingularityLaw
    : public LawBase<KinematicSingularityLaw<Scalar>, IntegratorState<Scalar>,
                     IntegratorInput<Scalar>, KinematicSingularityGains<Scalar>> {
 public:
  using State = IntegratorState<Scalar>;            ///< (x1, x2, x3) of (3)
  using Input = IntegratorInput<Scalar>;            ///< (u1, u2)
  using Gains = KinematicSingularityGains<Scalar>;  ///< ks, kp

  /// @throws InvalidParameter if @p gains is invalid.
  using KinematicSingularityLaw::LawBase::LawBase;

  /// @brief The law with @p gains that the caller has validated (a controller stores its
  /// gains once, in its parameters, and calls this).
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& x) noexcept {
    return Input(gains.ks * x[0] + gains.kp, gains.ks * x[1] + gains.kp);
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicInvariantGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicSingularityGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicInvariantLaw);
UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicSingularityLaw);

}  // namespace unicycle_control
