/// @file
/// @brief What every control law of the library is made of: its state, input and gains types, a
/// constructor that validates the gains once, the call, and the gains.
#pragma once

#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/validation.hpp"

namespace unicycle_control {

/// @brief The scaffold of a control law on the transformed state (laws (6) to (9) and the
/// practical mode's two). @p Derived provides the law itself as
/// `static Input evaluate(const Gains&, const State&) noexcept`, which controllers call with the
/// gains they store (validated once, in their parameters); a law object stores its own.
/// A law of your own derives from it the same way (CRTP) and works with SwitchedLaw.
/// @tparam Derived the law
/// @tparam StateType the coordinates it acts on (IntegratorState, DoubleIntegratorState)
/// @tparam InputType its output (IntegratorInput)
/// @tparam GainsType its gains, with `validate()` throwing InvalidParameter
template <typename Derived, typename StateType, typename InputType, typename GainsType>
class LawBase {
 public:
  using State = StateType;  ///< the coordinates the law acts on
  using Input = InputType;  ///< (u1, u2)
  using Gains = GainsType;  ///< validated once, by the constructor

  /// @throws InvalidParameter if @p gains is invalid.
  explicit LawBase(const Gains& gains = {}) : gains_(detail::validated(gains)) {}

  /// @param x the state in the law's coordinates
  /// @return (u1, u2)
  UNICYCLE_CONTROL_INLINE Input operator()(const State& x) const noexcept {
    return Derived::evaluate(gains_, x);
  }

  /// @brief The gains, as validated by the constructor.
  const Gains& gains() const noexcept { return gains_; }

 private:
  Gains gains_;
};

}  // namespace unicycle_control
