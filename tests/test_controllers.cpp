// Each law and controller against the paper's equations written independently in
// reference_equations.hpp, with gains that are all different from each other (Table 1 has
// k1 = k3 and kF = kN, which hides a gain used in the wrong place), a controller model m, I
// unlike the defaults, and states with every coordinate non-zero.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "reference_equations.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/sufficient_conditions.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

constexpr reference::KinematicGains kKin{0.7, 1.9, 2.3, 0.45, 2.5};
constexpr reference::DynamicGains kDyn{0.35, 1.3, 0.8, 0.27, 0.55, 0.65, 2.5, 7.0, 3.0};

KinematicControllerParamsd kinematic_params() {
  KinematicControllerParamsd p;
  p.invariant = {kKin.k1, kKin.k2};
  p.singularity = {kKin.ks, kKin.kp};
  p.eta_bar = kKin.eta_bar;
  return p;
}

DynamicControllerParamsd dynamic_params() {
  DynamicControllerParamsd p;
  p.invariant = {kDyn.k1, kDyn.k2, kDyn.k3};
  p.singularity = {kDyn.ks1, kDyn.ks2, kDyn.kd};
  p.eta_bar = kDyn.eta_bar;
  p.model = {kDyn.m, kDyn.inertia};
  return p;
}

double close(double reference) { return 1e-12 * (1 + std::abs(reference)); }

}  // namespace

TEST_CASE("laws 6 to 9 equal the paper's formulas with distinct gains", "[laws]") {
  const KinematicInvariantLawd law6({kKin.k1, kKin.k2});
  const KinematicSingularityLawd law7({kKin.ks, kKin.kp});
  const DynamicInvariantLawd law8({kDyn.k1, kDyn.k2, kDyn.k3});
  const DynamicSingularityLawd law9({kDyn.ks1, kDyn.ks2, kDyn.kd});
  std::mt19937_64 gen(31);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const reference::Vec3 x{u(gen), u(gen), u(gen)};
    const reference::Vec5 p{u(gen), u(gen), u(gen), u(gen), u(gen)};
    const IntegratorStated xe(x[0], x[1], x[2]);
    DoubleIntegratorStated pe;
    pe << p[0], p[1], p[2], p[3], p[4];
    const auto r6 = reference::law6(kKin.k1, kKin.k2, x);
    const auto r7 = reference::law7(kKin.ks, kKin.kp, x);
    const auto r8 = reference::law8(kDyn.k1, kDyn.k2, kDyn.k3, p);
    const auto r9 = reference::law9(kDyn.ks1, kDyn.ks2, kDyn.kd, p);
    for (int j = 0; j < 2; ++j) {
      INFO("state " << i << " input " << j);
      CHECK(std::abs(law6(xe)[j] - r6[j]) < close(r6[j]));
      CHECK(std::abs(law7(xe)[j] - r7[j]) < close(r7[j]));
      CHECK(std::abs(law8(pe)[j] - r8[j]) < close(r8[j]));
      CHECK(std::abs(law9(pe)[j] - r9[j]) < close(r9[j]));
    }
  }
}

