/// @file
/// @brief What a robot-level controller returns: the command and the law that produced it.
#pragma once

#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief A command for the robot and the law that produced it.
template <typename Input>
struct ControlOutput {
  Input input;  ///< (v, ω) or (F, N)
  Law law;      ///< the active law
};

}  // namespace unicycle_control
