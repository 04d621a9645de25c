// Shared by the practical mode's tests: the loop parameters the practical mode is run with.
#pragma once

#include "unicycle_control/control_loop.hpp"

namespace test_support {

/// The practical mode's loop: stop at the goal once 3 consecutive updates are within tolerance.
inline unicycle_control::ControlLoopParams<double> practical_loop_params() {
  unicycle_control::ControlLoopParams<double> p;
  p.stop_at_goal = true;
  p.settle_updates = 3;
  return p;
}

}  // namespace test_support
