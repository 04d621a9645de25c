// practical_laws.hpp, practical_controller.hpp, practical_tuning.hpp and ControlLoop's safety
// guard: the laws' closed-loop identities (docs/derivations.md, section 10), the start heading,
// closed-loop bounds on seeded starts of a limited robot sampled at 100 Hz (with and without
// noise), the tuner's conditions, and a plant made to diverge.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_laws.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/transforms.hpp"

using namespace unicycle_control;

namespace {

using test_support::kPi;

// ẋ3 = x1 u2 − x2 u1 and ṙ = (x1 u1 + x2 u2) / r under (4).
double x3_rate(const IntegratorStated& x, const IntegratorInputd& u) {
  return x[0] * u[1] - x[1] * u[0];
}
double r_rate(const IntegratorStated& x, const IntegratorInputd& u) {
  return (x[0] * u[0] + x[1] * u[1]) / std::hypot(x[0], x[1]);
}

Posed disc_start(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double radius = 10 * std::sqrt(unit(gen));
  const double bearing = 2 * kPi * unit(gen);
  return {radius * std::cos(bearing), radius * std::sin(bearing), wrap_angle(2 * kPi * unit(gen))};
}

struct RunBounds {
  bool reached = false;  // within 1 cm and 1 degree at the end and latched
  bool held = true;      // within 3 cm and 3 degrees over the last 10 s
  double excursion = 0;  // max distance / max(start distance, 1 m)
  double winding = 0;    // max |theta - theta0| / 2 pi
  double turn_rate = 0;
  double speed = 0;
  bool finite = true;
  long switches = 0;
};

template <typename Model, typename Loop>
RunBounds run(const Model& model, Loop& loop, const typename Model::State& initial, double noise_xy,
              double noise_theta, std::uint64_t seed, double duration = 60) {
  using State = typename Model::State;
  RunBounds b;
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  SampledSimulationOptionsd options;
  options.control_period = 0.01;
  options.duration = duration;
  const double scale = std::max(1.0, std::hypot(initial[0], initial[1]));
  const auto measure = [&](double, const State& s) {
    State m = s;
    m[0] += noise_xy * gauss(gen);
    m[1] += noise_xy * gauss(gen);
    m[2] += noise_theta * gauss(gen);
    return m;
  };
  const auto observe = [&](const auto& record) {
    const State& s = record.state;
    b.finite = b.finite && record.command.allFinite();
    const double distance = std::hypot(s[0], s[1]);
    b.excursion = std::max(b.excursion, distance / scale);
    b.winding = std::max(b.winding, std::abs(s[2] - initial[2]) / (2 * kPi));
    if constexpr (std::is_same_v<State, DynamicStated>) {
      b.turn_rate = std::max(b.turn_rate, std::abs(s[4]));
      b.speed = std::max(b.speed, std::abs(s[3]));
    } else {
      b.turn_rate = std::max(b.turn_rate, std::abs(record.applied[1]));
      b.speed = std::max(b.speed, std::abs(record.applied[0]));
    }
    if (record.t >= duration - 10) {
      b.held = b.held && distance <= 0.03 && std::abs(wrap_angle(s[2])) <= 3 * kPi / 180;
    }
  };
  const State end =
      run_sampled(model, loop, initial, options, measure, detail::IdealActuator{}, observe);
  b.switches = loop.switch_count();
  b.reached = loop.goal_reached() && std::hypot(end[0], end[1]) <= 0.01 &&
              std::abs(wrap_angle(end[2])) <= kPi / 180;
  return b;
}

}  // namespace

