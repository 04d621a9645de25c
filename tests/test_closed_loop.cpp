// Closed loops simulated with simulate(): the solutions derived in docs/derivations.md, the switch
// counts from the parallel-parking start, and the robot simulations checked against (4) and (5)
// integrated directly.
#include <catch2/catch.hpp>
#include <cmath>

#include "reference_equations.hpp"
#include "test_support.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

// The switched laws acting directly on (4) and (5), written from reference_equations.hpp: the
// direct integration shares no control code with the robot simulation it is compared with.
struct ReferenceKinematicLaw {
  using State = IntegratorState<double>;
  using Input = IntegratorInput<double>;
  reference::KinematicGains g;
  Law select(const State& x) const {
    return std::abs(reference::eta(x[0], x[1], x[2])) >= g.eta_bar ? Law::kSingularity
                                                                   : Law::kInvariant;
  }
  Input command(const State& x, Law l) const {
    const reference::Vec3 v{x[0], x[1], x[2]};
    const reference::Vec2 u =
        l == Law::kSingularity ? reference::law7(g.ks, g.kp, v) : reference::law6(g.k1, g.k2, v);
    return {u[0], u[1]};
  }
  ControlOutput<Input> compute(const State& x) const { return {command(x, select(x)), select(x)}; }
};

struct ReferenceDynamicLaw {
  using State = DoubleIntegratorState<double>;
  using Input = IntegratorInput<double>;
  reference::DynamicGains g;
  Law select(const State& p) const {
    return std::abs(reference::eta(p[0], p[1], p[2])) >= g.eta_bar ? Law::kSingularity
                                                                   : Law::kInvariant;
  }
  Input command(const State& p, Law l) const {
    const reference::Vec5 v{p[0], p[1], p[2], p[3], p[4]};
    const reference::Vec2 u = l == Law::kSingularity ? reference::law9(g.ks1, g.ks2, g.kd, v)
                                                     : reference::law8(g.k1, g.k2, g.k3, v);
    return {u[0], u[1]};
  }
  ControlOutput<Input> compute(const State& p) const { return {command(p, select(p)), select(p)}; }
};

// Table 1 and eta_bar = 3, as numbers (not the library's defaults).
constexpr reference::KinematicGains kTable1Kinematic{0.6, 0.9, 2.0, 0.9, 3.0};
constexpr reference::DynamicGains kTable1Dynamic{0.25, 0.75, 0.25, 0.3, 0.4, 0.5, 3.0, 10, 15};

struct NonholonomicIntegrator {  // (4)
  using State = IntegratorState<double>;
  using Input = IntegratorInput<double>;
  State derivative(const State& x, const Input& u) const {
    return {u[0], u[1], x[0] * u[1] - x[1] * u[0]};
  }
};

struct DoubleIntegrator {  // (5)
  using State = DoubleIntegratorState<double>;
  using Input = IntegratorInput<double>;
  State derivative(const State& rho, const Input& u) const {
    State d;
    d << rho[3], rho[4], rho[0] * rho[4] - rho[1] * rho[3], u[0], u[1];
    return d;
  }
};

// x(t) for xddot + b xdot + c x = 0, x(0) = x0, xdot(0) = v0, real or complex roots.
double damped_solution(double b, double c, double x0, double v0, double t) {
  const double disc = b * b - 4 * c;
  if (disc > 0) {
    const double l1 = (-b - std::sqrt(disc)) / 2, l2 = (-b + std::sqrt(disc)) / 2;
    const double c2 = (v0 - l1 * x0) / (l2 - l1);
    return (x0 - c2) * std::exp(l1 * t) + c2 * std::exp(l2 * t);
  }
  const double sigma = -b / 2, wd = std::sqrt(-disc) / 2;
  return std::exp(sigma * t) * (x0 * std::cos(wd * t) + (v0 - sigma * x0) / wd * std::sin(wd * t));
}

