// Tutorial 3: the coordinates the controllers work in, and back.
//
// Every controller of the paper acts on the nonholonomic integrator x = (x1, x2, x3) of (3): a
// pose goes to the power form z of (2), then to x. Its inputs (u1, u2) map to (v, omega) by (4),
// and on the dynamic robot to (F, N) by (5). The law is chosen by eta = x3 / sqrt(x1^2 + x2^2):
// the invariant-manifold law (6) where |eta| < eta_bar, the singularity law (7) elsewhere.
// Each map has an inverse; the round trips below are exact to rounding.
//
// Mirrored in Python by 03_coordinates.py; ctest runs both and compares their output.
#include <algorithm>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

int main() {
  const uc::Posed pose(1.0, -0.5, 0.3);  // (x [m], y [m], theta [rad])
  const uc::PowerFormd z = uc::to_power_form(pose);
  const uc::IntegratorStated x = uc::to_integrator(pose);
  std::printf("pose  (%.6f, %.6f, %.6f)\n", pose[0], pose[1], pose[2]);
  std::printf("z (2) (%.6f, %.6f, %.6f)\n", z[0], z[1], z[2]);
  std::printf("x (3) (%.6f, %.6f, %.6f), eta = %.6f\n", x[0], x[1], x[2],
              uc::singularity_measure(x));

  // The kinematic controller's law choice and command at this pose, in both coordinates.
  const uc::KinematicControllerd controller;  // eta_bar = 3
  const auto out = controller.compute(pose);
  const uc::IntegratorInputd u = uc::velocity_to_integrator_input(pose, out.input);
  std::printf("law %s: (v, omega) = (%.6f, %.6f), (u1, u2) = (%.6f, %.6f)\n",
              out.law == uc::Law::kInvariant ? "invariant (6)" : "singularity (7)", out.input[0],
              out.input[1], u[0], u[1]);

  // The dynamic state adds (v, omega); rho = (x1, x2, x3, x1', x2') of (5).
  const uc::DynamicStated state(1.0, -0.5, 0.3, 0.4, -0.2);
  const uc::DoubleIntegratorStated rho = uc::to_double_integrator(state);
  std::printf("rho (5) (%.6f, %.6f, %.6f, %.6f, %.6f)\n", rho[0], rho[1], rho[2], rho[3], rho[4]);

  // Round trips: pose -> x -> pose, (v, omega) -> u -> (v, omega), state -> rho -> state.
  const double pose_error = (uc::pose_from_integrator(x) - pose).cwiseAbs().maxCoeff();
  const double input_error =
      (uc::integrator_input_to_velocity(pose, u) - out.input).cwiseAbs().maxCoeff();
  const double state_error = (uc::state_from_double_integrator(rho) - state).cwiseAbs().maxCoeff();
  const double worst = std::max({pose_error, input_error, state_error});
  std::printf("round trips exact to %s\n", worst < 1e-12 ? "1e-12" : "LESS THAN 1e-12");
  return worst < 1e-12 ? 0 : 1;
}