TEST_CASE("floored invariant law is law 6 with no floor and its derived loop with one",
          "[practical]") {
  auto gen = test_support::rng(11);
  FlooredInvariantGainsd g;
  g.k1 = 0.7;
  g.k2 = 2.3;
  g.drive_first = false;  // k2 everywhere: (6) with the floor (driving first: test_practical_rest)
  for (int i = 0; i < 200; ++i) {
    const auto x = test_support::uniform<IntegratorStated>(gen, -3, 3);
    g.noise_floor = 0;
    const IntegratorInputd paper = KinematicInvariantLawd::evaluate({g.k1, g.k2}, x);
    CHECK(FlooredInvariantLawd::evaluate(g, x) == paper);
    g.noise_floor = 0.4;
    const IntegratorInputd u = FlooredInvariantLawd::evaluate(g, x);
    const double r2 = x[0] * x[0] + x[1] * x[1];
    // Section 10: ṙ = −k1 r + k1 w |x3| / η_f, ẋ3 = −k2 x3 r² / (r² + r_f²), w = r_f² / (r² +
    // r_f²).
    const double w = 0.16 / (r2 + 0.16);
    CHECK(r_rate(x, u) ==
          Approx(-g.k1 * std::sqrt(r2) + g.k1 * w * std::abs(x[2]) / g.floor_eta).margin(1e-12));
    CHECK(x3_rate(x, u) == Approx(-g.k2 * x[2] * r2 / (r2 + 0.16)).margin(1e-12));
  }
  g.noise_floor = 0.4;
  // On D∞ the push moves off it (there was a rest point here before it): k1 |x3| / η_f along
  // (1, sgn x3) / √2.
  const IntegratorInputd off = FlooredInvariantLawd::evaluate(g, IntegratorStated(0, 0, 5));
  CHECK(off[0] == Approx(g.k1 * 5 / g.floor_eta / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(off[1] == off[0]);
  CHECK(FlooredInvariantLawd::evaluate(g, IntegratorStated(0, 0, 0)).isZero());
  // The smallest floor that counts: r_f² = DBL_MIN exactly takes the floored formula, which at
  // r² far below it is not law (6)'s cut-off (zero singular term).
  g.noise_floor = std::ldexp(1.0, -511);
  const IntegratorStated tiny(std::ldexp(1.0, -520), 0, 1);
  const double denominator = tiny[0] * tiny[0] + std::ldexp(1.0, -1022);
  const IntegratorInputd u = FlooredInvariantLawd::evaluate(g, tiny);
  // r² underflows there, so the push takes the D∞ direction (1, 1) / √2.
  const double push =
      g.k1 * (std::ldexp(1.0, -1022) / denominator) * (1 / g.floor_eta) / std::sqrt(2.0);
  CHECK(u[1] == (-g.k1 * tiny[1] - g.k2 * (tiny[2] * (tiny[0] / denominator))) + push);
  CHECK(u[1] != KinematicInvariantLawd::evaluate({g.k1, g.k2}, tiny)[1]);
}

TEST_CASE("escape law grows r and never grows the magnitude of x3", "[practical]") {
  auto gen = test_support::rng(12);
  EscapeGainsd g;
  g.turn_length = 0;  // the plain escape (turning first: tests/test_practical_rest.cpp)
  int turned = 0;
  for (int i = 0; i < 2000; ++i) {
    auto x = test_support::uniform<IntegratorStated>(gen, -2, 2);
    x[2] *= 10;  // mostly in D_eta_bar
    const IntegratorInputd u = EscapeLawd::evaluate(g, x);
    REQUIRE(u.allFinite());
    const double rho = std::abs(x[2]) / g.eta_exit;
    const double r = std::hypot(x[0], x[1]);
    // ṙ = k_e (ρ − r); |x3| non-increasing.
    CHECK(r_rate(x, u) == Approx(g.rate * (rho - r)).margin(1e-9));
    CHECK(x3_rate(x, u) * x[2] <= 1e-12);
    turned += x3_rate(x, u) * x[2] < 0 ? 1 : 0;
    const Eigen::Vector2d p = EscapeLawd::exit_point(g, x);
    CHECK(p.norm() == Approx(rho).epsilon(1e-12));
    CHECK(std::abs(p[0]) <= g.max_heading_change * (1 + 1e-12));
    CHECK(p[0] * p[1] * x[2] >= 0);  // at p, x1 x2 has the sign of x3
  }
  CHECK(turned > 1000);  // the across term acts on most states, not only the radial one
  // Down to the smallest normal r² (x = (2^-511, 0, x3): r² = 2^-1022 exactly) the escape is
  // still radial and across, ṙ = k_e (ρ − r); only below it, where r² is subnormal, is the state
  // taken as on D∞.
  {
    const IntegratorStated edge(std::ldexp(1.0, -511), 0, 3.0);
    REQUIRE(edge[0] * edge[0] == std::numeric_limits<double>::min());
    const IntegratorInputd u = EscapeLawd::evaluate(g, edge);
    CHECK(r_rate(edge, u) == Approx(g.rate * (3.0 / g.eta_exit)).epsilon(1e-12));
  }
  // x̂ along ±p exactly (no turn either way): the nearer side, p or −p.
  const double x3 = g.eta_exit * std::sqrt(2.0);  // ρ = √2: a = b = 1 up to rounding
  const double rho = x3 / g.eta_exit, a = std::min(rho / std::sqrt(2.0), g.max_heading_change);
  const double b = std::sqrt((rho - a) * (rho + a));
  CHECK(EscapeLawd::exit_point(g, IntegratorStated(0.25 * a, 0.25 * b, x3)) ==
        Eigen::Vector2d(a, b));
  CHECK(EscapeLawd::exit_point(g, IntegratorStated(-0.25 * a, -0.25 * b, x3)) ==
        Eigen::Vector2d(-a, -b));
  CHECK(EscapeLawd::exit_point(g, IntegratorStated(-0.25 * a, 0.25 * b, -x3)) ==
        Eigen::Vector2d(-a, b));
  CHECK(EscapeLawd::exit_point(g, IntegratorStated(0.25 * a, -0.25 * b, -x3)) ==
        Eigen::Vector2d(a, -b));
  // A small turn still picks the side that shrinks |x3|: here cross(x, p+) x3 = 3.5e-5 > 0.
  const Eigen::Vector2d small = EscapeLawd::exit_point(g, IntegratorStated(0.01, 0, 0.1));
  CHECK(small[0] < 0);
  CHECK(small[1] < 0);
  // The sides of the cross product weighed by both coordinates of p: x1 p2 = 1.30 lies between
  // x2 = 1 and x2 a = 1.57, so only the true cross product (negative) picks +p.
  const double amax = g.max_heading_change, bfar = std::sqrt(400 - amax * amax);
  CHECK(EscapeLawd::exit_point(g, IntegratorStated(0.065, 1, 40)) == Eigen::Vector2d(amax, bfar));
  // Exactly known values: x3 = 4, eta_e = 2: rho = 2, a = sqrt 2 (below pi/2), b = sqrt 2.
  const Eigen::Vector2d p4 = EscapeLawd::exit_point(g, IntegratorStated(0, 0, 4));
  CHECK(p4[0] == Approx(std::sqrt(2.0)).margin(1e-15));
  CHECK(p4[1] == Approx(std::sqrt(2.0)).margin(1e-15));
  // Far away, a is capped at a_max and b takes the rest: x3 = 40: rho = 20.
  const Eigen::Vector2d p40 = EscapeLawd::exit_point(g, IntegratorStated(0, 0, -40));
  CHECK(p40[0] == Approx(g.max_heading_change).margin(1e-15));
  CHECK(p40[1] ==
        Approx(-std::sqrt(400 - g.max_heading_change * g.max_heading_change)).margin(1e-12));
  // Far beyond any robot: ρ is capped so that ρ² cannot overflow, and the law stays finite.
  for (const double x3 : {1e300, -1e300, 1e200}) {
    CHECK(EscapeLawd::evaluate(g, IntegratorStated(0, 0, x3)).allFinite());
    CHECK(EscapeLawd::evaluate(g, IntegratorStated(1, -1, x3)).allFinite());
  }
  // On the singular set: straight to the exit point, nonzero.
  const IntegratorInputd u = EscapeLawd::evaluate(g, IntegratorStated(0, 0, 3));
  CHECK(u.norm() > 0);
  CHECK(u == g.rate * EscapeLawd::exit_point(g, IntegratorStated(0, 0, 3)));
}

TEST_CASE("escape exit distance is the distance between the two poses the inverse map gives",
          "[practical]") {
  // exit_distance() works in the power form; the truth here is pose_from_integrator() (the
  // inverse of (3)) of the robot's x and of the exit point's (p1, p2, x3).
  EscapeGainsd g;
  g.eta_exit = 1.7;
  g.max_heading_change = 1.2;
  std::mt19937_64 gen(41);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const IntegratorStated x(u(gen), u(gen), 4 * u(gen));
    const Eigen::Vector2d p = EscapeLawd::exit_point(g, x);
    const Posed here = pose_from_integrator(x);
    const Posed there = pose_from_integrator(IntegratorStated(p[0], p[1], x[2]));
    const double truth = std::hypot(there[0] - here[0], there[1] - here[1]);
    REQUIRE(EscapeLawd::exit_distance(g, x) == Approx(truth).margin(1e-12).epsilon(1e-12));
  }
}

TEST_CASE("escape law leaves D eta bar at a bounded radius", "[practical]") {
  // Integrated in x-space (Euler, 1 ms): |eta| falls strictly and crosses eta_bar at
  // r <= |x3(0)| / eta_bar, with |x3| never above its start.
  auto gen = test_support::rng(13);
  EscapeGainsd g;
  g.turn_length = 0;  // the plain escape (turning first: tests/test_practical_rest.cpp)
  const double eta_bar = 4;
  for (int i = 0; i < 100; ++i) {
    auto x = test_support::uniform<IntegratorStated>(gen, -1, 1);
    x[0] *= 0.1;
    x[1] *= 0.1;
    x[2] = (x[2] < 0 ? -1 : 1) * (1 + 9 * std::abs(x[2]));
    const double x3_start = std::abs(x[2]);
    double eta = std::abs(singularity_measure(x));
    int steps = 0;
    while (select_law(x, eta_bar) == Law::kSingularity && steps < 100000) {
      const IntegratorInputd u = EscapeLawd::evaluate(g, x);
      x += 1e-3 * IntegratorStated(u[0], u[1], x[0] * u[1] - x[1] * u[0]);
      const double next = std::abs(singularity_measure(x));
      REQUIRE(next <= eta + 1e-9);
      eta = next;
      ++steps;
    }
    REQUIRE(steps < 100000);
    CHECK(std::hypot(x[0], x[1]) <= x3_start / eta_bar * 1.01);
    CHECK(std::abs(x[2]) <= x3_start * (1 + 1e-6));
  }
}

TEST_CASE("practical start heading turns the other way round only into the invariant region",
          "[practical]") {
  auto gen = test_support::rng(14);
  PracticalKinematicParamsd p;
  p.invariant.drive_first = false;  // driving first turns to the line through the goal instead
  const PracticalKinematicControllerd controller(p);
  const PracticalKinematicControllerd driving_first;  // the default: the heading as given
  int shifted_up = 0;                                 // θ < 0 turned to θ + 2π
  int shifted_down = 0;                               // θ > 0 turned to θ − 2π
  for (int i = 0; i < 2000; ++i) {
    const Posed pose = disc_start(gen);
    const double theta = controller.start_heading(pose);
    const double eta0 = std::abs(singularity_measure(to_integrator(pose)));
    if (theta == pose[2]) {
      // Kept: in the region already, or the turn towards zero is too long or not into it.
      Posed other = pose;
      other[2] = pose[2] > 0 ? pose[2] - 2 * kPi : pose[2] + 2 * kPi;
      CHECK((eta0 < p.eta_bar || std::abs(other[2]) > 1.5 * kPi ||
             std::abs(singularity_measure(to_integrator(other))) >= p.eta_bar));
      continue;
    }
    (pose[2] < 0 ? shifted_up : shifted_down) += 1;
    CHECK(driving_first.start_heading(pose) == pose[2]);
    CHECK(std::abs(theta - pose[2] - (pose[2] < 0 ? 2 * kPi : -2 * kPi)) < 1e-12);
    CHECK(std::abs(theta) <= 1.5 * kPi);
    CHECK(eta0 >= p.eta_bar);
    Posed turned = pose;
    turned[2] = theta;
    CHECK(std::abs(singularity_measure(to_integrator(turned))) < p.eta_bar);
  }
  CHECK(shifted_up > 10);
  CHECK(shifted_down > 10);
  // On the boundary |η| = η̄ exactly the start is not in the invariant region, so the turn the
  // other way round is taken (the pose was found by walking y in ulps; with another libm's sin
  // and cos η may miss 4 by an ulp, and the check is skipped).
  const Posed boundary(-1, -5.635921016775117, 3.0);
  if (std::abs(singularity_measure(to_integrator(boundary))) == 4.0) {
    CHECK(controller.start_heading(boundary) == 3.0 - 2 * 3.141592653589793);
  } else {
    WARN("eta at the boundary pose is not exactly 4 with this libm; check skipped");
  }
  // The paper's controllers take the heading as given; so does the practical mode when it drives
  // first (the default), even where θ − 2π would start in the invariant region.
  CHECK(KinematicControllerd().start_heading(Posed(1, 2, 3)) == 3);
  CHECK(PracticalKinematicControllerd().start_heading(Posed(-3, 1, -3.1)) == -3.1);
}

TEST_CASE("practical kinematic mode reaches every seeded start within the bounds", "[practical]") {
  auto gen = test_support::rng(15);
  const KinematicModeld model;
  const PracticalKinematicParamsd params = tune_practical(KinematicRobotd{});
  for (int i = 0; i < 200; ++i) {
    const Posed start = disc_start(gen);
    ControlLoop<PracticalKinematicControllerd> loop(params, practical_loop_params<double>());
    const RunBounds b = run(model, loop, start, 0, 0, 0);
    INFO("start " << start.transpose());
    CHECK(b.finite);
    CHECK(b.reached);
    CHECK(b.excursion <= 1.10);
    CHECK(b.winding <= 1.0);
    CHECK(b.turn_rate <= 2.0 + 1e-12);
    CHECK(b.speed <= 1.0 + 1e-12);
    CHECK(b.switches <= 2);
  }
}

TEST_CASE("practical dynamic mode reaches every seeded start within the bounds", "[practical]") {
  auto gen = test_support::rng(16);
  const DynamicModeld model;
  const PracticalDynamicParamsd params = tune_practical(DynamicRobotd{});
  for (int i = 0; i < 120; ++i) {
    const Posed start = disc_start(gen);
    DynamicStated initial = DynamicStated::Zero();
    initial.head<3>() = start;
    ControlLoop<PracticalDynamicControllerd> loop(params, practical_loop_params<double>());
    const RunBounds b = run(model, loop, initial, 0, 0, 0);
    INFO("start " << start.transpose());
    CHECK(b.finite);
    CHECK(b.reached);
    CHECK(b.excursion <= 1.10);
    CHECK(b.winding <= 1.0);
    CHECK(b.turn_rate <= 2.0);
    CHECK(b.switches <= 2);
  }
}

TEST_CASE("practical mode holds the goal under seeded measurement noise", "[practical]") {
  // 1 cm and 1 degree of noise: held within 3 cm and 3 degrees over the last 10 s, and at most
  // two law switches, on at least 98 of 100 runs of each robot.
  auto gen = test_support::rng(17);
  const KinematicModeld kinematic;
  const DynamicModeld dynamic;
  int held = 0, calm = 0, runs = 0;
  for (int i = 0; i < 100; ++i) {
    const Posed start = disc_start(gen);
    ControlLoop<PracticalKinematicControllerd> k(tune_practical(KinematicRobotd{}),
                                                 practical_loop_params<double>());
    const RunBounds a = run(kinematic, k, start, 0.01, kPi / 180, 100 + i);
    DynamicStated initial = DynamicStated::Zero();
    initial.head<3>() = start;
    ControlLoop<PracticalDynamicControllerd> d(tune_practical(DynamicRobotd{}),
                                               practical_loop_params<double>());
    const RunBounds b = run(dynamic, d, initial, 0.01, kPi / 180, 200 + i);
    for (const RunBounds* r : {&a, &b}) {
      CHECK(r->finite);
      held += r->held ? 1 : 0;
      calm += r->switches <= 2 ? 1 : 0;
      ++runs;
    }
  }
  CHECK(held >= runs - 4);
  CHECK(calm >= runs - 4);
}

TEST_CASE("practical tuner output meets the sufficient conditions and the limits", "[practical]") {
  // README and docs/derivations.md section 10: every rate k of the loop has k T <= 0.5.
  constexpr double kDocumentedGainPeriod = 0.5;
  CHECK(kMaxGainPeriod == kDocumentedGainPeriod);  // the public constant states the same bound
  for (const double period : {0.001, 0.01, 0.05, 0.1}) {
    for (const double turn : {0.5, 2.0, 6.0}) {
      KinematicRobotd robot;
      robot.max_speed = 0.4 * turn;
      robot.max_turn_rate = turn;
      robot.control_period = period;
      const PracticalKinematicParamsd p = tune_practical(robot);
      CHECK_NOTHROW(p.validate());
      CHECK(p.invariant.k2 > 2 * p.invariant.k1);  // bounded turning; Prop. 3.2's k2 > k1
      // One of the bounds binds: the turn rate (k1 = ω_max, here above v_max / 1 m), the
      // slowest rate kMinRate = 1 /s, or the sampling (the fastest rate uses the whole
      // k T = 0.5).
      const double wanted = std::max(turn, 1.0);
      CHECK(kMinRate == 1.0);
      CHECK(p.invariant.k1 <= wanted);
      CHECK((p.invariant.k1 == wanted ||
             std::abs(p.invariant.k2 * period - kDocumentedGainPeriod) < 1e-12));
      if (turn == 0.5 && period <= 0.05) CHECK(p.invariant.k1 == 1.0);
      // A robot faster than it turns (v_max / 1 m > ω_max): k1 = v_max unless sampling binds.
      KinematicRobotd fast;
      fast.max_speed = 2.5;
      fast.max_turn_rate = std::min(turn, 2.0);
      fast.control_period = period;
      const double k1 = tune_practical(fast).invariant.k1;
      CHECK((k1 == 2.5 || std::abs(3 * k1 * period - kDocumentedGainPeriod) < 1e-12));
      CHECK(k1 <= 2.5);
      CHECK(p.invariant.k2 * period <= kDocumentedGainPeriod + 1e-12);
      CHECK(p.singularity.rate * period <= kDocumentedGainPeriod + 1e-12);
      CHECK(p.singularity.eta_exit < p.eta_bar);
      CHECK(p.max_speed == robot.max_speed);
      CHECK(p.max_turn_rate == robot.max_turn_rate);
      DynamicRobotd heavy;
      heavy.model.mass = 3 * turn;
      heavy.model.inertia = 7;
      heavy.max_force = 2.5 * heavy.model.mass;  // F/m = 2.5, N/I = 20/7: within TunerRange
      heavy.max_turn_rate = turn;
      heavy.max_speed = 0.4 * turn;
      heavy.control_period = period;
      const PracticalDynamicParamsd d = tune_practical(heavy);
      CHECK(d.speed_bandwidth * period <= kDocumentedGainPeriod + 1e-12);
      CHECK(d.turn_bandwidth * period <= kDocumentedGainPeriod + 1e-12);
      CHECK(d.speed_bandwidth >= d.kinematic.invariant.k1);
      CHECK((std::abs(d.speed_bandwidth - 5 * d.kinematic.invariant.k1) < 1e-12 ||
             std::abs(d.speed_bandwidth * period - kDocumentedGainPeriod) < 1e-12));
      CHECK(d.model.mass == heavy.model.mass);
      CHECK(d.max_force == heavy.max_force);
      CHECK(d.kinematic.max_turn_rate == turn);
      CHECK(d.kinematic.max_speed == heavy.max_speed);
      // The reference's gains are for the speeds a turn of π rad and a run of π m reach at the
      // robot's accelerations, where those are lower (here √(π 20/7) = 3.0 rad/s < 6).
      const double reachable_turn = std::min(turn, std::sqrt(kPi * 20.0 / 7));
      const double reachable_speed = std::min(heavy.max_speed, std::sqrt(kPi * 2.5));
      CHECK(d.kinematic.invariant.k1 ==
            tune_practical(KinematicRobotd{reachable_speed, reachable_turn, period}).invariant.k1);
      if (turn == 6.0 && period == 0.01) {
        CHECK(d.kinematic.invariant.k1 == Approx(std::sqrt(kPi * 20.0 / 7)).epsilon(1e-12));
      }
      // A robot whose force reaches less than the speed it keeps to (√(π 0.2) = 0.79 < 3 m/s):
      // gains for 0.79, bounds the robot's.
      DynamicRobotd weak = heavy;
      weak.max_force = 0.2 * weak.model.mass;
      weak.max_speed = 3;
      const PracticalDynamicParamsd w = tune_practical(weak);
      CHECK(w.kinematic.max_speed == 3);
      CHECK(w.kinematic.singularity.turn_length ==
            Approx(std::sqrt(kPi * 0.2) / reachable_turn).epsilon(1e-12));
    }
  }
  // The default robots are the documented ones: 100 Hz, |v| ≤ 1 m/s, |ω| ≤ 2 rad/s, Table 1's
  // m and I with |F|, |N| ≤ 20.
  CHECK(KinematicRobotd{}.control_period == 0.01);
  CHECK(KinematicRobotd{}.max_speed == 1.0);
  CHECK(KinematicRobotd{}.max_turn_rate == 2.0);
  CHECK(DynamicRobotd{}.control_period == 0.01);
  CHECK(DynamicRobotd{}.model.mass == 10.0);
  CHECK(DynamicRobotd{}.max_force == 20.0);
  // The documented defaults are the tuner's output for the default robots.
  const PracticalKinematicParamsd k = tune_practical(KinematicRobotd{});
  const PracticalKinematicParamsd kd;
  CHECK(k.invariant.k1 == kd.invariant.k1);
  CHECK(k.invariant.k2 == kd.invariant.k2);
  CHECK(k.invariant.noise_floor == kd.invariant.noise_floor);
  CHECK(k.singularity.rate == kd.singularity.rate);
  CHECK(k.singularity.eta_exit == kd.singularity.eta_exit);
  CHECK(k.singularity.max_heading_change == kd.singularity.max_heading_change);
  CHECK(k.eta_bar == kd.eta_bar);
  CHECK(k.eta_hysteresis == kd.eta_hysteresis);
  const PracticalDynamicParamsd d = tune_practical(DynamicRobotd{});
  const PracticalDynamicParamsd dd;
  CHECK(d.speed_bandwidth == dd.speed_bandwidth);
  CHECK(d.turn_bandwidth == dd.turn_bandwidth);
  CHECK(d.braking_fraction == dd.braking_fraction);
  CHECK(d.max_force == dd.max_force);
  CHECK(d.max_torque == dd.max_torque);
  CHECK(d.kinematic.invariant.k1 == dd.kinematic.invariant.k1);

  // Outside TunerRange: refused, naming the field and its value.
  KinematicRobotd slow;
  slow.max_speed = 0.05;
  CHECK_THROWS_WITH(tune_practical(slow), Catch::Contains("KinematicRobot::max_speed = 0.05") &&
                                              Catch::Contains("0.15..3 m/s"));
  slow.max_speed = 0.15;  // the range is inclusive
  CHECK_NOTHROW(tune_practical(slow));
  slow.max_turn_rate = 6.5;
  CHECK_THROWS_WITH(tune_practical(slow), Catch::Contains("KinematicRobot::max_turn_rate = 6.5"));
  slow.max_turn_rate = 6;
  slow.control_period = 0.2;
  CHECK_THROWS_WITH(tune_practical(slow), Catch::Contains("KinematicRobot::control_period = 0.2"));
  DynamicRobotd weak;
  weak.max_force = 1;  // F/m = 0.1
  CHECK_THROWS_WITH(tune_practical(weak),
                    Catch::Contains("DynamicRobot::max_force = 1") && Catch::Contains("m = 10"));
  weak.max_force = 2;  // F/m = 0.2: inclusive
  CHECK_NOTHROW(tune_practical(weak));
  // Both ends of both accelerations are in the range, and the torque's bound is on N/I, not N.
  weak.max_force = TunerRange::kMaxAcceleration * weak.model.mass;
  CHECK_NOTHROW(tune_practical(weak));
  REQUIRE(weak.model.inertia == 15);
  weak.max_torque = TunerRange::kMinAcceleration * weak.model.inertia;
  CHECK_NOTHROW(tune_practical(weak));
  weak.max_torque = TunerRange::kMaxAcceleration * weak.model.inertia;
  CHECK_NOTHROW(tune_practical(weak));
  weak.max_torque = 2;  // N/I = 0.13 with N above 0.2 N m
  CHECK_THROWS_WITH(tune_practical(weak),
                    Catch::Contains("DynamicRobot::max_torque = 2") && Catch::Contains("I = 15"));
  weak.max_torque = 151;  // N/I > 10
  CHECK_THROWS_WITH(tune_practical(weak),
                    Catch::Contains("DynamicRobot::max_torque = 151") && Catch::Contains("I = 15"));
  weak.max_torque = 20;
  weak.max_speed = 3.5;
  CHECK_THROWS_WITH(tune_practical(weak), Catch::Contains("DynamicRobot::max_speed = 3.5"));
  // A period so long that the gains 0.5 / (3 T) underflow to 0 is refused, not tuned to 0.
  KinematicRobotd glacial;
  glacial.control_period = 1e308;
  CHECK_THROWS_AS(tune_practical(glacial), InvalidParameter);
  KinematicRobotd bad;
  bad.control_period = 0;
  CHECK_THROWS_WITH(tune_practical(bad), Catch::Contains("KinematicRobot::control_period"));
  DynamicRobotd light;
  light.model.mass = -1;
  CHECK_THROWS_WITH(light.validate(), Catch::Contains("DynamicModelParams::mass = -1"));
  DynamicRobotd worse;
  worse.max_torque = -1;
  CHECK_THROWS_WITH(tune_practical(worse), Catch::Contains("DynamicRobot::max_torque = -1"));
  PracticalKinematicParamsd crossed;
  crossed.singularity.eta_exit = crossed.eta_bar;
  CHECK_THROWS_WITH(PracticalKinematicControllerd(crossed),
                    Catch::Contains("EscapeGains::eta_exit = 4"));
  PracticalDynamicParamsd full;
  full.braking_fraction = 1;  // all of the force and torque: allowed
  CHECK_NOTHROW(PracticalDynamicControllerd(full));
  PracticalDynamicParamsd brake;
  brake.braking_fraction = 1.5;
  CHECK_THROWS_WITH(PracticalDynamicControllerd(brake),
                    Catch::Contains("PracticalDynamicParams::braking_fraction = 1.5"));
  PracticalDynamicParamsd open;
  open.outward_fraction = 1;  // the same rule: up to all of the bound, allowed
  CHECK_NOTHROW(PracticalDynamicControllerd(open));
  open.outward_fraction = 1.5;
  CHECK_THROWS_WITH(PracticalDynamicControllerd(open),
                    Catch::Contains("PracticalDynamicParams::outward_fraction = 1.5"));
}

TEST_CASE("practical tuner raises k1 to the robot min rate within the sampling bound",
          "[practical]") {
  // The docking robot: |v| 0.25 m/s, |w| 0.75 rad/s, 50 Hz; by default k1 = kMinRate = 1 /s.
  KinematicRobotd robot;
  robot.max_speed = 0.25;
  robot.max_turn_rate = 0.75;
  robot.control_period = 0.02;
  CHECK(robot.min_rate == kMinRate);
  CHECK(tune_practical(robot).invariant.k1 == 1.0);
  robot.min_rate = 3;
  const PracticalKinematicParamsd p = tune_practical(robot);
  CHECK(p.invariant.k1 == 3.0);
  CHECK(p.invariant.k2 == 9.0);
  CHECK(p.singularity.rate == 9.0);
  // Below the robot's own rates the larger of those binds: ω_max = 0.75 > v_max / 1 m = 0.25.
  robot.min_rate = 0.5;
  CHECK(tune_practical(robot).invariant.k1 == 0.75);
  // Capped by the sampling: k2 T = 3 k1 T <= 0.5, k1 <= 0.5 / 0.06 at 50 Hz.
  robot.min_rate = std::numeric_limits<double>::infinity();
  CHECK(tune_practical(robot).invariant.k1 == Approx(0.5 / 0.06).epsilon(1e-12));
  robot.min_rate = 0;
  CHECK_THROWS_WITH(tune_practical(robot), Catch::Contains("KinematicRobot::min_rate"));
  // A dynamic robot's reference takes it (bandwidth 5 k1 = 15 /s, under 0.5 / T = 25 /s).
  DynamicRobotd heavy;
  heavy.model.mass = 20;
  heavy.model.inertia = 0.8;
  heavy.max_force = 20;
  heavy.max_torque = 4;
  heavy.max_speed = 0.25;
  heavy.max_turn_rate = 0.75;
  heavy.control_period = 0.02;
  CHECK(tune_practical(heavy).kinematic.invariant.k1 == 1.0);
  heavy.min_rate = 3;
  const PracticalDynamicParamsd d = tune_practical(heavy);
  CHECK(d.kinematic.invariant.k1 == 3.0);
  CHECK(d.speed_bandwidth == 15.0);
  CHECK(d.turn_bandwidth == 15.0);
  heavy.min_rate = -1;
  CHECK_THROWS_WITH(tune_practical(heavy), Catch::Contains("DynamicRobot::min_rate"));
}

TEST_CASE("practical controllers give finite commands on the singular set and at the origin",
          "[practical]") {
  const PracticalKinematicControllerd k;
  const PracticalDynamicControllerd d;
  for (const Posed& pose : {Posed(0, 0, 0), Posed(0, 1, 0), Posed(0, -1e-300, 0),
                            Posed(1e150, -1e150, 1e6), Posed(0, 1e150, 0)}) {
    CHECK(k.compute(pose).input.allFinite());
    DynamicStated s = DynamicStated::Zero();
    s.head<3>() = pose;
    CHECK(d.compute(s).input.allFinite());
    CHECK(d.stop(s).allFinite());
  }
  CHECK(k.compute(Posed(0, 0, 0)).input.isZero());
  // On D∞ the escape law moves the robot off it.
  CHECK(k.compute(Posed(0, 1, 0)).law == Law::kSingularity);
  CHECK(k.compute(Posed(0, 1, 0)).input.norm() > 0);
}

TEST_CASE("practical dynamic stop brakes within the force and torque bounds", "[practical]") {
  const PracticalDynamicControllerd d;
  DynamicStated s;
  s << 1, 2, 0.3, 0.8, -0.5;
  const Wrenchd w = d.stop(s);
  CHECK(w[0] < 0);
  CHECK(w[1] > 0);
  CHECK(std::abs(w[0]) <= d.params().max_force);
  CHECK(std::abs(w[1]) <= d.params().max_torque);
  s[3] = s[4] = 0;
  CHECK(d.stop(s).isZero());
  CHECK(KinematicControllerd().stop(Posed(1, 2, 3)).isZero());
}

TEST_CASE("safety guard stops a run that a reversed actuator drives away", "[practical]") {
  // The plant drives the wrong way (drive motors wired backwards): the controller drives it away.
  // With the guard the distance stays within the bound (plus one period of travel) and the robot is
  // stopped.
  const KinematicModeld model;
  const Posed start(2, 1, 0.3);
  const auto reversed = [](double, const Posed&, const Velocityd& c) {
    return Velocityd(-c[0], c[1]);
  };
  SampledSimulationOptionsd options;
  options.duration = 60;
  for (const bool guarded : {false, true}) {
    ControlLoopParamsd lp;
    if (guarded) lp.safety = SafetyGuardd{};
    ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp,
                                           VelocityLimitsd{1, 2, LimitMode::kClamp});
    double farthest = 0;
    LoopStatus last = LoopStatus::kRunning;
    Velocityd last_command = Velocityd::Zero();
    const Posed end = run_sampled(
        model, loop, start, options, detail::PerfectMeasurement{}, reversed, [&](const auto& r) {
          farthest = std::max(farthest, std::hypot(r.state[0], r.state[1]));
          last = r.status;
          last_command = r.command;
        });
    const double bound = 3 * std::hypot(start[0], start[1]);
    if (guarded) {
      CHECK(loop.safety_stopped());
      CHECK(last == LoopStatus::kSafetyStop);
      CHECK(last_command.isZero());
      CHECK(farthest <= bound + 0.01 * 1.0 + 1e-9);
      loop.reset();
      CHECK_FALSE(loop.safety_stopped());
    } else {
      CHECK(std::hypot(end[0], end[1]) > bound);  // what the guard is there for
      CHECK_FALSE(loop.safety_stopped());
    }
  }
  // Spin: a heading change beyond the bound trips it too, and a dynamic robot brakes.
  ControlLoopParamsd lp;
  lp.safety = SafetyGuardd{};
  lp.safety->max_heading_change = 1.0;
  ControlLoop<PracticalDynamicControllerd> loop(PracticalDynamicParamsd{}, lp);
  DynamicStated s;
  s << 1, 0, 0, 0.5, 2;
  CHECK(loop.update(0, s).status != LoopStatus::kSafetyStop);
  s[2] = 1.2;
  const auto out = loop.update(0.01, s);
  CHECK(out.status == LoopStatus::kSafetyStop);
  CHECK(out.command[0] < 0);
  CHECK(out.command[1] < 0);
  ControlLoopParamsd invalid;
  invalid.safety = SafetyGuardd{};
  invalid.safety->max_distance_ratio = 0;
  CHECK_THROWS_WITH(ControlLoop<KinematicControllerd>(KinematicControllerParamsd{}, invalid),
                    Catch::Contains("SafetyGuard::max_distance_ratio = 0"));
  invalid.safety.reset();
  invalid.settle_updates = 0;
  CHECK_THROWS_WITH(ControlLoop<KinematicControllerd>(KinematicControllerParamsd{}, invalid),
                    Catch::Contains("ControlLoopParams::settle_updates = 0"));
}

