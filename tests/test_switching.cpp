// The η switch: η's value and sign, the rule's closed boundary D_η̄ = {|η| ≥ η̄}, the
// saturation of the singular term at |η| = 1/ε, hysteresis as a threshold of η̄ + h on each of
// the three controllers, and the switch log past its capacity. Truths: docs/derivations.md's
// definitions evaluated by hand on exactly representable states.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "reference_equations.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/switch_log.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/transforms.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

TEMPLATE_TEST_CASE("eta is x3 over r with the sign of x3", "[eta]", float, double) {
  using S = TestType;
  // r = 5 exactly: eta = x3 / 5.
  CHECK(singularity_measure(IntegratorState<S>(S(3), S(4), S(10))) == S(2));
  CHECK(singularity_measure(IntegratorState<S>(S(3), S(4), S(-10))) == S(-2));
  CHECK(singularity_measure(IntegratorState<S>(S(-4), S(3), S(-2.5))) == S(-0.5));
  DoubleIntegratorState<S> rho;
  rho << S(0), S(-2), S(7), S(100), S(-100);  // the rates do not enter eta
  CHECK(singularity_measure(rho) == S(3.5));
}

TEMPLATE_TEST_CASE("eta is signed infinity on D-infinity and where x3 over r overflows", "[eta]",
                   float, double) {
  using S = TestType;
  const S inf = std::numeric_limits<S>::infinity();
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(2))) == inf);
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(-2))) == -inf);
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(0))) == S(0));
  // r tiny but positive, x3 huge: x3 / r exceeds the largest finite value.
  const S big = std::numeric_limits<S>::max() / S(4);
  const S tiny = S(1e-10);
  CHECK(singularity_measure(IntegratorState<S>(tiny, S(0), big)) == inf);
  CHECK(singularity_measure(IntegratorState<S>(S(0), tiny, -big)) == -inf);
  // Just inside the representable range it is finite and exact to rounding.
  const S eta = singularity_measure(IntegratorState<S>(S(0.5), S(0), big));
  CHECK(eta == S(2) * big);
  // Exactly at the largest finite value: x3 = max / 2, r = 1/2 (both exact) gives eta = max.
  const S max = std::numeric_limits<S>::max();
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0.5), -max / S(2))) == -max);
}

TEMPLATE_TEST_CASE("the singularity law acts on the closed set abs eta at least eta bar", "[eta]",
                   float, double) {
  using S = TestType;
  // x = (3, 4, x3): r = 5, |eta| = |x3| / 5 exactly representable for these x3.
  const S eta_bar = S(3);
  CHECK(select_law(IntegratorState<S>(S(3), S(4), S(15)), eta_bar) == Law::kSingularity);
  CHECK(select_law(IntegratorState<S>(S(3), S(4), S(-15)), eta_bar) == Law::kSingularity);
  const S below = std::nextafter(S(15), S(0));
  CHECK(select_law(IntegratorState<S>(S(3), S(4), below), eta_bar) == Law::kInvariant);
  CHECK(select_law(IntegratorState<S>(S(3), S(4), -below), eta_bar) == Law::kInvariant);
  CHECK(select_law(IntegratorState<S>(S(3), S(4), S(0)), eta_bar) == Law::kInvariant);
  // The origin (eta = 0) is the invariant law's; D-infinity the singularity law's.
  CHECK(select_law(IntegratorState<S>(S(0), S(0), S(0)), eta_bar) == Law::kInvariant);
  CHECK(select_law(IntegratorState<S>(S(0), S(0), S(-1)), eta_bar) == Law::kSingularity);
  // The same boundary through the switched law and on the double integrator.
  const SwitchedLaw<KinematicInvariantLaw<S>, KinematicSingularityLaw<S>> law(
      KinematicInvariantLaw<S>{}, KinematicSingularityLaw<S>{}, eta_bar);
  CHECK(law.select(IntegratorState<S>(S(3), S(4), S(15))) == Law::kSingularity);
  CHECK(law.select(IntegratorState<S>(S(3), S(4), below)) == Law::kInvariant);
  DoubleIntegratorState<S> rho;
  rho << S(3), S(4), S(-15), S(1), S(1);
  CHECK(select_law(rho, eta_bar) == Law::kSingularity);
}

