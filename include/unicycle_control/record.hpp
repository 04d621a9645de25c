/// @file
/// @brief What a closed-loop run records at each instant, simulated (simulation.hpp) or sampled
/// (sampled_simulation.hpp): one type for both.
#pragma once

#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief What a ControlLoop::update() did.
enum class LoopStatus {
  kRunning,             ///< a law's command is out
  kGoalReached,         ///< within tolerance now (or stopped there, with stop_at_goal)
  kInvalidMeasurement,  ///< the measurement or time was not finite: command zero
  kSafetyStop,          ///< the safety guard tripped: the controller's stop() until reset()
};

/// @brief The most samples a recorded run (simulate(), simulate_sampled()) holds: 1e8, about
/// 10 GB of dynamic-model records. Longer runs are refused; run_sampled() records nothing.
inline constexpr double kMaxRecordedSamples = 1e8;

/// @brief One instant of a closed-loop run.
template <typename State, typename Input>
struct Record {
  typename State::Scalar t;  ///< time [s]
  State state;               ///< the true (unmeasured) state at t
  Input command;             ///< the controller's command at t, held until the next record
  Input applied;             ///< what reached the model: command after the actuator hook
  Law law;                   ///< the law that produced the command
  LoopStatus status;         ///< the control loop's status (kRunning in simulate())
};

}  // namespace unicycle_control
