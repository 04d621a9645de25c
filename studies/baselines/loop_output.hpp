// What every comparison loop returns per update, the shape run_sampled() reads (as
// ControlLoop::Output has it): the command, the law and the status.
#pragma once

#include "unicycle_control/record.hpp"
#include "unicycle_control/state.hpp"

namespace baselines {

/// One update of a baseline loop. Baselines are not switched controllers: law is kInvariant.
template <typename Input>
struct LoopOutput {
  Input command;
  unicycle_control::Law law;
  unicycle_control::LoopStatus status;
};

}  // namespace baselines
