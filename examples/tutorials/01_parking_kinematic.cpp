// Tutorial 1: the paper's kinematic controller parks a unicycle sideways.
//
// The kinematic unicycle (1a) is driven by its speed v and turn rate omega. Parallel parking
// from (0, 2, 0) to the origin is the paper's Section IV experiment and the hard case for any
// smooth feedback: the robot starts beside the goal, already at its heading. In the coordinates
// (3) of the nonholonomic integrator that start is x1 = x2 = 0, x3 != 0, the singular set, where
// eta = x3 / sqrt(x1^2 + x2^2) is infinite. The singularity law (7) moves the robot off it; once
// |eta| < eta_bar the invariant-manifold law (6) takes over and brings x to 0 (Fig. 6).
//
// Mirrored in Python by 01_parking_kinematic.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  const uc::KinematicControllerd controller;  // Table 1's gains, eta_bar = 3
  const uc::Posed start(0.0, 2.0, 0.0);       // (x [m], y [m], theta [rad])

  const uc::IntegratorStated x = uc::to_integrator(start);
  std::printf(
      "start x = (%.6f, %.6f, %.6f), eta = %f, first law: %s\n", x[0], x[1], x[2],
      uc::singularity_measure(x),
      controller.select_law(start) == uc::Law::kSingularity ? "singularity (7)" : "invariant (6)");

  // The closed loop (1a) with the controller, RK4 at 1 ms for 20 s, every step recorded.
  const auto run = uc::simulate(uc::KinematicModeld{}, controller, start, {1e-3, 20.0});

  std::printf("switches: %d\n", run.switch_count());
  for (const double t : run.switch_times()) std::printf("  to the other law at t = %.3f s\n", t);

  // Settling: the first time after which the robot stays within 2 cm of the goal.
  double settled = 0.0;
  for (const auto& s : run.samples) {
    if (std::hypot(s.state[0], s.state[1]) > 0.02) settled = s.t;
  }
  const uc::Posed& end = run.samples.back().state;
  std::printf("within 2 cm from t = %.3f s\n", settled);
  std::printf("at t = %.1f s: (%.6f, %.6f, %.6f)\n", run.samples.back().t, end[0], end[1], end[2]);

  const bool parked = end.norm() < 1e-3;
  std::printf("%s\n", parked ? "parked" : "NOT parked");
  return parked ? 0 : 1;
}
