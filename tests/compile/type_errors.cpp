// Passing one quantity where another of the same size is expected must not compile. Each case
// is built twice by check.py: with -DUC_OK (the right type: must compile) and without (the
// wrong one: must fail with a type error), so a case cannot pass by being broken some other way.
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

#ifdef UC_OK
#define PICK(right, wrong) right
#else
#define PICK(right, wrong) wrong
#endif

int main() {
  const uc::DynamicStated state = uc::DynamicStated::Zero();
  const uc::Posed pose = uc::Posed::Zero();
  const uc::Velocityd velocity(1.0, 0.5);
  const uc::Wrenchd wrench(2.0, 1.0);
  const uc::DifferentialDrived drive;
#if UC_CASE == 1  // a double-integrator state to the robot's dynamic controller
  const uc::DynamicControllerd controller;
  return controller.compute(PICK(state, uc::to_double_integrator(state))).law ==
         uc::Law::kInvariant;
#elif UC_CASE == 2   // an integrator state to the kinematic controller
  const uc::KinematicControllerd controller;
  return controller(PICK(pose, uc::to_integrator(pose)))[0] > 0.0;
#elif UC_CASE == 3   // velocities to wrench limits
  return uc::limit(PICK(wrench, velocity), uc::WrenchLimitsd{})[0] > 0.0;
#elif UC_CASE == 4   // body velocity to a wheel-speed function
  return drive.velocity(PICK(drive.wheel_speeds(velocity), velocity))[0] > 0.0;
#elif UC_CASE == 5   // wheel speeds where wheel torques are expected
  return drive.wrench(PICK(drive.wheel_torques(wrench), drive.wheel_speeds(velocity)))[0] > 0.0;
#elif UC_CASE == 6   // a velocity command to the dynamic model
  return uc::DynamicModeld{}.derivative(state, PICK(wrench, velocity))[0] > 0.0;
#elif UC_CASE == 7   // a dynamic state to a kinematic control loop
  uc::ControlLoop<uc::KinematicControllerd> loop;
  return loop.update(0.0, PICK(pose, state)).command[0] > 0.0;
#elif UC_CASE == 8   // a robot velocity where the integrator input is expected
  const uc::IntegratorInputd u(0.1, 0.2);
  return uc::integrator_input_to_velocity(pose, PICK(u, velocity))[0] > 0.0;
#elif UC_CASE == 9   // power-form coordinates where integrator coordinates are expected
  const uc::PowerFormd z = uc::to_power_form(pose);
  return uc::pose_from_integrator(PICK(uc::to_integrator(pose), z))[0] > 0.0;
#elif UC_CASE == 10  // initialising one quantity from another
  const uc::Velocityd copy = PICK(velocity, wrench);
  return copy[0] > 0.0;
#elif UC_CASE == 11  // assigning one quantity to another
  uc::Wrenchd target = wrench;
  target = PICK(wrench * 2.0, velocity);
  return target[0] > 0.0;
#else
#error "UC_CASE must be 1..11"
#endif
}
