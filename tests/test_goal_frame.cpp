// goal_frame.hpp: goal poses, angle wrapping, invariance of the commands under moving start and
// goal together.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "test_support.hpp"

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/differential_drive.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

using test_support::kPi;

// A rigid motion of the plane applied to a pose: rotate by phi about the origin, then shift.
Posed moved(const Posed& p, double phi, double tx, double ty) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * p[0] - s * p[1] + tx, s * p[0] + c * p[1] + ty, p[2] + phi};
}

template <typename Controller>
typename Controller::Input first_command(const typename Controller::State& state,
                                         const Posed& goal) {
  ControlLoop<Controller> loop;
  REQUIRE(loop.set_goal(goal));
  return loop.update(0.0, state).command;
}

}  // namespace

TEST_CASE("wrap_angle maps into the half-open interval minus pi to pi", "[goal]") {
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK_THAT(wrap_angle(3 * kPi / 2), Catch::Matchers::WithinAbs(-kPi / 2, 1e-15));
  CHECK_THAT(wrap_angle(-7.0), Catch::Matchers::WithinAbs(-7.0 + 2 * kPi, 1e-15));
  CHECK(wrap_angle(0.25) == 0.25);
  auto gen = test_support::rng(20);
  std::uniform_real_distribution<double> dist(-1000, 1000);
  for (int i = 0; i < 10000; ++i) {
    const double a = dist(gen), w = wrap_angle(a);
    CHECK(w > -kPi);
    CHECK(w <= kPi);
    CHECK(std::abs(std::remainder(a - w, 2 * kPi)) < 1e-12);
  }
}

TEST_CASE("moving start and goal together leaves the commands unchanged", "[goal]") {
  auto gen = test_support::rng(21);
  std::uniform_real_distribution<double> dist(-5, 5);
  for (int i = 0; i < 200; ++i) {
    const Posed start(dist(gen), dist(gen), dist(gen));
    const Posed goal(dist(gen), dist(gen), dist(gen));
    const double phi = dist(gen), tx = dist(gen), ty = dist(gen);
    const Velocityd a = first_command<KinematicControllerd>(start, goal);
    const Velocityd b =
        first_command<KinematicControllerd>(moved(start, phi, tx, ty), moved(goal, phi, tx, ty));
    CHECK((a - b).norm() < 1e-8 * (1 + a.norm()));
    DynamicStated sa, sb;
    sa << start, 0.3, -0.2;
    sb << moved(start, phi, tx, ty), 0.3, -0.2;
    const Wrenchd fa = first_command<DynamicControllerd>(sa, goal);
    const Wrenchd fb = first_command<DynamicControllerd>(sb, moved(goal, phi, tx, ty));
    CHECK((fa - fb).norm() < 1e-8 * (1 + fa.norm()));
  }
}

TEST_CASE("theta and theta plus 2 pi k give identical commands", "[goal]") {
  auto gen = test_support::rng(22);
  std::uniform_real_distribution<double> dist(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const Posed goal(dist(gen), dist(gen), dist(gen));
    DynamicStated s;
    s << dist(gen), dist(gen), dist(gen), 0.1, 0.2;
    const Wrenchd base = first_command<DynamicControllerd>(s, goal);
    for (int k : {-50, -3, -1, 1, 2, 7, 100}) {
      DynamicStated t = s;
      t[state_index::kTheta] += 2 * kPi * k;
      const Wrenchd w = first_command<DynamicControllerd>(t, goal);
      // Adding 2 pi k is exact only to |2 pi k| ulp: the commands agree to that rounding.
      CHECK((w - base).norm() < 1e-10 * std::abs(k) * (1 + base.norm()));
    }
  }
}

TEST_CASE("crossing plus or minus pi causes no jump in omega", "[goal]") {
  // The robot at (1, 0.5) turns at a constant rate through theta_rel = +-pi. The loop follows the
  // heading continuously, so x1 does not jump by 2 pi and omega changes by a step's worth only.
  // A stateless controller fed the wrapped heading jumps; that is what the loop avoids.
  ControlLoop<KinematicControllerd> loop;
  const KinematicControllerd stateless;
  double previous = 0, stateless_previous = 0, max_step = 0, stateless_max_step = 0;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double theta = kPi - 0.1 + 0.2 * k / n;  // through pi, measured wrapped
    const Posed pose(1.0, 0.5, wrap_angle(theta));
    const double omega = loop.update(0.01 * k, pose).command[input_index::kAngular];
    const double stateless_omega = stateless(pose)[input_index::kAngular];
    if (k > 0) {
      max_step = std::max(max_step, std::abs(omega - previous));
      stateless_max_step =
          std::max(stateless_max_step, std::abs(stateless_omega - stateless_previous));
    }
    previous = omega;
    stateless_previous = stateless_omega;
  }
  INFO("max step " << max_step << ", wrapped stateless max step " << stateless_max_step);
  CHECK(max_step < 0.05);
  CHECK(stateless_max_step > 1.0);
}
