// Laws (6)-(9), eta and the switch: the closed-loop identities of docs/derivations.md evaluated at
// sampled states, and finite outputs on and near the singular set.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/switched_law.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

TEMPLATE_TEST_CASE("kinematic invariant law gives Vdot of Prop 3-1 at sampled states", "[laws]",
                   float, double) {
  using S = TestType;
  const KinematicInvariantLaw<S> law;  // Table 1: k1 = 0.6, k2 = 0.9
  const S k1 = law.gains().k1;
  const S k2 = law.gains().k2;
  auto gen = test_support::rng(10);
  for (int i = 0; i < 1000; ++i) {
    const auto x = test_support::uniform<IntegratorState<S>>(gen, -3, 3);
    const IntegratorInput<S> u = law(x);
    // (4): xdot = (u1, u2, x1 u2 - x2 u1); V = |x|^2 / 2.
    const S x3dot = x[0] * u[1] - x[1] * u[0];
    const S vdot = x[0] * u[0] + x[1] * u[1] + x[2] * x3dot;
    const S r2 = x[0] * x[0] + x[1] * x[1];
    const S scale = S(1) + x.squaredNorm() + std::abs(x[2]) / std::sqrt(r2);
    CHECK(std::abs(vdot - (-k1 * r2 - k2 * x[2] * x[2])) <
          S(10) * test_support::tight<S>() * scale);
    CHECK(std::abs(x3dot + k2 * x[2]) < S(10) * test_support::tight<S>() * scale);
    CHECK(vdot < S(0));
  }
}

TEMPLATE_TEST_CASE("dynamic invariant law gives x3ddot of Prop 3-4 at sampled states", "[laws]",
                   float, double) {
  using S = TestType;
  const DynamicInvariantLaw<S> law;
  const auto& g = law.gains();
  auto gen = test_support::rng(11);
  for (int i = 0; i < 1000; ++i) {
    const auto rho = test_support::uniform<DoubleIntegratorState<S>>(gen, -3, 3);
    const IntegratorInput<S> u = law(rho);
    // (5): x3dot = x1 x2dot - x2 x1dot, x3ddot = x1 u2 - x2 u1.
    const S x3dot = rho[0] * rho[4] - rho[1] * rho[3];
    const S x3ddot = rho[0] * u[1] - rho[1] * u[0];
    const S scale =
        S(1) + rho.squaredNorm() + std::abs(rho[2]) / std::sqrt(rho[0] * rho[0] + rho[1] * rho[1]);
    CHECK(std::abs(x3ddot + g.k2 * x3dot + g.k3 * rho[2]) <
          S(10) * test_support::tight<S>() * scale);
  }
}

TEMPLATE_TEST_CASE("singularity laws match 7 and 9", "[laws]", float, double) {
  using S = TestType;
  const KinematicSingularityLaw<S> kin;  // ks = 2, kp = 0.9
  const IntegratorInput<S> uk = kin(IntegratorState<S>(S(1), S(-0.5), S(7)));
  CHECK(std::abs(uk[0] - S(2.9)) < test_support::tight<S>());
  CHECK(std::abs(uk[1] - S(-0.1)) < test_support::tight<S>());
  const DynamicSingularityLaw<S> dyn;  // ks1 = 0.3, ks2 = 0.4, kd = 0.5
  DoubleIntegratorState<S> rho;
  rho << S(1), S(-0.5), S(7), S(2), S(-1);
  const IntegratorInput<S> ud = dyn(rho);
  CHECK(std::abs(ud[0] - S(0.4 * 2 + 0.3 * 1 + 0.5)) < test_support::tight<S>());
  CHECK(std::abs(ud[1] - S(0.4 * -1 + 0.3 * -0.5 + 0.5)) < test_support::tight<S>());
}

TEMPLATE_TEST_CASE("eta is infinite on D-infinity and zero at the origin", "[eta]", float, double) {
  using S = TestType;
  const S inf = std::numeric_limits<S>::infinity();
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(4))) == inf);
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(-0.0), S(-4))) == -inf);
  CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(0))) == S(0));
  CHECK(singularity_measure(IntegratorState<S>(S(3), S(-4), S(10))) == S(2));
  // A subnormal radius: x1^2 underflows, so the state counts as on D-infinity.
  const S tiny = std::numeric_limits<S>::denorm_min();
  CHECK(singularity_measure(IntegratorState<S>(tiny, S(0), S(1))) == inf);
  // The switch agrees: singular law on D-infinity, invariant law at the origin.
  CHECK(select_law(IntegratorState<S>(S(0), S(0), S(4)), S(3)) == Law::kSingularity);
  CHECK(select_law(IntegratorState<S>(S(0), S(0), S(0)), S(3)) == Law::kInvariant);
}

