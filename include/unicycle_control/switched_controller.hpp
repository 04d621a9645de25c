/// @file
/// @brief The switched controller on the robot, written once: robot state → power form (2) →
/// coordinates of (4) or (5) → the η switch → law (6)/(7) or (8)/(9) → inverse input map → robot
/// input. What differs between robots is a Spec (KinematicControllerSpec, DynamicControllerSpec,
/// TrackedKinematicControllerSpec); a new controller is a new Spec, not a new copy of this.
#pragma once

#include <utility>

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/transforms.hpp"

namespace unicycle_control {

/// @brief The parts of a switched controller's parameters that the switch reads: gains of both
/// laws, η̄ and the hysteresis. Each controller's Params has these fields (the tracked one in
/// its `controller` member).
template <typename InvariantGains, typename SingularityGains, typename Scalar>
struct SwitchedGains {
  InvariantGains invariant;                 ///< the invariant-manifold law's gains
  SingularityGains singularity;             ///< the singularity law's gains
  Scalar eta_bar = Scalar(kDefaultEtaBar);  ///< switching threshold η̄ [-], > 0
  /// Hysteresis h on the η switch [-], ≥ 0: once the invariant law acts, it is left only at
  /// |η| ≥ η̄ + h (used where the previous law is known: compute(state, previous) and
  /// ControlLoop). 0 (default) is the paper's memoryless switch.
  Scalar eta_hysteresis = Scalar(0);
};

/// @brief The paper's choice for each part of a Spec that the practical mode changes: the η rule
/// of Section III-A, θ as given, and no notion of holding still (a zero command). The paper's
/// Specs inherit these.
template <typename Scalar, typename State, typename Input, typename Params>
struct PaperSpecDefaults {
  /// @brief The memoryless rule on |η| with the given threshold (η̄, or η̄ + h).
  template <typename Coordinates>
  UNICYCLE_CONTROL_INLINE static Law select_law(const Coordinates& x, const Scalar& threshold,
                                                const Params& /*params*/) noexcept {
    return unicycle_control::select_law(x, threshold);
  }
  /// @brief Zero: the robot coasts if it is moving.
  static Input stop(const State& /*state*/, const Params& /*params*/) noexcept {
    return Input::Zero();
  }
  /// @brief θ as given.
  static Scalar start_heading(const State& state, const Params& /*params*/) noexcept {
    return state[state_index::kTheta];
  }
  /// @brief The state itself: a zero command does not bring a moving robot to rest anywhere.
  static State stopping_state(const State& state, const Params& /*params*/) noexcept {
    return state;
  }
};

/// @brief A switched controller of the paper's construction, for the robot described by @p Spec.
///
/// @p Spec provides the types `Scalar`, `State`, `Input`, `Params`, `Limits`, `Coordinates`
/// (IntegratorState or DoubleIntegratorState), `InvariantLaw`, `SingularityLaw`, and
/// - `static const auto& switched(const Params&)`: where the gains, η̄ and hysteresis are;
/// - `static Coordinates coordinates(const PowerForm&, const State&)`: eq. (3) (and ẋ1, ẋ2);
/// - `static Input input(const PowerForm&, const State&, const IntegratorInput&, const Params&)`:
///   the inverse input transform of (4) or (5), and whatever follows it (velocity tracking);
/// - `static Law select_law(const Coordinates&, const Scalar& threshold, const Params&)`: the
///   switch; `static Input stop(const State&, const Params&)`: the command that holds the robot
///   where it is (ControlLoop's stop_at_goal and safety stop); `static Scalar start_heading(const
///   State&, const Params&)`: the representation of θ a run starts from; `static State
///   stopping_state(const State&, const Params&)`: where stop() brings the robot to rest (the
///   state ControlLoop's goal latch judges). PaperSpecDefaults has the paper's.
/// Params are validated once, in the constructor, and stored once.
template <typename ControllerSpec>
class SwitchedController {
 public:
  using Spec = ControllerSpec;           ///< what this controller is for (see above)
  using Scalar = typename Spec::Scalar;  ///< float or double
  using State = typename Spec::State;    ///< the Spec's: a pose or the dynamic state
  using Input = typename Spec::Input;    ///< the Spec's: (v, ω) or (F, N)
  using Params = typename Spec::Params;  ///< the Spec's, validated once
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = typename Spec::Limits;
  /// @brief The integrator coordinates the laws act on.
  using Coordinates = typename Spec::Coordinates;

  /// @throws InvalidParameter naming the first invalid field of @p params.
  explicit SwitchedController(const Params& params = {}) : params_(detail::validated(params)) {}

  /// @brief The law the paper's memoryless η rule selects at @p state, and its command.
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state) const noexcept {
    return compute(state, heading_of(state));
  }

  /// @brief As compute(state), with sin θ and cos θ supplied by the caller (an integrator that
  /// shares them with the model).
  /// @param state the robot's state in the goal's frame
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(
      const State& state, const HeadingTrig<Scalar>& heading) const noexcept {
    return compute_at(state, heading, switched().eta_bar);
  }

