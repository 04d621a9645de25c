/// @file
/// @brief Sampled-data closed loop: a ControlLoop updated every control period, its command held
/// (zero-order hold) while RK4 integrates the continuous model at a finer physics step.
///
/// Two hooks put the robot's imperfections between the loop and the model, so a study never
/// rewrites the loop: `measure(t, state)` is what the loop sees (noise, bias, a stale pose) and
/// `actuate(t, state, command)` is what the model gets (saturation, wheel limits, a delay; it may
/// keep state of its own, a mutable lambda for instance). run_sampled() hands each update's
/// Record to an observer and keeps nothing; simulate_sampled() records them all.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/record.hpp"
#include "unicycle_control/rk4.hpp"

namespace unicycle_control {

/// @brief Rates of a sampled-data run.
template <typename Scalar>
struct SampledSimulationOptions {
  Scalar control_period = Scalar(0.01);  ///< controller update period [s], > 0
  Scalar physics_dt = Scalar(1e-3);      ///< RK4 step of the model [s], > 0, ≤ control_period
  Scalar duration = Scalar(30);          ///< simulated time [s], > 0

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("SampledSimulationOptions::control_period", control_period);
    detail::require_positive("SampledSimulationOptions::physics_dt", physics_dt);
    detail::require_positive("SampledSimulationOptions::duration", duration);
    if (physics_dt > control_period) {
      detail::reject(
          "SampledSimulationOptions::physics_dt", detail::format_value(physics_dt).c_str(),
          detail::Text("must not exceed control_period = ").value(control_period).c_str());
    }
  }
};

namespace detail {

struct PerfectMeasurement {
  template <typename Scalar, typename State>
  const State& operator()(const Scalar& /*t*/, const State& state) const noexcept {
    return state;
  }
};

struct IdealActuator {
  template <typename Scalar, typename State, typename Input>
  const Input& operator()(const Scalar& /*t*/, const State& /*state*/,
                          const Input& command) const noexcept {
    return command;
  }
};

}  // namespace detail

/// @brief Runs @p loop on @p model from @p initial for options.duration: at every control period
/// t the loop sees measure(t, state), the model gets actuate(t, state, command) held over the
/// period (round(control_period / physics_dt) equal RK4 steps), and observe(record) sees the
/// update's Record. Memory is constant whatever the duration.
/// @param model provides `derivative(state, input)`
/// @param loop a ControlLoop (or anything with its update())
/// @param initial the state at t = 0
/// @param options control period, physics step, duration
/// @param measure callable `measure(t, state)` returning the measured state
/// @param actuate callable `actuate(t, state, command)` returning the input the model gets
/// @param observe callable `observe(const Record<State, Input>&)`, once per update
/// @return the state at the end of the run
/// @throws InvalidParameter if @p options is invalid.
template <typename Model, typename Loop, typename Measure, typename Actuate, typename Observe>
typename Model::State run_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options, Measure&& measure,
    Actuate&& actuate, Observe&& observe) {
  using State = typename Model::State;
  using Input = typename Model::Input;
  using Scalar = typename State::Scalar;
  static_assert(std::is_same_v<State, typename Loop::State>,
                "run_sampled: the loop must act on the model's state type");
  static_assert(std::is_same_v<Input, typename Loop::Input>,
                "run_sampled: the loop must command the model's input type");
  options.validate();
  // Counts kept where a double still counts exactly (2^53); the record, if any, is bounded apart.
  const long updates = detail::checked_step_count("SampledSimulationOptions::control_period",
                                                  options.control_period, options.duration, 9e15);
  const long substeps =
      std::max(1L, detail::checked_step_count("SampledSimulationOptions::physics_dt",
                                              options.physics_dt, options.control_period, 9e15));
  const Scalar h = options.control_period / Scalar(substeps);
  State state = initial;
  for (long k = 0; k < updates; ++k) {
    const Scalar t = Scalar(k) * options.control_period;
    const auto out = loop.update(t, measure(t, state));
    // A copy: the hook may return a reference to state of its own that the next call changes.
    // NOLINTNEXTLINE(performance-unnecessary-copy-initialization)
    const Input applied = actuate(t, state, out.command);
    observe(Record<State, Input>{t, state, out.command, applied, out.law, out.status});
    const auto rhs = [&](const Scalar& /*t*/, const State& s) {
      return model.derivative(s, applied);
    };
    for (long j = 0; j < substeps; ++j) state = rk4_step(rhs, t + Scalar(j) * h, state, h);
  }
  return state;
}

/// @brief run_sampled() with every update's Record kept.
/// @return one Record per control update
/// @throws InvalidParameter if @p options is invalid.
template <typename Model, typename Loop, typename Measure, typename Actuate>
std::vector<Record<typename Model::State, typename Model::Input>> simulate_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options, Measure&& measure,
    Actuate&& actuate) {
  options.validate();
  std::vector<Record<typename Model::State, typename Model::Input>> records;
  records.reserve(static_cast<std::size_t>(
      detail::checked_step_count("SampledSimulationOptions::control_period", options.control_period,
                                 options.duration, kMaxRecordedSamples)));
  run_sampled(model, loop, initial, options, std::forward<Measure>(measure),
              std::forward<Actuate>(actuate),
              [&records](const auto& record) { records.push_back(record); });
  return records;
}

/// @brief simulate_sampled() with an ideal actuator: the model gets the loop's command.
template <typename Model, typename Loop, typename Measure>
std::vector<Record<typename Model::State, typename Model::Input>> simulate_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options, Measure&& measure) {
  return simulate_sampled(model, loop, initial, options, std::forward<Measure>(measure),
                          detail::IdealActuator{});
}

/// @brief simulate_sampled() with perfect measurement and an ideal actuator.
template <typename Model, typename Loop>
std::vector<Record<typename Model::State, typename Model::Input>> simulate_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options) {
  return simulate_sampled(model, loop, initial, options, detail::PerfectMeasurement{},
                          detail::IdealActuator{});
}

UNICYCLE_CONTROL_SCALAR_ALIASES(SampledSimulationOptions);

}  // namespace unicycle_control
