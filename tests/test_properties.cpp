// Property-based tests with RapidCheck: finiteness, angle-wrap invariance, limits respected, and
// the active law matching the eta rule. ctest fixes the seed and the case count (RC_PARAMS).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "controller_list.hpp"
#include "test_support.hpp"
#include "unicycle_control/unicycle_control.hpp"

using namespace unicycle_control;

namespace {

using test_support::kPi;

// A double in [lo, hi] on a 1e-6 grid, which shrinks towards 0.
rc::Gen<double> in_range(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<long>(std::lround(lo * 1e6), std::lround(hi * 1e6) + 1),
                      [](long v) { return static_cast<double>(v) * 1e-6; });
}

// Coordinates that hit exact zeros, tiny and ordinary values.
rc::Gen<double> coordinate() {
  return rc::gen::oneOf(rc::gen::element(0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e-12),
                        in_range(-100, 100));
}

rc::Gen<DynamicStated> dynamic_state() {
  return rc::gen::apply(
      [](double x, double y, double th, double v, double w) {
        DynamicStated s;
        s << x, y, th, v, w;
        return s;
      },
      coordinate(), coordinate(), rc::gen::oneOf(coordinate(), in_range(-100 * kPi, 100 * kPi)),
      in_range(-10, 10), in_range(-10, 10));
}

}  // namespace

TEST_CASE("property controllers return finite commands", "[property]") {
  // Every controller of the contract list (tests/controller_list.hpp).
  int covered = 0;
  contract::for_each_controller<double>([&](auto entry) {
    using C = typename decltype(entry)::Controller;
    const C controller;
    rc::prop(
        std::string(entry.name) + ": finite state gives a finite command",
        [&] {
          const DynamicStated s = *dynamic_state();
          RC_ASSERT(controller(contract::state_for<C>(s)).allFinite());
          RC_ASSERT(controller.stop(contract::state_for<C>(s)).allFinite());
        },
        /*verbose=*/true);
    ++covered;
  });
  CHECK(covered == contract::kControllerCount);
}

TEST_CASE("property the control loop's first command ignores whole turns for every controller",
          "[property]") {
  contract::for_each_controller<double>([&](auto entry) {
    using C = typename decltype(entry)::Controller;
    rc::prop(
        std::string(entry.name) + ": theta and theta + 2 pi k give the same first command",
        [] {
          const DynamicStated s = *dynamic_state();
          const int k = *rc::gen::inRange(-20, 21);
          const Posed goal(*in_range(-5, 5), *in_range(-5, 5), *in_range(-kPi, kPi));
          ControlLoop<C> a, b;
          a.set_goal(goal);
          b.set_goal(goal);
          DynamicStated turned = s;
          turned[state_index::kTheta] += 2 * kPi * k;
          const auto wa = a.update(0.0, contract::state_for<C>(s)).command;
          const auto wb = b.update(0.0, contract::state_for<C>(turned)).command;
          const double tol = 1e-9 * (1 + std::abs(turned[state_index::kTheta])) * (1 + wa.norm());
          RC_ASSERT((wa - wb).norm() <= tol);
        },
        /*verbose=*/true);
  });
}

TEST_CASE("property limits are respected and keep the direction when asked", "[property]") {
  rc::prop(
      "limit() stays within the bounds",
      [] {
        const Wrenchd w(*in_range(-1e4, 1e4), *in_range(-1e4, 1e4));
        const double max_f = *in_range(1e-3, 100), max_n = *in_range(1e-3, 100);
        for (LimitMode mode : {LimitMode::kClamp, LimitMode::kPreserveDirection}) {
          const Wrenchd l = limit(w, WrenchLimitsd{max_f, max_n, mode});
          RC_ASSERT(std::abs(l[0]) <= max_f);
          RC_ASSERT(std::abs(l[1]) <= max_n);
          if (std::abs(w[0]) <= max_f && std::abs(w[1]) <= max_n) RC_ASSERT(l == w);
        }
        const Wrenchd kept = limit(w, WrenchLimitsd{max_f, max_n, LimitMode::kPreserveDirection});
        RC_ASSERT(std::abs(kept[0] * w[1] - kept[1] * w[0]) <= 1e-9 * (1 + w.squaredNorm()));
        RC_ASSERT(kept.dot(w) >= 0);
      },
      /*verbose=*/true);
  rc::prop(
      "wheel torque limits bound both wheels",
      [] {
        DifferentialDriveParamsd p;
        p.max_wheel_torque = *in_range(1e-3, 10);
        p.mode = *rc::gen::element(LimitMode::kClamp, LimitMode::kPreserveDirection);
        const DifferentialDrived drive(p);
        const Wrenchd w(*in_range(-1e3, 1e3), *in_range(-1e3, 1e3));
        const WheelTorquesd tau = drive.wheel_torques(drive.achievable_wrench(w));
        RC_ASSERT(tau.cwiseAbs().maxCoeff() <= p.max_wheel_torque * (1 + 1e-12));
      },
      /*verbose=*/true);
}

TEST_CASE("property the active law follows the eta rule", "[property]") {
  rc::prop(
      "select_law is the singularity law exactly when |eta| >= eta_bar",
      [] {
        const IntegratorStated x(*coordinate(), *coordinate(), *coordinate());
        const double eta_bar = *in_range(0.01, 10);
        // The definition, not the library's evaluation. Where x1^2 + x2^2 underflows the library
        // counts the state as on D-infinity (singularity_measure.hpp): left out here.
        RC_PRE(x[0] * x[0] + x[1] * x[1] >= std::numeric_limits<double>::min());
        const double eta = x[2] / std::hypot(x[0], x[1]);
        // Away from the boundary (where rounding of x3 / r can tip either way).
        RC_PRE(std::abs(std::abs(eta) - eta_bar) > 1e-9 * eta_bar);
        const Law expected = std::abs(eta) >= eta_bar ? Law::kSingularity : Law::kInvariant;
        RC_ASSERT(select_law(x, eta_bar) == expected);
        // The controller decides on the pose that maps to x: the same rule, away from the
        // boundary by more than the round trip through the pose can move eta.
        KinematicControllerParamsd p;
        p.eta_bar = eta_bar;
        const KinematicControllerd controller(p);
        RC_PRE(std::abs(std::abs(eta) - eta_bar) > 1e-6 * (1 + eta_bar));
        RC_ASSERT(controller.select_law(pose_from_integrator(x)) == expected);
      },
      /*verbose=*/true);
}