  /// @brief As compute(state), with the hysteresis of the parameters: leaving the invariant law
  /// takes |η| ≥ η̄ + eta_hysteresis.
  /// @param state the robot's state in the goal's frame
  /// @param previous the law active before this call
  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute(const State& state,
                                                       Law previous) const noexcept {
    const auto& s = switched();
    return compute_at(state, heading_of(state),
                      switch_threshold(s.eta_bar, s.eta_hysteresis, previous));
  }

  /// @brief The command of the given @p law at @p state (for holding a law over a step).
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law) const noexcept {
    return command(state, law, heading_of(state));
  }

  /// @brief As command(state, law), with sin θ and cos θ supplied by the caller.
  /// @param state the robot's state in the goal's frame
  /// @param law the law to evaluate
  /// @param heading θ = state's θ with its sine and cosine
  UNICYCLE_CONTROL_INLINE Input command(const State& state, Law law,
                                        const HeadingTrig<Scalar>& heading) const noexcept {
    const PowerForm<Scalar> z = to_power_form(state, heading);
    return Spec::input(z, state, evaluate(law, Spec::coordinates(z, state)), params_);
  }

  /// @brief The law the memoryless η rule selects at @p state.
  Law select_law(const State& state) const noexcept {
    return Spec::select_law(Spec::coordinates(to_power_form(state), state), switched().eta_bar,
                            params_);
  }

  /// @brief The law compute(state, previous) selects: leaving the invariant law takes
  /// |η| ≥ η̄ + eta_hysteresis.
  /// @param state the robot's state in the goal's frame
  /// @param previous the law active before this call
  Law select_law(const State& state, Law previous) const noexcept {
    const auto& s = switched();
    return Spec::select_law(Spec::coordinates(to_power_form(state), state),
                            switch_threshold(s.eta_bar, s.eta_hysteresis, previous), params_);
  }

  /// @brief The command that holds the robot where it is: zero, or braking where the spec
  /// tracks velocities.
  Input stop(const State& state) const noexcept { return Spec::stop(state, params_); }

  /// @brief Where stop() brings the robot to rest from @p state: @p state itself for a
  /// kinematic robot or a zero command; the braking distance and turn added along the motion
  /// where stop() brakes. ControlLoop latches the goal on it, so a stop ends within tolerance.
  State stopping_state(const State& state) const noexcept {
    return Spec::stopping_state(state, params_);
  }

  /// @brief The heading θ + 2πk (k ∈ {−1, 0, 1}) a run from @p state should start from:
  /// θ itself for the paper's controllers; the one with the smallest |η| in the practical mode
  /// (ControlLoop asks once, when it starts).
  Scalar start_heading(const State& state) const noexcept {
    return Spec::start_heading(state, params_);
  }

  /// @brief The switched command compute(state).input.
  Input operator()(const State& state) const noexcept { return compute(state).input; }

  /// @brief The parameters, as validated by the constructor.
  const Params& params() const noexcept { return params_; }

 protected:
  /// @brief The converging law: (6), (8), or (6) with a noise floor.
  using InvariantLaw = typename Spec::InvariantLaw;
  /// @brief The law on D_η̄: (7), (9), or the escape law.
  using SingularityLaw = typename Spec::SingularityLaw;

  /// @brief compute()'s pipeline with @p map(z, state, u) in place of Spec::input: for a
  /// controller that exposes what its input map starts from (the practical dynamic one's
  /// (v_ref, ω_ref)).
  /// @param state the robot's state in the goal's frame
  /// @param previous the law active before this call, or none (the memoryless rule)
  /// @param map the output for the power form, the state and the laws' (u1, u2)
  template <typename Map>
  UNICYCLE_CONTROL_INLINE auto compute_mapped(const State& state, const Law* previous,
                                              const Map& map) const noexcept
      -> ControlOutput<decltype(map(std::declval<const PowerForm<Scalar>&>(), state,
                                    std::declval<const typename InvariantLaw::Input&>()))> {
    const auto& s = switched();
    const Scalar threshold =
        previous ? switch_threshold(s.eta_bar, s.eta_hysteresis, *previous) : s.eta_bar;
    const PowerForm<Scalar> z = to_power_form(state, heading_of(state));
    const Coordinates x = Spec::coordinates(z, state);
    const Law law = Spec::select_law(x, threshold, params_);
    return {map(z, state, evaluate(law, x)), law};
  }

 private:
  UNICYCLE_CONTROL_INLINE static HeadingTrig<Scalar> heading_of(const State& state) {
    return HeadingTrig<Scalar>::of(state[state_index::kTheta]);
  }

  UNICYCLE_CONTROL_INLINE const auto& switched() const noexcept { return Spec::switched(params_); }

  UNICYCLE_CONTROL_INLINE typename InvariantLaw::Input evaluate(
      Law law, const Coordinates& x) const noexcept {
    return switched_input<InvariantLaw, SingularityLaw>(law, switched().invariant,
                                                        switched().singularity, x);
  }

  UNICYCLE_CONTROL_INLINE ControlOutput<Input> compute_at(const State& state,
                                                          const HeadingTrig<Scalar>& heading,
                                                          const Scalar& threshold) const noexcept {
    const PowerForm<Scalar> z = to_power_form(state, heading);
    const Coordinates x = Spec::coordinates(z, state);
    const Law law = Spec::select_law(x, threshold, params_);
    return {Spec::input(z, state, evaluate(law, x), params_), law};
  }

  Params params_;
};

}  // namespace unicycle_control