TEMPLATE_TEST_CASE("singular term follows x3 over r squared up to one over epsilon then saturates",
                   "[laws]", float, double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  KinematicInvariantGains<S> gains;
  gains.k1 = S(0.5);
  gains.k2 = S(2);
  const KinematicInvariantLaw<S> law(gains);
  // x = (r, 0, x3): u1 = -k1 r, u2 = -k2 (x3 / r^2) r = -k2 eta.
  const S r = S(1e-3);
  for (const S sign : {S(1), S(-1)}) {
    INFO("sign of x3 " << sign);
    const S eta_below = sign * S(0.25) / eps;
    const IntegratorInput<S> below = law(IntegratorState<S>(r, S(0), eta_below * r));
    CHECK(below[0] == Approx(-gains.k1 * r).epsilon(1e-6));
    CHECK(below[1] == Approx(-gains.k2 * eta_below).epsilon(1e-5));
    // Beyond 1/eps the term is eta = +-1/eps, times x_i / r.
    const IntegratorInput<S> above = law(IntegratorState<S>(r, S(0), sign * S(8) / eps * r));
    CHECK(above[1] == Approx(-gains.k2 * sign / eps).epsilon(1e-5));
    // Along x2: u1 = +k2 eta x2 / r.
    const IntegratorInput<S> along = law(IntegratorState<S>(S(0), r, sign * S(8) / eps * r));
    CHECK(along[0] == Approx(gains.k2 * sign / eps).epsilon(1e-5));
  }
  // The dynamic law (8) saturates the same way, scaled by k3.
  DynamicInvariantGains<S> dyn;
  dyn.k1 = S(0.5);
  dyn.k2 = S(1);
  dyn.k3 = S(3);
  DoubleIntegratorState<S> rho;
  rho << r, S(0), S(-8) / eps * r, S(0), S(0);
  CHECK(DynamicInvariantLaw<S>(dyn)(rho)[1] == Approx(dyn.k3 / eps).epsilon(1e-5));
}

namespace {

// Integrator coordinates with r = 1 and the given eta, at a generic angle.
template <typename S>
IntegratorState<S> at_eta(S eta) {
  return IntegratorState<S>(S(0.6), S(-0.8), eta);
}

template <typename S>
DynamicState<S> dynamic_at_eta(S eta) {
  DoubleIntegratorState<S> rho;
  rho << at_eta(eta), S(0.1), S(-0.2);
  return state_from_double_integrator(rho);
}

}  // namespace

TEST_CASE(
    "hysteresis leaves the invariant law at eta bar plus h and the singularity law at eta bar",
    "[eta]") {
  // eta_bar = 3, h = 0.5. From the invariant law the threshold is 3.5; from the singularity law 3.
  // Probes sit 0.1 away from each threshold, far beyond the round trip through the pose.
  const double h = 0.5;
  KinematicControllerParamsd kp;
  kp.eta_bar = 3;
  kp.eta_hysteresis = h;
  const KinematicControllerd kinematic(kp);
  DynamicControllerParamsd dp;
  dp.eta_bar = 3;
  dp.eta_hysteresis = h;
  const DynamicControllerd dynamic(dp);
  VelocityTrackingParamsd tp;
  tp.controller.eta_bar = 3;
  tp.controller.eta_hysteresis = h;
  const TrackedKinematicControllerd tracked(tp);
  // The same controllers with h = 0.
  kp.eta_hysteresis = 0;
  dp.eta_hysteresis = 0;
  tp.controller.eta_hysteresis = 0;
  const KinematicControllerd kinematic0(kp);
  const DynamicControllerd dynamic0(dp);
  const TrackedKinematicControllerd tracked0(tp);

  struct Probe {
    double eta;
    Law previous;
    Law expected;
  };
  const Probe probes[] = {
      {3.4, Law::kInvariant, Law::kInvariant},      {3.6, Law::kInvariant, Law::kSingularity},
      {-3.4, Law::kInvariant, Law::kInvariant},     {-3.6, Law::kInvariant, Law::kSingularity},
      {3.1, Law::kSingularity, Law::kSingularity},  {2.9, Law::kSingularity, Law::kInvariant},
      {-3.1, Law::kSingularity, Law::kSingularity}, {-2.9, Law::kSingularity, Law::kInvariant},
  };
  for (const Probe& p : probes) {
    INFO("eta " << p.eta << " previous " << static_cast<int>(p.previous));
    const Posed pose = pose_from_integrator(at_eta(p.eta));
    CHECK(kinematic.compute(pose, p.previous).law == p.expected);
    const DynamicStated state = dynamic_at_eta(p.eta);
    CHECK(dynamic.compute(state, p.previous).law == p.expected);
    DynamicStated tracked_state;
    tracked_state << pose, 0.3, -0.1;
    CHECK(tracked.compute(tracked_state, p.previous).law == p.expected);
    // The memoryless form ignores the hysteresis; with h = 0 every controller follows the
    // memoryless rule whatever came before.
    const Law memoryless = std::abs(p.eta) >= 3 ? Law::kSingularity : Law::kInvariant;
    CHECK(kinematic.compute(pose).law == memoryless);
    CHECK(dynamic.compute(state).law == memoryless);
    CHECK(tracked.compute(tracked_state).law == memoryless);
    CHECK(kinematic0.compute(pose, p.previous).law == memoryless);
    CHECK(dynamic0.compute(state, p.previous).law == memoryless);
    CHECK(tracked0.compute(tracked_state, p.previous).law == memoryless);
    // The command is the chosen law's.
    CHECK(kinematic.compute(pose, p.previous).input == kinematic.command(pose, p.expected));
    CHECK(dynamic.compute(state, p.previous).input == dynamic.command(state, p.expected));
    CHECK(tracked.compute(tracked_state, p.previous).input ==
          tracked.command(tracked_state, p.expected));
  }
}

