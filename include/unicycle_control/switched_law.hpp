/// @file
/// @brief The η switch: an invariant-manifold law on |η| < η̄, a singularity law on |η| ≥ η̄.
#pragma once

#include <type_traits>

#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief The input of the law @p law selects at @p x: the η switch's one evaluation, shared by
/// SwitchedLaw and every SwitchedController (which selects @p law by select_law() and
/// switch_threshold(), or its Spec's floored rule).
/// @tparam InvariantLaw the law on |η| < η̄, on LawBase (a static `evaluate(gains, x)`)
/// @tparam SingularityLaw the law on D_η̄, likewise
/// @param law the law selected
/// @param invariant the invariant law's gains (validated)
/// @param singularity the singularity law's gains (validated)
/// @param x the coordinates both laws act on
template <typename InvariantLaw, typename SingularityLaw>
UNICYCLE_CONTROL_INLINE typename InvariantLaw::Input switched_input(
    Law law, const typename InvariantLaw::Gains& invariant,
    const typename SingularityLaw::Gains& singularity,
    const typename InvariantLaw::State& x) noexcept {
  return law == Law::kInvariant ? InvariantLaw::evaluate(invariant, x)
                                : SingularityLaw::evaluate(singularity, x);
}

/// @brief Combines an invariant-manifold law and a singularity law with the paper's memoryless
/// switch on η (Props. 3.2, 3.3, 3.5). Works on the integrator (4) or double integrator (5),
/// with any two laws on LawBase (the library's six, or your own).
template <typename InvariantLaw, typename SingularityLaw>
class SwitchedLaw {
 public:
  using State = typename InvariantLaw::State;  ///< both laws' coordinates
  using Input = typename InvariantLaw::Input;  ///< (u1, u2)
  using Scalar = typename State::Scalar;       ///< float or double
  static_assert(std::is_same_v<State, typename SingularityLaw::State>,
                "SwitchedLaw: both laws must act on the same state type");
  static_assert(std::is_same_v<Input, typename SingularityLaw::Input>,
                "SwitchedLaw: both laws must return the same input type");

  /// @param invariant the law on |η| < η̄
  /// @param singularity the law on D_η̄
  /// @param eta_bar the threshold η̄ [-], > 0
  /// @throws InvalidParameter if @p eta_bar is non-finite or not positive.
  SwitchedLaw(const InvariantLaw& invariant, const SingularityLaw& singularity,
              const Scalar& eta_bar)
      : invariant_(invariant), singularity_(singularity), eta_bar_(eta_bar) {
    detail::require_positive("SwitchedLaw::eta_bar", eta_bar_);
  }

  /// @brief The law the paper's rule selects at @p x (see select_law()).
  UNICYCLE_CONTROL_INLINE Law select(const State& x) const noexcept {
    return select_law(x, eta_bar_);
  }

  /// @brief The threshold on |η| for leaving @p previous: η̄ + h out of the invariant law,
  /// η̄ out of the singularity law (h = 0 is the paper's memoryless rule).
  Scalar threshold(Law previous, const Scalar& hysteresis) const noexcept {
    return switch_threshold(eta_bar_, hysteresis, previous);
  }

  /// @brief The output of the given @p law at @p x.
  UNICYCLE_CONTROL_INLINE Input evaluate(Law law, const State& x) const noexcept {
    return switched_input<InvariantLaw, SingularityLaw>(law, invariant_.gains(),
                                                        singularity_.gains(), x);
  }

  /// @brief The switched control: evaluate(select(x), x).
  Input operator()(const State& x) const noexcept { return evaluate(select(x), x); }

  /// @brief The law on |η| < η̄.
  const InvariantLaw& invariant() const noexcept { return invariant_; }
  /// @brief The law on D_η̄.
  const SingularityLaw& singularity() const noexcept { return singularity_; }
  /// @brief The threshold η̄.
  Scalar eta_bar() const noexcept { return eta_bar_; }

 private:
  InvariantLaw invariant_;
  SingularityLaw singularity_;
  Scalar eta_bar_;
};

}  // namespace unicycle_control