TEST_CASE("settle updates latch the goal on the mean of the last updates through the loop",
          "[practical]") {
  ControlLoopParamsd lp;
  lp.settle_updates = 3;
  ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
  const Posed in(0.001, 0, 0), out(0.5, 0, 0);
  loop.update(0, out);
  loop.update(0.01, out);
  loop.update(0.02, in);  // window (0.5, 0.5, 0.001): mean 0.334 m
  CHECK_FALSE(loop.goal_reached());
  loop.update(0.03, in);  // (0.5, 0.001, 0.001): 0.167 m
  CHECK_FALSE(loop.goal_reached());
  loop.update(0.04, in);  // all three in
  CHECK(loop.goal_reached());
  // reset() forgets the window: two updates out, a reset, then one in latches at once.
  loop.reset();
  loop.update(0, out);
  loop.update(0.01, out);
  loop.reset();
  CHECK_FALSE(loop.goal_reached());
  loop.update(0.02, in);
  CHECK(loop.goal_reached());
}

TEST_CASE("practical dynamic reference can be braked to rest at the goal", "[practical]") {
  // At rest, F = m b v_ref and N = I b w_ref (when not clamped): the reference speeds are at most
  // sqrt(2 beta a d) while closing the distance and sqrt(2 beta alpha |theta|) while turning back
  // to the goal's heading (section 10), and those bounds do bind.
  auto gen = test_support::rng(18);
  PracticalDynamicParamsd p;
  p.max_force = 30;  // a = 1.5 m/s² and α = 0.4 rad/s², so no factor in the bounds is 1
  p.max_torque = 12;
  const double a = p.braking_fraction * p.max_force / p.model.mass;
  const double alpha = p.braking_fraction * p.max_torque / p.model.inertia;
  int speed_binds = 0, turn_binds = 0, outward_binds = 0;
  p.outward_fraction = 0.07;
  const PracticalDynamicControllerd controller(p);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const double d = 0.002 + 0.2 * unit(gen), bearing = 2 * kPi * unit(gen);
    DynamicStated s;
    s << d * std::cos(bearing), d * std::sin(bearing), 2 * unit(gen) - 1, 0, 0;
    const Wrenchd w = controller.compute(s).input;
    const double v_ref = w[0] / (p.model.mass * p.speed_bandwidth);
    const double w_ref = w[1] / (p.model.inertia * p.turn_bandwidth);
    const double speed_bound = std::sqrt(2 * a * d),
                 turn_bound = std::sqrt(2 * alpha * std::abs(s[2]));
    const double z2 = s[0] * std::cos(s[2]) + s[1] * std::sin(s[2]);
    const bool closing = v_ref * z2 < 0, turning_back = w_ref * s[2] < 0;
    if (closing) CHECK(std::abs(v_ref) <= speed_bound * (1 + 1e-9));
    // Opening the distance: within √(2 β a ε max(d, 1 m)) (d ≤ 0.2 m here: 1 m).
    const double outward_bound = std::sqrt(2 * a * p.outward_fraction * 1.0);
    if (!closing) CHECK(std::abs(v_ref) <= outward_bound * (1 + 1e-9));
    if (turning_back) CHECK(std::abs(w_ref) <= turn_bound * (1 + 1e-9));
    speed_binds += closing && std::abs(v_ref) > 0.999 * speed_bound ? 1 : 0;
    turn_binds += turning_back && std::abs(w_ref) > 0.999 * turn_bound ? 1 : 0;
  }
  CHECK(speed_binds > 50);
  CHECK(turn_binds > 20);
  // Farther out (0.5-4 m), where the outward bound √(2 β a ε max(d, 1 m)) is below the cap;
  // b_v = 1/s, so that F = m b_v v_ref is not clamped and shows v_ref.
  PracticalDynamicParamsd slow = p;
  slow.speed_bandwidth = 1;
  const PracticalDynamicControllerd outward(slow);
  double grown = 0;
  for (int i = 0; i < 5000; ++i) {
    const double d = 0.5 + 3.5 * unit(gen), bearing = 2 * kPi * unit(gen);
    DynamicStated s;
    s << d * std::cos(bearing), d * std::sin(bearing), 2 * unit(gen) - 1, 0, 0;
    const double v_ref = outward.compute(s).input[0] / (slow.model.mass * slow.speed_bandwidth);
    const double z2 = s[0] * std::cos(s[2]) + s[1] * std::sin(s[2]);
    if (v_ref * z2 < 0) continue;  // closing
    const double outward_bound = std::sqrt(2 * a * p.outward_fraction * std::max(d, 1.0));
    CHECK(std::abs(v_ref) <= outward_bound * (1 + 1e-9));
    outward_binds += std::abs(v_ref) > 0.999 * outward_bound ? 1 : 0;
    // Beyond 1 m the bound grows with d (ε d, not ε or ε / d): v_ref goes above the 1 m bound.
    if (d > 1.1) grown = std::max(grown, std::abs(v_ref) / std::sqrt(2 * a * p.outward_fraction));
  }
  CHECK(outward_binds > 20);
  CHECK(grown > 1.05);
}