const Pose<double> kParkingStart(0.0, 2.0, 0.0);

DynamicState<double> at_rest(const Pose<double>& pose) {
  DynamicState<double> s;
  s << pose, 0.0, 0.0;
  return s;
}

}  // namespace

TEST_CASE("kinematic invariant loop has x3 r and eta exponentials and decreasing V",
          "[closed_loop]") {
  // Started inside |eta| < eta_bar with k2 > k1, the invariant law acts throughout (Prop. 3.2):
  // x3 = x3(0) e^(-k2 t), r = r(0) e^(-k1 t), eta = eta(0) e^(-(k2 - k1) t).
  // (x1, x2) turns at k2 eta / r, which grows as r shrinks: RK4's relative error in r and eta
  // grows with it (4e-8 at t = 10 s, dt = 1 ms), hence relative tolerances there.
  KinematicControllerParamsd params;
  const double k1 = params.invariant.k1, k2 = params.invariant.k2;
  const KinematicControllerd controller(params);
  const Pose<double> start(1.0, -0.5, 0.8);
  const IntegratorState<double> x0 = to_integrator(start);
  REQUIRE(std::abs(singularity_measure(x0)) < params.eta_bar);
  const auto run = simulate(KinematicModeld{}, controller, start, {1e-3, 10.0});
  CHECK(run.switch_count() == 0);
  const double r0 = x0.head<2>().norm(), eta0 = singularity_measure(x0);
  double previous_v = 0.5 * x0.squaredNorm() * (1 + 1e-15);
  for (const auto& s : run.samples) {
    const IntegratorState<double> x = to_integrator(s.state);
    REQUIRE(s.law == Law::kInvariant);
    CHECK_THAT(x[2], Catch::Matchers::WithinAbs(x0[2] * std::exp(-k2 * s.t), 1e-10));
    CHECK_THAT(x.head<2>().norm(), Catch::Matchers::WithinRel(r0 * std::exp(-k1 * s.t), 1e-6));
    CHECK_THAT(singularity_measure(x),
               Catch::Matchers::WithinRel(eta0 * std::exp(-(k2 - k1) * s.t), 1e-6));
    const double v = 0.5 * x.squaredNorm();
    CHECK(v < previous_v);
    previous_v = v;
  }
}

TEST_CASE("dynamic x3 follows the damped oscillator for real and complex roots", "[closed_loop]") {
  // Under (8) alone, xddot3 + k2 xdot3 + k3 x3 = 0 (Prop. 3.4). Table 1 has complex roots
  // (k2^2 - 4 k3 < 0); k = (1, 3, 1) has real ones. eta_bar is set so high that the
  // invariant law acts throughout.
  DynamicControllerParamsd table1;
  DynamicControllerParamsd real_roots;
  real_roots.invariant.k1 = 1.0;
  real_roots.invariant.k2 = 3.0;
  real_roots.invariant.k3 = 1.0;
  for (DynamicControllerParamsd params : {table1, real_roots}) {
    params.eta_bar = 1e6;
    const auto& g = params.invariant;
    INFO("k2^2 - 4 k3 = " << g.k2 * g.k2 - 4 * g.k3);
    DynamicState<double> start;
    start << 1.5, -1.0, 0.4, 0.3, -0.2;
    const DoubleIntegratorState<double> rho0 = to_double_integrator(start);
    const double x3dot0 = rho0[0] * rho0[4] - rho0[1] * rho0[3];
    const auto run = simulate(DynamicModeld{}, DynamicControllerd(params), start, {1e-3, 15.0});
    CHECK(run.switch_count() == 0);
    double min_r = 1e9, max_err = 0;
    for (const auto& s : run.samples) {
      const DoubleIntegratorState<double> rho = to_double_integrator(s.state);
      min_r = std::min(min_r, rho.head<2>().norm());
      max_err =
          std::max(max_err, std::abs(rho[2] - damped_solution(g.k2, g.k3, rho0[2], x3dot0, s.t)));
    }
    INFO("min r " << min_r << " max |x3 error| " << max_err);
    CHECK(min_r > 1e-2);  // stayed away from G-infinity, where RK4 would lose accuracy
    CHECK(max_err < 1e-8);
  }
}

