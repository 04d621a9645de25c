// A force-driven plant stepped by something other than the library's RK4 (a physics engine):
// what `compare --plant` runs the force-driven controllers on instead of the dynamic unicycle.
#pragma once

#include <memory>
#include <string>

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

}  // namespace studies
