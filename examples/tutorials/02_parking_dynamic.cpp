// Tutorial 2: the same parking with a robot that is pushed, not steered.
//
// A real base takes a force F and a torque N; its state (x, y, theta, v, omega) adds the speeds,
// with mass m and inertia I (1a)+(1b). Two ways to park it:
// - the paper's dynamic controller: laws (8) and (9) on the extended nonholonomic double
//   integrator (5), switched on eta as in tutorial 1;
// - the kinematic controller of tutorial 1 with its (v, omega) tracked by F = kF (v_ref - v),
//   N = kN (omega_ref - omega) (Section IV-A), and the same with |F| <= 10 N, |N| <= 10 N m.
//
// Mirrored in Python by 02_parking_dynamic.py; ctest runs both and compares their output.
#include <cmath>
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

// Runs one controller on the dynamic model (Table 1's m = 10 kg, I = 15 kg m^2) and reports.
template <typename Controller>
bool park(const char* name, const Controller& controller) {
  const uc::DynamicStated start(0.0, 2.0, 0.0, 0.0, 0.0);  // at rest beside the goal
  const auto run = uc::simulate(uc::DynamicModeld{}, controller, start, {1e-3, 40.0});
  double max_force = 0.0;
  for (const auto& s : run.samples) max_force = std::fmax(max_force, std::fabs(s.command[0]));
  const uc::DynamicStated& end = run.samples.back().state;
  std::printf("%-12s switches %d, first at t = %.3f s, max |F| %.3f N, final distance %.2e m\n",
              name, run.switch_count(), run.switch_times().front(), max_force,
              std::hypot(end[0], end[1]));
  return end.norm() < 1e-2;
}

}  // namespace

int main() {
  const bool dynamic = park("dynamic", uc::DynamicControllerd{});  // Table 1, eta_bar = 3
  const bool tracked = park("tracked", uc::TrackedKinematicControllerd{});

  uc::WrenchLimitsd bounds;  // clamped per channel
  bounds.max_force = 10.0;   // [N]
  bounds.max_torque = 10.0;  // [N m]
  uc::VelocityTrackingParamsd limited;
  limited.limits = bounds;
  const bool constrained = park("constrained", uc::TrackedKinematicControllerd(limited));

  const bool parked = dynamic && tracked && constrained;
  std::printf("%s\n", parked ? "all parked" : "NOT all parked");
  return parked ? 0 : 1;
}
