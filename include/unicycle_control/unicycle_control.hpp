/// @file
/// @brief Umbrella header: everything of unicycle_control.
#pragma once

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/error.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/sufficient_conditions.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/table1.hpp"
#include "unicycle_control/transforms.hpp"
#include "unicycle_control/velocity_tracking.hpp"
#include "unicycle_control/version.hpp"
#include "unicycle_control/wrench_limits.hpp"
