// Tutorial 5: the practical mode on a slow, sampled robot.
//
// The paper's laws stabilise a continuous-time model with unbounded inputs. A real base has
// |v| and |omega| bounds and a control period, and clamping the paper's command changes its
// path. The practical mode keeps the construction (coordinates (3), the eta switch, law (6) as
// the converging phase) with a bounded escape from the singular region, a noise floor, and
// commands scaled into the limits along their direction. tune_practical() derives its gains
// from the robot's bounds and period (docs/derivations.md, section 10).
//
// Mirrored in Python by 05_practical_mode.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  uc::KinematicRobotd robot;
  robot.max_speed = 0.5;        // |v| [m/s]
  robot.max_turn_rate = 1.0;    // |omega| [rad/s]
  robot.control_period = 0.05;  // 20 Hz
  uc::ControlLoop<uc::PracticalKinematicControllerd> loop(uc::tune_practical(robot),
                                                          uc::practical_loop_params<double>());
  loop.set_goal(uc::Posed::Zero());

  // Beside the goal by 5 cm (a parking offset), behind it facing away, and far off at an angle.
  const uc::Posed starts[] = {{0.0, 0.05, 0.0}, {-3.0, 1.0, 3.1}, {6.0, -4.0, 1.0}};
  bool all = true;
  for (const uc::Posed& start : starts) {
    loop.reset();  // a new run: forget the last one's law, latch and log (the goal stays)
    const auto records =
        uc::simulate_sampled(uc::KinematicModeld{}, loop, start, {0.05, 1e-3, 60.0});
    double reached = -1.0, max_v = 0.0, max_w = 0.0, farthest = 0.0;
    for (const auto& r : records) {
      if (reached < 0 && r.status == uc::LoopStatus::kGoalReached) reached = r.t;
      max_v = std::fmax(max_v, std::fabs(r.command[0]));
      max_w = std::fmax(max_w, std::fabs(r.command[1]));
      farthest = std::fmax(farthest, std::hypot(r.state[0], r.state[1]));
    }
    std::printf(
        "from (%5.2f, %5.2f, %4.1f): reached at t = %6.2f s, |v| <= %.4f, |omega| <= %.4f, "
        "farthest %.4f m, switches %ld\n",
        start[0], start[1], start[2], reached, max_v, max_w, farthest, loop.switch_count());
    all = all && reached >= 0 && max_v <= robot.max_speed && max_w <= robot.max_turn_rate;
  }
  std::printf("%s\n", all ? "every start reached within the limits" : "NOT every start reached");
  return all ? 0 : 1;
}
