// Tutorial 4: a control loop to any goal pose, as robot code runs it.
//
// On a robot the controller is called once per control period with the latest measurement, and
// its command is held until the next call. ControlLoop does the bookkeeping around the
// controller: it expresses the measurement in the goal's frame (the paper's goal is the origin),
// unwinds the heading so that crossing +-pi does not make x1 = theta jump by 2 pi, keeps the
// active law for the hysteresis, logs the switches and says when the goal is reached. update()
// never allocates or throws. Here the "robot" is the dynamic model integrated by RK4 at 1 ms.
//
// Mirrored in Python by 04_control_loop.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  constexpr double kPeriod = 0.01;   // control period [s], 100 Hz
  constexpr double kPhysics = 1e-3;  // the simulated robot's RK4 step [s]
  const uc::DynamicModeld robot;     // Table 1's m and I

  uc::ControlLoop<uc::DynamicControllerd> loop;  // the paper's dynamic controller, Table 1
  const uc::Posed goal(2.0, 1.0, 1.5707963267948966);
  loop.set_goal(goal);

  uc::DynamicStated state = uc::DynamicStated::Zero();  // at the origin, at rest
  double t = 0.0;
  for (int k = 0; k <= 6000 && !loop.goal_reached(); ++k) {
    t = k * kPeriod;
    const auto out = loop.update(t, state);  // measured = true state in this simulation
    if (k % 500 == 0) {
      std::printf("t = %5.1f s  distance %.6f m  law %s  (F, N) = (%.6f, %.6f)\n", t,
                  std::hypot(state[0] - goal[0], state[1] - goal[1]),
                  out.law == uc::Law::kInvariant ? "invariant  " : "singularity", out.command[0],
                  out.command[1]);
    }
    const auto rhs = [&](double, const uc::DynamicStated& s) {
      return robot.derivative(s, out.command);
    };
    for (int i = 0; i < 10; ++i) state = uc::rk4_step(rhs, t + i * kPhysics, state, kPhysics);
  }

  const bool reached = loop.goal_reached();
  std::printf("goal %s at t = %.2f s after %ld switches of law\n",
              reached ? "reached" : "NOT reached", t, loop.switch_count());
  std::printf("final (%.6f, %.6f, %.6f) v = %.6f omega = %.6f\n", state[0], state[1], state[2],
              state[3], state[4]);
  return reached ? 0 : 1;
}