TEMPLATE_TEST_CASE("switch selects the law by the eta rule", "[eta]", float, double) {
  using S = TestType;
  const S eta_bar = S(1.5);
  const SwitchedLaw<KinematicInvariantLaw<S>, KinematicSingularityLaw<S>> law(
      KinematicInvariantLaw<S>{}, KinematicSingularityLaw<S>{}, eta_bar);
  auto gen = test_support::rng(12);
  int singular = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto x = test_support::uniform<IntegratorState<S>>(gen, -2, 2);
    const S eta = singularity_measure(x);
    if (std::abs(std::abs(eta) - eta_bar) < S(1e-3)) continue;  // rounding can tip the boundary
    const Law expected = std::abs(eta) >= eta_bar ? Law::kSingularity : Law::kInvariant;
    REQUIRE(law.select(x) == expected);
    const IntegratorInput<S> u = law(x);
    const IntegratorInput<S> direct =
        expected == Law::kInvariant ? law.invariant()(x) : law.singularity()(x);
    CHECK(u == direct);
    singular += expected == Law::kSingularity ? 1 : 0;
  }
  CHECK(singular > 100);  // both branches were exercised
  CHECK(singular < 1900);
}

TEMPLATE_TEST_CASE("laws and controllers are finite on and near the singular set", "[laws]", float,
                   double) {
  using S = TestType;
  const S tiny = std::numeric_limits<S>::denorm_min();
  const S min_normal = std::numeric_limits<S>::min();
  const std::vector<S> small = {S(0), S(-0.0), tiny, -tiny, min_normal, S(1e-30), S(1e-6)};
  const std::vector<S> big = {S(0), S(-0.0), S(1e-3), S(1), S(-4), S(1e6), S(-1e6)};
  const KinematicInvariantLaw<S> kin_inv;
  const KinematicSingularityLaw<S> kin_sing;
  const DynamicInvariantLaw<S> dyn_inv;
  const DynamicSingularityLaw<S> dyn_sing;
  const KinematicController<S> kin_ctrl;
  const DynamicController<S> dyn_ctrl;
  const TrackedKinematicController<S> tracked;
  for (S a : small) {
    for (S b : small) {
      for (S c : big) {
        const IntegratorState<S> x(a, b, c);
        CHECK(kin_inv(x).allFinite());
        CHECK(kin_sing(x).allFinite());
        DoubleIntegratorState<S> rho;
        rho << a, b, c, S(0.5), S(-0.25);
        CHECK(dyn_inv(rho).allFinite());
        CHECK(dyn_sing(rho).allFinite());
        // The same (x1, x2, x3) reached from a pose: theta = x1, z2 = x2, z3 = (x1 x2 - x3) / 2.
        const Pose<S> pose = pose_from_integrator(x);
        CHECK(kin_ctrl(pose).allFinite());
        DynamicState<S> state;
        state << pose, S(0), S(0);
        CHECK(dyn_ctrl(state).allFinite());
        CHECK(tracked(state).allFinite());
      }
    }
  }
  // At the origin every output is exactly zero (the dynamic one at rest).
  CHECK(kin_ctrl(Pose<S>::Zero()) == Velocity<S>::Zero());
  CHECK(dyn_ctrl(DynamicState<S>::Zero()) == Wrench<S>::Zero());
}

TEMPLATE_TEST_CASE("invariant law saturates only beyond eta of one over epsilon", "[laws]", float,
                   double) {
  using S = TestType;
  const KinematicInvariantLaw<S> law;
  // Below the cap the singular term is k2 x3 / r^2 (x2, -x1) to rounding.
  const IntegratorState<S> x(S(1e-3), S(2e-3), S(1));
  const S r2 = x[0] * x[0] + x[1] * x[1];
  const IntegratorInput<S> u = law(x);
  const S expected_u1 = -law.gains().k1 * x[0] + law.gains().k2 * x[2] / r2 * x[1];
  CHECK(std::abs(u[0] - expected_u1) < S(1e-5) * std::abs(expected_u1));
  // Above it the output is bounded by k1 r + k2 / epsilon.
  const IntegratorState<S> far(std::numeric_limits<S>::min(), S(0), S(1e6));
  CHECK(law(far).norm() <= law.gains().k2 / std::numeric_limits<S>::epsilon() * S(1.0001));
}
