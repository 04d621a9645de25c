// One `compare` run: a control loop on the robot from a start, sampled at the robot's rate with
// the scenario's noise and delay, the robot's limits applied to every command, its outcome
// recorded. The loop's state type picks the model: a pose for the velocity-driven robot, the
// dynamic state for the force-driven one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "core/hooks.hpp"
#include "core/outcome.hpp"
#include "core/plant.hpp"
#include "core/robot.hpp"
#include "core/starts.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/sampled_simulation.hpp"

namespace studies {

constexpr double kPhysicsDt = 1e-3;  // RK4 step of the plant [s] (at most the control period)

/// What is the same for every controller of a study: the seed, the length of a run, the noise
/// and the delay.
struct Scenario {
  unsigned long seed = 1;
  double duration = 60;        // [s]; with auto_duration, the least
  bool auto_duration = true;   // per start: max(duration, 3 t_bound + 20 s)
  double noise_xy = 0;         // sigma of measured x and y [m]
  double noise_theta_deg = 0;  // sigma of measured theta [deg]
  long delay = 0;              // commands applied this many control periods late
  // The force-driven robot's plant: null for the dynamic unicycle (RK4), else a physics engine's.
  const PlantFactory* plant = nullptr;
};

/// (t, x, y, theta) of a run at 10 Hz, for --paths.
using Path = std::vector<std::array<double, 4>>;

/// The generator of run @p index's measurement noise: its own stream, so that the starts do not
/// depend on whether a scenario has noise.
inline std::mt19937_64 noise_generator(unsigned long seed, long index) {
  std::seed_seq seq{seed, static_cast<unsigned long>(index), 7UL};
  return std::mt19937_64(seq);
}

/// Runs @p loop (its goal set to the origin) on @p robot from @p start, at rest.
/// @param path if not null, gets the run's path at 10 Hz
template <typename Loop>
Outcome run_start(const Scenario& scenario, const Robot& robot, Loop& loop,
                  const unicycle_control::Posed& start, long index, Path* path = nullptr) {
  namespace uc = unicycle_control;
  using State = typename Loop::State;
  using Input = typename Loop::Input;
  constexpr bool kForce = std::is_same_v<State, uc::DynamicStated>;
  State initial = State::Zero();
  initial.template head<3>() = start;
  uc::SampledSimulationOptionsd options;
  options.control_period = 1.0 / robot.rate;
  options.physics_dt = std::min(kPhysicsDt, options.control_period);
  options.duration = scenario.auto_duration
                         ? std::max(scenario.duration, 3 * time_bound(robot, start) + 20)
                         : scenario.duration;
  std::mt19937_64 gen = noise_generator(scenario.seed, index);
  PoseNoise measure(gen, scenario.noise_xy, scenario.noise_theta_deg * kPi / 180);
  Delay<Input> delay(scenario.delay);
  OutcomeRecorder recorder(start, options.duration, robot.limit_a, robot.limit_b);
  uc::VelocityLimitsd speeds;  // a velocity-driven robot's limits keep the command's direction
  speeds.max_speed = robot.limit_a;
  speeds.max_turn_rate = robot.limit_b;
  speeds.mode = uc::LimitMode::kPreserveDirection;
  uc::WrenchLimitsd wrenches;  // a force-driven robot's are clamped per channel
  wrenches.max_force = robot.limit_a;
  wrenches.max_torque = robot.limit_b;
  wrenches.mode = uc::LimitMode::kClamp;
  const auto limit = [&](const Input& c) {
    if constexpr (kForce) {
      return uc::limit(c, wrenches);
    } else {
      return uc::limit(c, speeds);
    }
  };
  const auto actuate = [&](double, const State&, const Input& command) {
    recorder.command(command);
    return delay(limit(command));
  };
  const long every = std::max(1L, std::lround(robot.rate / 10));
  const auto observe = [&](const auto& record) {
    if (path != nullptr && std::lround(record.t * robot.rate) % every == 0) {
      path->push_back({record.t, record.state[0], record.state[1], record.state[2]});
    }
    recorder.observe(record);
  };
  State end;
  if constexpr (kForce) {
    if (scenario.plant != nullptr) {
      const std::unique_ptr<ExternalPlant> external = scenario.plant->make();
      const State last = run_external(*external, loop, start, options, measure, actuate, observe);
      Outcome outcome = recorder.finish(last);
      outcome.wheel_slip = external->max_slip();
      outcome.saturated = external->saturated_share();
      return outcome;
    }
    uc::DynamicModelParamsd plant;
    plant.mass = robot.mass;
    plant.inertia = robot.inertia;
    const uc::DynamicModeld model(plant);
    end = uc::run_sampled(model, loop, initial, options, measure, actuate, observe);
  } else {
    end = uc::run_sampled(uc::KinematicModeld{}, loop, initial, options, measure, actuate, observe);
  }
  return recorder.finish(end);
}

}  // namespace studies