TEST_CASE("kinematic switched controller switches exactly once from the parking start",
          "[closed_loop][switch]") {
  // From (0, 2, 0), x = (0, 0, 4) is on D-infinity. Law (7) keeps x1 = x2 (so x3 = 4) while r
  // grows; once |eta| < eta_bar, (6) shrinks eta at k2 - k1 = 0.3 > 0: one switch, any eta_bar.
  for (double eta_bar : {0.5, 1.0, 3.0, 10.0}) {
    KinematicControllerParamsd params;
    params.eta_bar = eta_bar;
    const auto run =
        simulate(KinematicModeld{}, KinematicControllerd(params), kParkingStart, {1e-3, 20.0});
    INFO("eta_bar " << eta_bar);
    CHECK(run.samples.front().law == Law::kSingularity);
    CHECK(run.switch_count() == 1);
    // Under (7) from x(0) = (0, 0, 4): x1 = x2 = (kp / ks)(e^(ks t) - 1), so the switch is at
    // the first step with 4 / (sqrt(2) (kp / ks)(e^(ks t) - 1)) < eta_bar.
    const double ks = params.singularity.ks, kp = params.singularity.kp;
    const double t_switch = std::log(1 + 4 / (eta_bar * std::sqrt(2.0) * kp / ks)) / ks;
    REQUIRE(run.switch_times().size() == 1);
    CHECK(std::abs(run.switch_times()[0] - t_switch) <= 1e-3 + 1e-9);
    CHECK(run.samples.back().state.norm() < 1e-3);
  }
}

TEST_CASE("dynamic switched controller switch counts from the parking start",
          "[closed_loop][switch]") {
  // Documented in docs/reproduction.md: at the default eta_bar = 3 the dynamic controller switches
  // once and reaches the origin; at eta_bar = 1 the underdamped x3 (Table 1 violates k2^2/4 > k3)
  // pushes |eta| back over eta_bar and it switches three times.
  const DynamicModeld model;
  {
    const DynamicControllerParamsd params;  // eta_bar = kDefaultEtaBar = 3
    REQUIRE(params.eta_bar == 3.0);
    const auto run =
        simulate(model, DynamicControllerd(params), at_rest(kParkingStart), {1e-3, 40.0});
    CHECK(run.samples.front().law == Law::kSingularity);
    CHECK(run.switch_count() == 1);
    CHECK(run.samples.back().state.norm() < 1e-2);
  }
  {
    DynamicControllerParamsd params;
    params.eta_bar = 1.0;
    const auto run =
        simulate(model, DynamicControllerd(params), at_rest(kParkingStart), {1e-3, 40.0});
    CHECK(run.switch_count() == 3);
  }
}

TEST_CASE("kinematic robot simulation obeys the nonholonomic integrator 4", "[closed_loop]") {
  // The kinematic model under the switched kinematic controller, mapped through (3), against (4)
  // integrated directly under the paper's switched laws (reference_equations.hpp).
  const KinematicControllerd controller;
  const auto robot = simulate(KinematicModeld{}, controller, kParkingStart, {1e-3, 15.0});
  const ReferenceKinematicLaw transformed{kTable1Kinematic};
  const auto direct =
      simulate(NonholonomicIntegrator{}, transformed, to_integrator(kParkingStart), {1e-3, 15.0});
  REQUIRE(robot.samples.size() == direct.samples.size());
  CHECK(robot.switch_times() == direct.switch_times());
  double max_err = 0;
  for (std::size_t i = 0; i < robot.samples.size(); ++i) {
    max_err =
        std::max(max_err, (to_integrator(robot.samples[i].state) - direct.samples[i].state).norm());
    // The recorded (v, omega) maps to the (u1, u2) that drove (4).
    const IntegratorInput<double> u =
        velocity_to_integrator_input(robot.samples[i].state, robot.samples[i].command);
    CHECK((u - direct.samples[i].command).norm() < 1e-6 * (1 + u.norm()));
  }
  INFO("max |x_robot - x_direct| " << max_err);
  CHECK(max_err < 1e-8);
}

