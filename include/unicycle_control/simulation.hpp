/// @file
/// @brief Closed-loop simulation: a robot-level controller on a model, stepped by RK4, with the
/// trajectory (time, state, input, active law) recorded.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>
#include "unicycle_control/detail/inline.hpp"

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/closed_loop_rhs.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/record.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Step size and length of a simulated run.
template <typename Scalar>
struct SimulationOptions {
  Scalar dt = Scalar(1e-3);      ///< integration step [s], > 0
  Scalar duration = Scalar(20);  ///< simulated time [s], > 0

  /// @throws InvalidParameter if dt or duration is non-finite or not positive.
  void validate() const {
    detail::require_positive("SimulationOptions::dt", dt);
    detail::require_positive("SimulationOptions::duration", duration);
  }
};

/// @brief A recorded closed-loop run.
template <typename State, typename Input>
struct Trajectory {
  using Scalar = typename State::Scalar;      ///< float or double
  std::vector<Record<State, Input>> samples;  ///< in time order, samples.front().t = 0

  /// @brief The number of changes of the active law over the run.
  int switch_count() const noexcept {
    int count = 0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      count += samples[i].law != samples[i - 1].law ? 1 : 0;
    }
    return count;
  }

  /// @brief The times [s] of the samples at which a new law became active.
  std::vector<Scalar> switch_times() const {
    std::vector<Scalar> times;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      if (samples[i].law != samples[i - 1].law) times.push_back(samples[i].t);
    }
    return times;
  }
};

/// @brief The result of one closed-loop step.
template <typename State, typename Input>
struct StepResult {
  State next;                   ///< state at t + dt
  ControlOutput<Input> output;  ///< law selected at t and its command at t
};

/// @brief One closed-loop RK4 step: the η rule picks the law at the step's start, and that law
/// (evaluated continuously at each RK4 stage) is held for the step.
///
/// Holding the discrete mode over a step keeps the right-hand side smooth within it, so the
/// step stays fourth-order away from switches. Where the model and the controller also take a
/// HeadingTrig (the library's do), sin θ and cos θ are computed once per step and carried to the
/// other three stages by HeadingTrig::near(). Allocates nothing.
/// @param model provides `derivative(state, input)`
/// @param controller provides `compute(state)` and `command(state, law)`
/// @param state the state at @p t
/// @param t the time [s]
/// @param dt the step [s]
template <typename Model, typename Controller>
UNICYCLE_CONTROL_INLINE StepResult<typename Model::State, typename Model::Input> closed_loop_step(
    const Model& model, const Controller& controller, const typename Model::State& state,
    const typename Model::State::Scalar& t, const typename Model::State::Scalar& dt) {
  using State = typename Model::State;
  static_assert(std::is_same_v<State, typename Controller::State>,
                "closed_loop_step: the controller must act on the model's state type");
  static_assert(std::is_same_v<typename Model::Input, typename Controller::Input>,
                "closed_loop_step: the controller must command the model's input type");
  if constexpr (detail::SharesHeading<Model, Controller>::value) {
    const auto first = HeadingTrig<typename State::Scalar>::of(state[state_index::kTheta]);
    const ControlOutput<typename Model::Input> output = controller.compute(state, first);
    const detail::HeldLawSharedHeadingRhs<Model, Controller> rhs{model, controller, output.law,
                                                                 first};
    const State k1 = model.derivative(state, output.input, first);
    return {rk4_step(rhs, t, state, dt, k1), output};
  } else {
    const ControlOutput<typename Model::Input> output = controller.compute(state);
    const detail::HeldLawRhs<Model, Controller> rhs{model, controller, output.law};
    const State k1 = model.derivative(state, output.input);
    return {rk4_step(rhs, t, state, dt, k1), output};
  }
}

namespace detail {

// The loop of run_continuous() and simulate(): @p steps closed-loop RK4 steps, each sample to
// @p observe, the last one (at steps dt) too.
template <typename Model, typename Controller, typename Observe>
typename Model::State run_continuous_steps(
    const Model& model, const Controller& controller, const typename Model::State& initial,
    const SimulationOptions<typename Model::State::Scalar>& options, long steps,
    Observe&& observe) {
  using State = typename Model::State;
  using Input = typename Model::Input;
  using Scalar = typename State::Scalar;
  State state = initial;
  for (long k = 0; k < steps; ++k) {
    const Scalar t = Scalar(k) * options.dt;  // no accumulated rounding in t
    const auto step = closed_loop_step(model, controller, state, t, options.dt);
    observe(Record<State, Input>{t, state, step.output.input, step.output.input, step.output.law,
                                 LoopStatus::kRunning});
    state = step.next;
  }
  const ControlOutput<Input> last = controller.compute(state);
  observe(Record<State, Input>{Scalar(steps) * options.dt, state, last.input, last.input, last.law,
                               LoopStatus::kRunning});
  return state;
}

}  // namespace detail

/// @brief Runs @p controller on @p model from @p initial for options.duration seconds and hands
/// each sample to @p observe instead of keeping it (as odeint's integrate_const takes an
/// observer): memory is constant whatever the duration.
/// @param model provides `derivative(state, input)`
/// @param controller provides `compute(state)` and `command(state, law)`
/// @param initial the state at t = 0
/// @param options step and duration
/// @param observe callable `observe(const Record<State, Input>&)`, at t = 0, dt, ..., n dt with
/// n = round(duration / dt)
/// @return the state at n dt
/// @throws InvalidParameter if @p options is invalid or n exceeds 9e15 (where a double still
/// counts exactly).
template <typename Model, typename Controller, typename Observe>
typename Model::State run_continuous(
    const Model& model, const Controller& controller, const typename Model::State& initial,
    const SimulationOptions<typename Model::State::Scalar>& options, Observe&& observe) {
  options.validate();
  return detail::run_continuous_steps(
      model, controller, initial, options,
      detail::checked_step_count("SimulationOptions::dt", options.dt, options.duration, 9e15),
      observe);
}

/// @brief Simulates @p controller on @p model from @p initial for options.duration seconds.
/// @return samples at t = 0, dt, ..., n dt with n = round(duration / dt)
/// @throws InvalidParameter if @p options is invalid, or n + 1 exceeds kMaxRecordedSamples.
template <typename Model, typename Controller>
Trajectory<typename Model::State, typename Model::Input> simulate(
    const Model& model, const Controller& controller, const typename Model::State& initial,
    const SimulationOptions<typename Model::State::Scalar>& options) {
  using State = typename Model::State;
  using Input = typename Model::Input;
  options.validate();
  const long steps = detail::checked_step_count("SimulationOptions::dt", options.dt,
                                                options.duration, kMaxRecordedSamples - 1);
  Trajectory<State, Input> trajectory;
  trajectory.samples.reserve(static_cast<std::size_t>(steps) + 1);
  detail::run_continuous_steps(
      model, controller, initial, options, steps,
      [&](const Record<State, Input>& record) { trajectory.samples.push_back(record); });
  return trajectory;
}

UNICYCLE_CONTROL_SCALAR_ALIASES(SimulationOptions);

}  // namespace unicycle_control
