// A force-driven plant stepped by something other than the library's RK4 (a physics engine):
// what `compare --plant` runs the force-driven controllers on instead of the dynamic unicycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/state.hpp"

namespace studies {

namespace uc = unicycle_control;

/// One run's plant: reset to a start at rest, read, step under a held wrench.
class ExternalPlant {
 public:
  virtual ~ExternalPlant() = default;
  /// At rest at @p start (x, y, theta).
  virtual void reset(const uc::Posed& start) = 0;
  /// (x, y, theta, v, omega): the pose (theta continuous, not wrapped) and the body-frame speeds.
  virtual uc::DynamicStated state() const = 0;
  /// Applies @p command for @p duration [s]; returns the wrench the plant's actuators gave (after
  /// their own limits).
  virtual uc::Wrenchd step(const uc::Wrenchd& command, double duration) = 0;
  /// Over the run so far: the largest wheel slip speed [m/s] (0 if not modelled)...
  virtual double max_slip() const { return 0; }
  /// ... and the share of steps in which an actuator limited its command [0, 1].
  virtual double saturated_share() const { return 0; }
};

/// Makes the plant of each run (each thread its own).
class PlantFactory {
 public:
  virtual ~PlantFactory() = default;
  virtual std::unique_ptr<ExternalPlant> make() const = 0;
  virtual std::string name() const = 0;
};

/// run_sampled() on @p plant (reset to @p start before): the same sampling, hooks and records,
/// the plant stepped over each control period under the held (actuated) command. Returns the
/// plant's final state.
template <typename Loop, typename Measure, typename Actuate, typename Observe>
uc::DynamicStated run_external(ExternalPlant& plant, Loop& loop, const uc::Posed& start,
                               const uc::SampledSimulationOptionsd& options, Measure&& measure,
                               Actuate&& actuate, Observe&& observe) {
  using Input = typename Loop::Input;
  plant.reset(start);
  const long updates = std::lround(options.duration / options.control_period);
  for (long k = 0; k < updates; ++k) {
    const double t = static_cast<double>(k) * options.control_period;
    const uc::DynamicStated state = plant.state();
    const auto out = loop.update(t, measure(t, state));
    const Input applied = actuate(t, state, out.command);
    const Input given = plant.step(applied, options.control_period);
    observe(
        uc::Record<uc::DynamicStated, Input>{t, state, out.command, given, out.law, out.status});
  }
  return plant.state();
}

}  // namespace studies