TEST_CASE("floored switch compares x3 with eta bar times the floored radius", "[practical]") {
  // r = 0.5, r_f = 0.1: the escape from |x3| >= 4 sqrt(0.26) = 2.0396 on.
  CHECK(select_law_floored(IntegratorStated(0.3, 0.4, 2.03), 4.0, 0.1) == Law::kInvariant);
  CHECK(select_law_floored(IntegratorStated(0.3, 0.4, 2.05), 4.0, 0.1) == Law::kSingularity);
  CHECK(select_law_floored(IntegratorStated(0.3, 0.4, -2.05), 4.0, 0.1) == Law::kSingularity);
  // Without a floor it is the paper's rule, D∞ included; the origin selects the invariant law.
  CHECK(select_law_floored(IntegratorStated(0, 0, 1), 4.0, 0.0) == Law::kSingularity);
  CHECK(select_law_floored(IntegratorStated(0, 0, 0), 4.0, 0.0) == Law::kInvariant);
  CHECK(select_law_floored(IntegratorStated(0, 0, 0), 4.0, 0.1) == Law::kInvariant);
  auto gen = test_support::rng(19);
  for (int i = 0; i < 1000; ++i) {
    const auto x = test_support::uniform<IntegratorStated>(gen, -2, 2);
    CHECK(select_law_floored(x, 3.0, 0.0) == select_law(x, 3.0));
  }
}

