/// @file
/// @brief Sampled-data closed loop: a ControlLoop updated every control period, its command held
/// (zero-order hold) while RK4 integrates the continuous model at a finer physics step.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/detail/validation.hpp"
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
      throw InvalidParameter(
          "SampledSimulationOptions::physics_dt", detail::format_value(physics_dt),
          "must not exceed control_period = " + detail::format_value(control_period));
    }
  }
};

/// @brief One control update: the true state, the held command, the law and the loop status.
template <typename State, typename Input>
struct SampledRecord {
  typename State::Scalar t;  ///< time of the update [s]
  State state;               ///< true (unmeasured) state at t
  Input command;             ///< command held over [t, t + control_period)
  Law law;
  LoopStatus status;
};

/// @brief Runs @p loop on @p model from @p initial: every control period the loop sees
/// measure(t, state), and its command is held while the physics step integrates the model
/// (control_period is split into round(control_period / physics_dt) equal RK4 steps).
/// @param measure callable `measure(t, state)` returning the measured state (noise, bias...)
/// @return one record per control update
/// @throws InvalidParameter if @p options is invalid.
template <typename Model, typename Loop, typename Measure>
std::vector<SampledRecord<typename Model::State, typename Model::Input>> simulate_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options, Measure&& measure) {
  using std::round;
  using State = typename Model::State;
  using Scalar = typename State::Scalar;
  static_assert(std::is_same_v<State, typename Loop::State>,
                "simulate_sampled: the loop must act on the model's state type");
  options.validate();
  const auto updates = static_cast<long>(round(options.duration / options.control_period));
  const auto substeps =
      std::max(1L, static_cast<long>(round(options.control_period / options.physics_dt)));
  const Scalar h = options.control_period / Scalar(substeps);
  std::vector<SampledRecord<State, typename Model::Input>> records;
  records.reserve(static_cast<std::size_t>(updates));
  State state = initial;
  for (long k = 0; k < updates; ++k) {
    const Scalar t = Scalar(k) * options.control_period;
    const auto out = loop.update(t, measure(t, state));
    records.push_back({t, state, out.command, out.law, out.status});
    const auto rhs = [&](const Scalar& /*t*/, const State& s) {
      return model.derivative(s, out.command);
    };
    for (long j = 0; j < substeps; ++j) state = rk4_step(rhs, t + Scalar(j) * h, state, h);
  }
  return records;
}

/// @brief simulate_sampled() with perfect measurement.
template <typename Model, typename Loop>
std::vector<SampledRecord<typename Model::State, typename Model::Input>> simulate_sampled(
    const Model& model, Loop& loop, const typename Model::State& initial,
    const SampledSimulationOptions<typename Model::State::Scalar>& options) {
  return simulate_sampled(model, loop, initial, options,
                          [](const auto& /*t*/, const auto& state) { return state; });
}

UNICYCLE_CONTROL_SCALAR_ALIASES(SampledSimulationOptions);

}  // namespace unicycle_control
