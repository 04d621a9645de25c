// The robots of the docking study (studies/dock.cpp, docs/docking.md), tuned as the study tunes
// them, for the tests of goal updates and docking: |v| <= 0.25 m/s and |w| <= 0.75 rad/s (the
// docking server's speeds) at 50 Hz; the dynamic one 20 kg, 0.8 kg m^2, |F| <= 20 N, |N| <= 4 N m.
// Both with the docking min_rate of 2 /s (docs/docking.md).
#pragma once

#include "unicycle_control/practical_tuning.hpp"

namespace docking_robots {

inline unicycle_control::PracticalKinematicParamsd kinematic_params() {
  unicycle_control::KinematicRobotd robot;
  robot.max_speed = 0.25;
  robot.max_turn_rate = 0.75;
  robot.control_period = 0.02;
  robot.min_rate = 2;
  return unicycle_control::tune_practical(robot);
}

inline unicycle_control::PracticalDynamicParamsd dynamic_params() {
  unicycle_control::DynamicRobotd robot;
  robot.model.mass = 20;
  robot.model.inertia = 0.8;
  robot.max_force = 20;
  robot.max_torque = 4;
  robot.max_speed = 0.25;
  robot.max_turn_rate = 0.75;
  robot.control_period = 0.02;
  robot.min_rate = 2;
  return unicycle_control::tune_practical(robot);
}

}  // namespace docking_robots