TEST_CASE("safety guard trips just beyond its bounds and not before", "[practical]") {
  ControlLoopParamsd lp;
  lp.safety = SafetyGuardd{};
  lp.safety->max_heading_change = 1.0;
  // Start 2 m from the goal: the bound is 3 x 2 m = 6 m, inclusive.
  ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
  loop.update(0, Posed(2, 0, 0.5));
  CHECK(loop.update(0.01, Posed(6, 0, 0.5)).status != LoopStatus::kSafetyStop);
  CHECK(loop.update(0.02, Posed(0, -6, 0.5)).status != LoopStatus::kSafetyStop);
  // Heading: 1 rad from the start's 0.5 rad, inclusive, either way.
  CHECK(loop.update(0.03, Posed(1, 0, 1.5)).status != LoopStatus::kSafetyStop);
  CHECK(loop.update(0.04, Posed(1, 0, -0.5)).status != LoopStatus::kSafetyStop);
  CHECK_FALSE(loop.safety_stopped());
  CHECK(loop.update(0.05, Posed(6.001, 0, 0.5)).status == LoopStatus::kSafetyStop);
  CHECK(loop.safety_stopped());
  // Latched: back at the start it stays stopped, until reset().
  CHECK(loop.update(0.06, Posed(2, 0, 0.5)).status == LoopStatus::kSafetyStop);
  CHECK(loop.command().isZero());
  loop.reset();
  loop.update(0, Posed(2, 0, 0.5));
  CHECK(loop.update(0.01, Posed(1, 0, 1.501)).status == LoopStatus::kSafetyStop);
  // Within 1 m of the goal the scale is 1 m: 3 m away trips, 2.99 m does not.
  loop.reset();
  loop.update(0, Posed(0.5, 0, 0));
  CHECK(loop.update(0.01, Posed(2.99, 0, 0)).status != LoopStatus::kSafetyStop);
  CHECK(loop.update(0.02, Posed(0, 3.01, 0)).status == LoopStatus::kSafetyStop);
  // Without a guard nothing trips.
  ControlLoop<KinematicControllerd> free_loop;
  free_loop.update(0, Posed(2, 0, 0.5));
  CHECK(free_loop.update(0.01, Posed(600, 0, 50)).status != LoopStatus::kSafetyStop);
}