TEST_CASE("the law's integer values are the documented 0 and 1", "[eta]") {
  // state.hpp documents kSingularity = 0 and kInvariant = 1; the examples' CSV mode column and
  // user logs rely on them.
  CHECK(static_cast<int>(Law::kSingularity) == 0);
  CHECK(static_cast<int>(Law::kInvariant) == 1);
}

TEST_CASE("switch log counts every switch and keeps the newest times oldest first", "[loop]") {
  SwitchLog<double, 4> log;
  CHECK(log.count() == 0);
  CHECK(log.size() == 0);
  CHECK(log.capacity() == 4);
  for (int k = 0; k < 3; ++k) log.record(10.0 + k);
  CHECK(log.count() == 3);
  CHECK(log.size() == 3);
  CHECK(log[0] == 10.0);
  CHECK(log[2] == 12.0);
  for (int k = 3; k < 11; ++k) log.record(10.0 + k);  // 11 switches, capacity 4
  CHECK(log.count() == 11);
  CHECK(log.size() == 4);
  for (int i = 0; i < 4; ++i) CHECK(log[i] == 17.0 + i);  // 17, 18, 19, 20
  log.clear();
  CHECK(log.count() == 0);
  CHECK(log.size() == 0);
  log.record(1.5);
  CHECK(log[0] == 1.5);

  SwitchLog<double> wide;  // default capacity 32
  CHECK(wide.capacity() == 32);
  for (int k = 0; k < 40; ++k) wide.record(k);
  CHECK(wide.count() == 40);
  CHECK(wide.size() == 32);
  CHECK(wide[0] == 8.0);
  CHECK(wide[31] == 39.0);
}

TEST_CASE("singular term is dropped only where r squared is below the smallest normal number",
          "[laws]") {
  // x1 = 2^-511: r^2 = 2^-1022, the smallest normal double, exactly. x3 = 2^-470 gives
  // eta = 2^41 < 1/eps, so law (6) applies its singular term: u2 = -k2 eta.
  const KinematicInvariantLawd law;
  const double x1 = std::ldexp(1.0, -511);
  const double x3 = std::ldexp(1.0, -470);
  REQUIRE(x1 * x1 == std::numeric_limits<double>::min());
  const IntegratorInputd at = law(IntegratorStated(x1, 0.0, x3));
  CHECK(at[1] == Approx(-law.gains().k2 * std::ldexp(1.0, 41)).epsilon(1e-12));
  // One ulp below, r^2 is subnormal and the term is dropped: u = -k1 (x1, x2).
  const double below = std::nextafter(x1, 0.0);
  REQUIRE(below * below < std::numeric_limits<double>::min());
  const IntegratorInputd dropped = law(IntegratorStated(below, 0.0, x3));
  CHECK(dropped[0] == -law.gains().k1 * below);
  CHECK(dropped[1] == 0.0);
}

TEMPLATE_TEST_CASE("singular term saturates with the sign of x3 for small x3 too", "[laws]", float,
                   double) {
  // |x3| <= 1 with r far below eps |x3|: eta beyond 1/eps, saturated at +-1/eps.
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  const KinematicInvariantLaw<S> law;
  const S r = std::is_same_v<S, float> ? S(1e-15) : S(1e-20);
  for (const S x3 : {S(0.5), S(1), S(-0.5), S(-1)}) {
    INFO("x3 " << x3);
    const IntegratorInput<S> u = law(IntegratorState<S>(r, S(0), x3));
    CHECK(u[1] == Approx(-law.gains().k2 * (x3 > 0 ? S(1) : S(-1)) / eps).epsilon(1e-5));
  }
}

TEST_CASE("a switched law built directly refuses a non-positive eta bar", "[eta]") {
  using Switched = SwitchedLaw<KinematicInvariantLawd, KinematicSingularityLawd>;
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    CHECK_THROWS_WITH(Switched(KinematicInvariantLawd{}, KinematicSingularityLawd{}, bad),
                      Catch::Matchers::Contains("SwitchedLaw::eta_bar"));
  }
  CHECK(Switched(KinematicInvariantLawd{}, KinematicSingularityLawd{}, 2.5).eta_bar() == 2.5);
}

TEST_CASE("the switched law's threshold is eta bar plus h out of the invariant law only", "[eta]") {
  const SwitchedLaw<KinematicInvariantLawd, KinematicSingularityLawd> law(
      KinematicInvariantLawd{}, KinematicSingularityLawd{}, 3.0);
  CHECK(law.threshold(Law::kInvariant, 0.5) == 3.5);
  CHECK(law.threshold(Law::kSingularity, 0.5) == 3.0);
  CHECK(law.threshold(Law::kInvariant, 0.0) == 3.0);
  CHECK(switch_threshold(2.0, 0.25, Law::kInvariant) == 2.25);
  CHECK(switch_threshold(2.0, 0.25, Law::kSingularity) == 2.0);
}
