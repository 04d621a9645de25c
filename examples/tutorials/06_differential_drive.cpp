// Tutorial 6: a differential-drive base, its wheels in the loop.
//
// A differential drive turns (F, N) into two wheel torques (and (v, omega) into two wheel
// speeds), each bounded. The per-wheel bound is a diamond in the (F, N) plane, not the box
// |F| <= F_max, |N| <= N_max the tuner takes: tuning to the largest box inside the diamond means
// the wheels never saturate, so the practical mode's bounds on the path still hold. The
// simulation's actuator hook applies what the wheels can deliver and counts when they cannot.
//
// Mirrored in Python by 06_differential_drive.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  uc::DifferentialDriveParamsd wheels;
  wheels.wheel_radius = 0.1;      // r [m]
  wheels.track_width = 0.5;       // b [m]
  wheels.max_wheel_torque = 2.0;  // per wheel [N m]
  const uc::DifferentialDrived drive(wheels);

  // Both wheels at +-max: F = 2 tau / r, N = b tau / r. The box inside the diamond has half of
  // each.
  uc::DynamicRobotd robot;  // Table 1's m = 10 kg, I = 15 kg m^2
  robot.max_force = 0.5 * 2.0 * wheels.max_wheel_torque / wheels.wheel_radius;  // 20 N
  robot.max_torque =
      0.5 * wheels.track_width * wheels.max_wheel_torque / wheels.wheel_radius;  // 5 N m
  robot.control_period = 0.02;
  uc::ControlLoop<uc::PracticalDynamicControllerd> loop(uc::tune_practical(robot),
                                                        uc::practical_loop_params<double>());
  loop.set_goal(uc::Posed(1.0, 0.5, 0.0));

  long saturated = 0;
  double max_tau = 0.0;
  const auto actuate = [&](double, const uc::DynamicStated&, const uc::Wrenchd& command) {
    const uc::Wrenchd applied = drive.achievable_wrench(command);
    if ((applied - command).norm() > 1e-12) ++saturated;
    max_tau = std::fmax(max_tau, drive.wheel_torques(applied).cwiseAbs().maxCoeff());
    return applied;
  };
  const auto perfect = [](double, const uc::DynamicStated& s) { return s; };
  const uc::DynamicStated start(0.0, 0.0, 0.0, 0.0, 0.0);
  const auto records =
      uc::simulate_sampled(uc::DynamicModeld{}, loop, start, {0.02, 1e-3, 60.0}, perfect, actuate);

  double reached = -1.0;
  for (const auto& r : records) {
    if (r.status == uc::LoopStatus::kGoalReached) {
      reached = r.t;
      break;
    }
  }
  std::printf(
      "reached (1, 0.5, 0) at t = %.2f s; wheels saturated in %ld of %zu updates; "
      "largest wheel torque %.4f N m\n",
      reached, saturated, records.size(), max_tau);
  const bool ok = reached >= 0 && saturated == 0;
  std::printf("%s\n", ok ? "reached, the wheels never saturated" : "NOT as expected");
  return ok ? 0 : 1;
}