TEST_CASE("practical laws called as objects use the gains they were made with", "[practical]") {
  FlooredInvariantGainsd floored;
  floored.k1 = 1.3;
  floored.k2 = 4.1;
  floored.noise_floor = 0.2;
  EscapeGainsd escape;
  escape.rate = 2.5;
  escape.eta_exit = 1.5;
  escape.max_heading_change = 1.0;
  const FlooredInvariantLawd floored_law(floored);
  const EscapeLawd escape_law(escape);
  auto gen = test_support::rng(23);
  std::uniform_real_distribution<double> coordinate(-2, 2);
  for (int i = 0; i < 50; ++i) {
    const IntegratorStated x(coordinate(gen), coordinate(gen), coordinate(gen));
    CHECK(floored_law(x) == FlooredInvariantLawd::evaluate(floored, x));
    CHECK(escape_law(x) == EscapeLawd::evaluate(escape, x));
    // ...and not the defaults' (the gains above differ from them in every field).
    CHECK(floored_law(x) != FlooredInvariantLawd::evaluate(FlooredInvariantGainsd{}, x));
    CHECK(escape_law(x) != EscapeLawd::evaluate(EscapeGainsd{}, x));
  }
}

TEST_CASE("practical loop parameters are the documented ones", "[practical]") {
  // practical_tuning.hpp and docs/derivations.md section 11: stop at the goal once the latest
  // measurement and the mean of the last 3 are within 1 cm and 1°; |v|, |ω| ≤ 0.03.
  const ControlLoopParamsd p = practical_loop_params<double>();
  CHECK(p.stop_at_goal);
  CHECK(p.settle_updates == 3);
  CHECK(p.tolerance.position == 0.01);
  CHECK(p.tolerance.heading == Approx(kPi / 180).epsilon(1e-15));
  CHECK(p.tolerance.speed == 0.03);
  CHECK(p.tolerance.turn_rate == 0.03);
  CHECK_FALSE(p.safety.has_value());
}