TEST_CASE("switched controllers equal transform then law then inverse input map", "[controller]") {
  const KinematicControllerd kinematic(kinematic_params());
  const DynamicControllerd dynamic(dynamic_params());
  std::mt19937_64 gen(32);
  std::uniform_real_distribution<double> u(-3, 3);
  int singular_kinematic = 0, singular_dynamic = 0;
  for (int i = 0; i < 400; ++i) {
    const double x = u(gen), y = u(gen), theta = u(gen), v = u(gen) / 3, omega = u(gen) / 3;
    bool singular = false;
    const auto rv = reference::kinematic_controller(kKin, x, y, theta, &singular);
    const ControlOutput<Velocityd> out = kinematic.compute(Posed(x, y, theta));
    INFO("pose " << x << ", " << y << ", " << theta);
    CHECK(out.law == (singular ? Law::kSingularity : Law::kInvariant));
    CHECK(std::abs(out.input[0] - rv[0]) < 1e-10 * (1 + std::abs(rv[0])));
    CHECK(std::abs(out.input[1] - rv[1]) < 1e-10 * (1 + std::abs(rv[1])));
    singular_kinematic += singular ? 1 : 0;

    DynamicStated s;
    s << x, y, theta, v, omega;
    const auto rw = reference::dynamic_controller(kDyn, {x, y, theta, v, omega}, &singular);
    const ControlOutput<Wrenchd> w = dynamic.compute(s);
    CHECK(w.law == (singular ? Law::kSingularity : Law::kInvariant));
    CHECK(std::abs(w.input[0] - rw[0]) < 1e-10 * (1 + std::abs(rw[0])));
    CHECK(std::abs(w.input[1] - rw[1]) < 1e-10 * (1 + std::abs(rw[1])));
    singular_dynamic += singular ? 1 : 0;
  }
  // Both laws of both controllers were exercised.
  CHECK(singular_kinematic > 40);
  CHECK(singular_kinematic < 360);
  CHECK(singular_dynamic > 40);
  CHECK(singular_dynamic < 360);
}

TEST_CASE("the dynamic controller's wrench scales with its own m and I", "[controller]") {
  // F = m (u2 + u1 z3 + omega^2 z2) and N = I u1: doubling the controller's m doubles F and
  // leaves N; doubling I doubles N and leaves F.
  DynamicStated s;
  s << 1.2, -0.7, 0.4, 0.3, -0.2;
  DynamicControllerParamsd p = dynamic_params();
  const Wrenchd base = DynamicControllerd(p)(s);
  p.model.mass *= 2;
  const Wrenchd heavier = DynamicControllerd(p)(s);
  CHECK(heavier[0] == Approx(2 * base[0]).epsilon(1e-13));
  CHECK(heavier[1] == Approx(base[1]).epsilon(1e-13));
  p.model.inertia *= 2;
  const Wrenchd both = DynamicControllerd(p)(s);
  CHECK(both[1] == Approx(2 * base[1]).epsilon(1e-13));
  REQUIRE(std::abs(base[0]) > 1e-3);
  REQUIRE(std::abs(base[1]) > 1e-3);
}

TEST_CASE("velocity tracking uses the force gain for F and the torque gain for N", "[controller]") {
  VelocityTrackingParamsd p;
  p.controller = kinematic_params();
  p.force_gain = 150;
  p.torque_gain = 260;
  const TrackedKinematicControllerd tracked(p);
  const KinematicControllerd kinematic(p.controller);
  DynamicStated s;
  s << 1.5, -0.5, 0.3, 0.2, -0.1;
  const ControlOutput<Velocityd> ref = kinematic.compute(s.head<3>());
  const ControlOutput<Wrenchd> out = tracked.compute(s);
  CHECK(out.law == ref.law);
  CHECK(out.input[0] == Approx(150 * (ref.input[0] - 0.2)).epsilon(1e-13));
  CHECK(out.input[1] == Approx(260 * (ref.input[1] + 0.1)).epsilon(1e-13));
  // With limits the same wrench is clamped to them.
  p.limits = WrenchLimitsd{5.0, 7.0, LimitMode::kClamp};
  const Wrenchd limited = TrackedKinematicControllerd(p)(s);
  CHECK(limited[0] == Approx(std::clamp(out.input[0], -5.0, 5.0)).epsilon(1e-13));
  CHECK(limited[1] == Approx(std::clamp(out.input[1], -7.0, 7.0)).epsilon(1e-13));
  REQUIRE((std::abs(out.input[0]) > 5.0 || std::abs(out.input[1]) > 7.0));
}