TEST_CASE("dynamic robot simulation obeys the double integrator 5", "[closed_loop]") {
  const DynamicControllerd controller;
  const auto robot = simulate(DynamicModeld{}, controller, at_rest(kParkingStart), {1e-3, 20.0});
  const ReferenceDynamicLaw transformed{kTable1Dynamic};
  const auto direct = simulate(DoubleIntegrator{}, transformed,
                               to_double_integrator(at_rest(kParkingStart)), {1e-3, 20.0});
  REQUIRE(robot.samples.size() == direct.samples.size());
  CHECK(robot.switch_times() == direct.switch_times());
  double max_err = 0;
  for (std::size_t i = 0; i < robot.samples.size(); ++i) {
    const auto& s = robot.samples[i];
    max_err = std::max(max_err, (to_double_integrator(s.state) - direct.samples[i].state).norm());
    const IntegratorInput<double> u =
        wrench_to_integrator_input(s.state, s.command, controller.params().model);
    CHECK((u - direct.samples[i].command).norm() < 1e-6 * (1 + u.norm()));
  }
  INFO("max |rho_robot - rho_direct| " << max_err);
  CHECK(max_err < 1e-8);
}

TEMPLATE_TEST_CASE("float and double both park with one switch", "[closed_loop]", float, double) {
  // Each instantiation runs the dynamic parking manoeuvre to the origin with one switch.
  using S = TestType;
  DynamicState<S> start;
  start << S(0), S(2), S(0), S(0), S(0);
  const auto run = simulate(DynamicModel<S>{}, DynamicController<S>{}, start, {S(1e-3), S(40)});
  CHECK(run.switch_count() == 1);
  CHECK(run.samples.back().state.norm() < S(1e-2));
}

TEST_CASE("the singularity law leaves the singular set at the derived escape time",
          "[closed_loop]") {
  // docs/derivations.md, section 5: from x1 = x2 = 0, law (7) keeps x1 = x2 and x3 constant, so
  // |eta| reaches eta_bar at t* = ln(1 + ks |x3| / (sqrt(2) kp eta_bar)) / ks. The switch is
  // recorded at the first step start past t*.
  struct Case {
    double ks, kp, eta_bar, y0;
  };
  for (const Case c :
       {Case{2.0, 0.9, 3.0, 2.0}, Case{1.5, 0.7, 2.5, -1.0}, Case{0.8, 2.0, 1.0, 3.0}}) {
    KinematicControllerParamsd p;
    p.singularity.ks = c.ks;
    p.singularity.kp = c.kp;
    p.eta_bar = c.eta_bar;
    const Posed start(0.0, c.y0, 0.0);  // x3 = -2 z3 = 2 y0
    const double x3 = to_integrator(start)[2];
    REQUIRE(x3 == 2 * c.y0);
    const double t_star =
        std::log(1 + c.ks * std::abs(x3) / (std::sqrt(2.0) * c.kp * c.eta_bar)) / c.ks;
    for (const double dt : {1e-3, 1e-4}) {
      INFO("ks " << c.ks << " kp " << c.kp << " eta_bar " << c.eta_bar << " dt " << dt);
      const auto run =
          simulate(KinematicModeld{}, KinematicControllerd(p), start, {dt, t_star + 1.0});
      const std::vector<double> times = run.switch_times();
      REQUIRE(times.size() == 1);
      CHECK(times[0] >= t_star);
      CHECK(times[0] <= t_star + dt * (1 + 1e-9));
    }
  }
}