TEST_CASE("practical dynamic robot keeps to the speeds it is given", "[practical]") {
  // The reference is bounded by max_speed and max_turn_rate (and the braking bounds), and the
  // sampled tracking moves v and ω towards it by at most half the error a period (b T ≤ 0.5):
  // the robot never exceeds them. The two bounds differ so that one taken for the other shows.
  DynamicRobotd robot;  // m 10, I 15, |F|, |N| ≤ 20
  robot.max_speed = 0.6;
  robot.max_turn_rate = 1.7;
  const PracticalDynamicParamsd params = tune_practical(robot);
  double max_v = 0, max_w = 0;
  for (const Posed& start : {Posed(8, -3, 0.4), Posed(-6, 5, 2.8), Posed(0, 0.5, 0),
                             Posed(12, 0, 0), Posed(-2, -7, -2.0)}) {
    ControlLoop<PracticalDynamicControllerd> loop(params, practical_loop_params<double>());
    SampledSimulationOptionsd options;
    options.duration = 60;
    DynamicStated s = DynamicStated::Zero();
    s.head<3>() = start;
    run_sampled(DynamicModeld{}, loop, s, options, detail::PerfectMeasurement{},
                detail::IdealActuator{}, [&](const auto& r) {
                  max_v = std::max(max_v, std::abs(r.state[3]));
                  max_w = std::max(max_w, std::abs(r.state[4]));
                });
    INFO("start " << start.transpose());
    CHECK(loop.goal_reached());
  }
  CHECK(max_v <= 0.6 * (1 + 1e-9));
  CHECK(max_w <= 1.7 * (1 + 1e-9));
  CHECK(max_v > 0.5);  // the bounds are used, not undercut
  CHECK(max_w > 0.6);
}