TEST_CASE("track_velocity is proportional feedback on each speed with its own gain",
          "[controller]") {
  VelocityFeedbackGainsd gains;
  gains.force_gain = 3.0;
  gains.torque_gain = 5.0;
  DynamicStated s;
  s << 7.0, -2.0, 0.9, 0.4, -0.2;  // the pose must not matter
  const Wrenchd w = track_velocity(s, Velocityd(1.0, 0.5), gains);
  CHECK(w[0] == Approx(3.0 * 0.6).epsilon(1e-15));
  CHECK(w[1] == Approx(5.0 * 0.7).epsilon(1e-15));
  DynamicStated moved = s;
  moved.head<3>() << -4.0, 11.0, -2.5;
  CHECK(track_velocity(moved, Velocityd(1.0, 0.5), gains) == w);
  // At the reference speeds nothing is commanded.
  CHECK(track_velocity(s, Velocityd(0.4, -0.2), gains).isZero(0.0));
  gains.torque_gain = 0.0;
  REQUIRE_THROWS_WITH(gains.validate(), Catch::Contains("VelocityFeedbackGains::torque_gain = 0"));
}

TEST_CASE("sufficient conditions compare against a quarter of the squared gain", "[validation]") {
  // ks2 = 2: ks2^2/4 = 1 (ks2/4 would be 0.5). ks1 = 0.7 meets Prop. 3.5; 1.2 does not.
  DynamicControllerParamsd p;
  p.invariant = {1.0, 3.0, 2.0};  // k2^2/4 = 2.25 > 1 and > 2
  p.singularity = {0.7, 2.0, 0.5};
  CHECK(violated_conditions(p).empty());
  p.singularity.ks1 = 1.2;
  CHECK(violated_conditions(p) ==
        std::vector<SufficientCondition>{SufficientCondition::kDynamicKs1BelowQuarterKs2Sq});
  p.singularity.ks1 = 0.9;  // between ks2^2/5 = 0.8 and ks2^2/4 = 1: met
  CHECK(violated_conditions(p).empty());
  p.singularity = {0.25, 1.0, 0.5};  // ks1 = ks2^2/4 exactly: the strict condition fails
  CHECK(violated_conditions(p) ==
        std::vector<SufficientCondition>{SufficientCondition::kDynamicKs1BelowQuarterKs2Sq});
  // Exactly on a boundary a strict inequality fails: k2 = 1, k1 = 1/4 = k2^2/4.
  p.singularity = {0.7, 2.0, 0.5};
  p.invariant = {0.25, 1.0, 0.125};
  CHECK(violated_conditions(p) ==
        std::vector<SufficientCondition>{SufficientCondition::kDynamicK1BelowQuarterK2Sq});
  p.invariant = {0.125, 1.0, 0.25};
  CHECK(violated_conditions(p) ==
        std::vector<SufficientCondition>{SufficientCondition::kDynamicK3BelowQuarterK2Sq});
  // k3 between k2/4 and k2^2/4 (k2 = 3: 0.75 < 2 < 2.25) meets the condition.
  p.invariant = {0.5, 3.0, 2.0};
  CHECK(violated_conditions(p).empty());
  // The kinematic condition k2 > k1 is strict in the other direction too.
  KinematicControllerParamsd k;
  k.invariant = {0.9, 0.6};
  CHECK(violated_conditions(k) ==
        std::vector<SufficientCondition>{SufficientCondition::kKinematicK2GreaterThanK1});
  k.invariant = {0.6, 0.9};
  CHECK(violated_conditions(k).empty());
  CHECK(std::string(to_string(SufficientCondition::kKinematicK2GreaterThanK1)) ==
        "k2 > k1 (Prop. 3.2)");
  CHECK(std::string(to_string(SufficientCondition::kDynamicK3BelowQuarterK2Sq)) ==
        "k2^2/4 > k3 (Prop. 3.4)");
  CHECK(std::string(to_string(SufficientCondition::kDynamicKs1BelowQuarterKs2Sq)) ==
        "ks2^2/4 > ks1 (Prop. 3.5)");
}
