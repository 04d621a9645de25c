// Tutorial 7: sampled data as a robot has it: a noisy measurement and a late command.
//
// simulate_sampled() takes two hooks: measure(t, state) returns what the sensors report, and
// actuate(t, state, command) what reaches the motors. Here the pose is measured with 1 cm and
// 1 degree of Gaussian noise, and each command takes effect one control period late. The tuner
// sizes the practical mode's noise floor from the noise (KinematicRobot::position_noise) so the
// sampled loop about the goal stays mean-square stable (docs/derivations.md, section 10), and
// the goal latch decides on the mean of the last updates (section 11). The noise comes from
// std::mt19937 (NumPy's RandomState is the same generator) through Box-Muller, so the Python
// mirror sees the same numbers.
//
// Mirrored in Python by 07_noise_and_delay.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>
#include <random>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  constexpr double kPi = 3.141592653589793;
  std::mt19937 generator(2007);
  const auto gaussian = [&generator] {  // one N(0, 1) sample by Box-Muller
    const double u1 = (double(generator()) + 1.0) / 4294967296.0;  // (0, 1]
    const double u2 = double(generator()) / 4294967296.0;          // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  };
  const double sigma_position = 0.01, sigma_heading = kPi / 180.0;  // 1 cm, 1 degree
  const auto measure = [&](double, const uc::Posed& pose) {
    const double dx = sigma_position * gaussian(), dy = sigma_position * gaussian();
    return uc::Posed(pose[0] + dx, pose[1] + dy, pose[2] + sigma_heading * gaussian());
  };
  uc::Velocityd pending = uc::Velocityd::Zero();  // the command sent one period ago
  const auto actuate = [&pending](double, const uc::Posed&, const uc::Velocityd& command) {
    const uc::Velocityd applied = pending;
    pending = command;
    return applied;
  };

  uc::KinematicRobotd robot;  // |v| <= 1 m/s, |omega| <= 2 rad/s
  robot.control_period = 0.05;
  robot.position_noise = sigma_position;
  uc::ControlLoop<uc::PracticalKinematicControllerd> loop(uc::tune_practical(robot),
                                                          uc::practical_loop_params<double>());
  loop.set_goal(uc::Posed::Zero());
  const auto records = uc::simulate_sampled(uc::KinematicModeld{}, loop, uc::Posed(2.0, 1.0, 0.5),
                                            {0.05, 1e-3, 40.0}, measure, actuate);

  // Held: the true pose within 3 cm and 3 degrees over the last 10 s.
  double worst_distance = 0.0, worst_heading = 0.0;
  for (const auto& r : records) {
    if (r.t < 30.0) continue;
    worst_distance = std::fmax(worst_distance, std::hypot(r.state[0], r.state[1]));
    worst_heading = std::fmax(worst_heading, std::fabs(uc::wrap_angle(r.state[2])));
  }
  std::printf("over the last 10 s: within %.4f m and %.4f deg of the goal; switches %ld\n",
              worst_distance, worst_heading * 180.0 / kPi, loop.switch_count());
  const bool held = worst_distance < 0.03 && worst_heading < 3.0 * kPi / 180.0;
  std::printf("%s\n", held ? "held the goal" : "did NOT hold the goal");
  return held ? 0 : 1;
}
