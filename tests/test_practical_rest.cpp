// The practical mode has no rest point but the goal (docs/derivations.md, section 10, "No rest
// point but the goal"): the floored law (6)'s closed loop against its derived form, a grid of
// states around D∞ and the goal down to millimetres, lateral offsets from 1 mm to 1 m driven to
// the goal on robots drawn from the tuner's range, and the safety stop under drive faults.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_laws.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/sampled_simulation.hpp"

using namespace unicycle_control;

namespace {

using test_support::kPi;

// Positions and headings from a millimetre (and a tenth of a degree) to a metre (and π).
std::vector<double> offsets() { return {0.0, 1e-3, -1e-3, 1e-2, -3e-2, 0.1, -0.15, 0.3, -1.0}; }
std::vector<double> headings() { return {0.0, 2e-3, -0.02, 0.1, -0.5, 1.5, -3.0}; }

}  // namespace

TEST_CASE("floored law closed loop is the derived one with the push inside the floor",
          "[practical][rest]") {
  // Under (4): ṙ = −k1 r + k1 w |x3| / η_f and ẋ3 = −k2 x3 (1 − w), w = r_f² / (r² + r_f²),
  // computed here from u by ṙ = u·x̂ and ẋ3 = x1 u2 − x2 u1, not by the law's formula.
  FlooredInvariantGainsd g;
  g.k1 = 1.3;
  g.k2 = 4.1;
  g.noise_floor = 0.07;
  g.floor_eta = 1.7;
  g.drive_first = false;  // k2 everywhere (driving first: the next test)
  auto gen = test_support::rng(41);
  std::uniform_real_distribution<double> c(-0.5, 0.5);
  for (int i = 0; i < 500; ++i) {
    const IntegratorStated x(c(gen), c(gen), c(gen));
    const IntegratorInputd u = FlooredInvariantLawd::evaluate(g, x);
    const double r = std::hypot(x[0], x[1]);
    const double w = g.noise_floor * g.noise_floor / (r * r + g.noise_floor * g.noise_floor);
    const double r_dot = (x[0] * u[0] + x[1] * u[1]) / r;
    const double x3_dot = x[0] * u[1] - x[1] * u[0];
    INFO("x " << x.transpose());
    CHECK(r_dot == Approx(-g.k1 * r + g.k1 * w * std::abs(x[2]) / g.floor_eta).margin(1e-12));
    CHECK(x3_dot == Approx(-g.k2 * x[2] * (1 - w)).margin(1e-12));
    // The floored η², x3² / (r² + r_f²), never grows: its derivative is ≤ 0.
    const double eta2_dot = (2 * x[2] * x3_dot * (r * r + g.noise_floor * g.noise_floor) -
                             x[2] * x[2] * 2 * r * r_dot) /
                            std::pow(r * r + g.noise_floor * g.noise_floor, 2);
    CHECK(eta2_dot <= 1e-15);
  }
  // On D∞ the push leaves it along (1, sgn x3) / √2 at speed k1 |x3| / η_f, for |x3| on both
  // sides of 1 and either sign.
  for (const double x3 : {-0.2, 0.2, 0.9, -3.0, 3.0}) {
    const IntegratorInputd on = FlooredInvariantLawd::evaluate(g, IntegratorStated(0, 0, x3));
    INFO("x3 " << x3 << " u " << on.transpose());
    const double speed = g.k1 * std::abs(x3) / g.floor_eta;
    CHECK(on[0] == Approx(speed / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(on[1] == Approx(std::copysign(speed, x3) / std::sqrt(2.0)).epsilon(1e-12));
  }
  // r² = DBL_MIN exactly is off D∞ (the push along x̂ = (1, 0)); below it, on D∞.
  g.noise_floor = 0.07;
  const IntegratorStated edge(std::ldexp(1.0, -511), 0, 0.3);
  const IntegratorInputd at_edge = FlooredInvariantLawd::evaluate(g, edge);
  const double floor2 = g.noise_floor * g.noise_floor;
  const double push = g.k1 * (floor2 / (std::ldexp(1.0, -1022) + floor2)) * (0.3 / g.floor_eta);
  CHECK(at_edge[1] == (-g.k1 * edge[1] - g.k2 * (edge[2] * (edge[0] / floor2))));
  CHECK(at_edge[0] == -g.k1 * edge[0] + g.k2 * (edge[2] * (edge[1] / floor2)) + push);
  // With no floor it is law (6) exactly, push and all gone.
  g.noise_floor = 0;
  const IntegratorStated x(0.3, -0.2, 0.05);
  CHECK(FlooredInvariantLawd::evaluate(g, x) == KinematicInvariantLawd::evaluate({g.k1, g.k2}, x));
}

TEST_CASE("floored law driving first keeps the derived loop and holds the heading on the line",
          "[practical][rest]") {
  // Section 10, "Driving first": where k1 (x1² + r_f²) < (k2 − k1) x2², either the robot turns on
  // the spot to the nearer line through the goal (v = 0, the turned pose has the goal on its
  // heading line, δ < |Δ| ≤ π/2, |η| < η_l there), or ṙ is as without it and x3 decays at
  // k1 (r² + r_f²) / x2² ∈ [k1, k2). Rates from u by ṙ = u·x̂, ẋ3 = x1 u2 − x2 u1; lines from the
  // pose by the library's inverse transform.
  FlooredInvariantGainsd g;
  g.k1 = 1.3;
  g.k2 = 4.1;
  g.noise_floor = 0.07;
  g.floor_eta = 1.7;
  REQUIRE(g.drive_first);  // the default
  auto gen = test_support::rng(44);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int turns = 0, held = 0, plain = 0;
  for (int i = 0; i < 4000; ++i) {
    const double scale = std::pow(10.0, 2 * unit(gen));  // 0.1 to 100 m
    const IntegratorStated x(4 * unit(gen), scale * unit(gen), 2 * scale * unit(gen));
    const IntegratorInputd u = FlooredInvariantLawd::evaluate(g, x);
    const double r = std::hypot(x[0], x[1]);
    const double f2 = g.noise_floor * g.noise_floor;
    const double w = f2 / (r * r + f2);
    const double z3 = (x[0] * x[1] - x[2]) / 2;
    const bool first = g.k1 * (x[0] * x[0] + f2) < (g.k2 - g.k1) * x[1] * x[1];
    const Posed pose = pose_from_integrator(x);
    const double d = std::hypot(pose[0], pose[1]);
    // The nearer heading along the line through the goal, and |η| there.
    double nearer = wrap_angle(std::atan2(-pose[1], -pose[0]) - x[0]);
    if (std::abs(nearer) > kPi / 2) nearer = wrap_angle(nearer + kPi);
    const double x1_line = x[0] + nearer;
    const double eta_line = std::abs(x1_line) * d / std::hypot(x1_line, d);
    INFO("x " << x.transpose() << " u " << u.transpose());
    const double v = u[1] + z3 * u[0];
    if (first && std::abs(nearer) > g.turn_threshold && eta_line < g.line_eta) {
      ++turns;
      CHECK(std::abs(v) <= 1e-12 * (1 + std::abs(z3 * u[0])));
      const double delta = u[0] / g.k2;
      CHECK(delta == Approx(nearer).epsilon(1e-9));
      const double th = pose[2] + delta;  // the goal on the turned heading's line: z3 = 0
      CHECK(std::abs(pose[0] * std::sin(th) - pose[1] * std::cos(th)) <= 1e-9 * (1 + d));
      continue;
    }
    const double r_dot = (x[0] * u[0] + x[1] * u[1]) / r;
    const double x3_dot = x[0] * u[1] - x[1] * u[0];
    CHECK(r_dot == Approx(-g.k1 * r + g.k1 * w * std::abs(x[2]) / g.floor_eta)
                       .margin(1e-12 * (1 + std::abs(x[2]))));
    const double k2 = first ? g.k1 * (r * r + f2) / (x[1] * x[1]) : g.k2;
    CHECK(k2 >= g.k1);
    CHECK(k2 <= g.k2);
    CHECK(x3_dot == Approx(-k2 * x[2] * (1 - w)).epsilon(1e-9).margin(1e-12));
    // The floored η² never grows: k2 ≥ k1 is all that needs.
    const double eta2_dot =
        (2 * x[2] * x3_dot * (r * r + f2) - x[2] * x[2] * 2 * r * r_dot) / std::pow(r * r + f2, 2);
    CHECK(eta2_dot <= 1e-12 * (1 + x[2] * x[2]));
    (first ? held : plain) += 1;
  }
  CHECK(turns > 100);
  CHECK(held > 100);
  CHECK(plain > 100);
  // On the line through the goal (x3 = x1 x2: z3 = 0), driving first holds the heading: u1 is
  // the floor's push alone (k1 w |x3| / η_f along x̂), and 0 with no floor.
  for (const double floor : {0.07, 0.0}) {
    g.noise_floor = floor;
    for (const double x1 : {0.05, -0.4, 1.2, -2.9}) {
      for (const double x2 : {3.0, -7.5, 40.0}) {
        const IntegratorStated x(x1, x2, x1 * x2);
        REQUIRE(g.k1 * (x1 * x1 + floor * floor) < (g.k2 - g.k1) * x2 * x2);
        const IntegratorInputd u = FlooredInvariantLawd::evaluate(g, x);
        INFO("floor " << floor << " x " << x.transpose() << " u " << u.transpose());
        const double r2 = x1 * x1 + x2 * x2;
        const double push = g.k1 * floor * floor / (r2 + floor * floor) * std::abs(x[2]) /
                            g.floor_eta * x1 / std::sqrt(r2);
        CHECK(u[0] == Approx(push).margin(1e-12 * std::abs(u[1])));
        CHECK(u[1] * x2 < 0);  // and drives towards the goal
      }
    }
  }
  // drive_first = false and r_f = 0: law (6).
  g.drive_first = false;
  g.noise_floor = 0;
  const IntegratorStated x(0.3, 12, -5);
  CHECK(FlooredInvariantLawd::evaluate(g, x) == KinematicInvariantLawd::evaluate({g.k1, g.k2}, x));
  g.drive_first = true;
  CHECK(FlooredInvariantLawd::evaluate(g, x) != KinematicInvariantLawd::evaluate({g.k1, g.k2}, x));
}

TEST_CASE("floored law drives first only where its test holds strictly and past the threshold",
          "[practical][rest]") {
  // k1 = 1, k2 = 2, r_f = 0.5 at x = (0, 0.5, 1): k1 (x1² + r_f²) = (k2 − k1) x2² = 0.25 exactly.
  // The robot is at (0.5, 0.5) heading along +x, the nearer line through the goal a turn of π/4
  // away (past the 0.25 rad threshold), so driving first would turn on the spot here.
  FlooredInvariantGainsd g;
  g.k1 = 1;
  g.k2 = 2;
  g.noise_floor = 0.5;
  REQUIRE(g.drive_first);
  const auto turns_on_spot = [&g](const IntegratorStated& x, const IntegratorInputd& u) {
    const double z3 = (x[0] * x[1] - x[2]) / 2;
    return u[0] != 0 && std::abs(u[1] + z3 * u[0]) <= 1e-12 * std::abs(u[0]) &&
           std::abs(u[0]) == Approx(g.k2 * kPi / 4).epsilon(1e-6);
  };
  const IntegratorStated at(0, 0.5, 1);
  REQUIRE(g.k1 * (at[0] * at[0] + 0.25) == (g.k2 - g.k1) * at[1] * at[1]);
  REQUIRE(turn_to_goal_line(at, g.line_eta) == Approx(kPi / 4).epsilon(1e-12));
  FlooredInvariantGainsd plain = g;
  plain.drive_first = false;
  // At equality: not driving first, so law (6) floored with k2 as given.
  CHECK(FlooredInvariantLawd::evaluate(g, at) == FlooredInvariantLawd::evaluate(plain, at));
  // Just inside: the turn on the spot, v = 0 and ω = k2 π/4.
  const IntegratorStated inside(0, 0.5 + 1e-9, 1);
  CHECK(turns_on_spot(inside, FlooredInvariantLawd::evaluate(g, inside)));
  // The turn threshold is strict too: at |Δ| equal to it the robot drives (with the lowered k2,
  // as a threshold no turn can pass gives), just above |Δ| it turns.
  const IntegratorStated x(0, 0.6, 1.2);  // robot at (0.6, 0.6): Δ = π/4 again
  REQUIRE(g.k1 * (x[0] * x[0] + 0.25) < (g.k2 - g.k1) * x[1] * x[1]);
  const double delta = turn_to_goal_line(x, g.line_eta);
  REQUIRE(delta == Approx(kPi / 4).epsilon(1e-12));
  FlooredInvariantGainsd never = g;
  never.turn_threshold = 4;  // beyond π/2: no turn passes it
  g.turn_threshold = std::abs(delta);
  const IntegratorInputd driven = FlooredInvariantLawd::evaluate(g, x);
  CHECK(driven == FlooredInvariantLawd::evaluate(never, x));
  CHECK_FALSE(turns_on_spot(x, driven));
  g.turn_threshold = std::nextafter(std::abs(delta), 0.0);
  CHECK(turns_on_spot(x, FlooredInvariantLawd::evaluate(g, x)));
  // The goal abeam, |Δ| = π/2 exactly: both lines a quarter turn away, and the robot turns.
  // x = (0, 1e-20, 2) is the robot at (1e-20, 1) heading along +x; with no floor the test holds
  // (0 < x2²), and atan2 rounds the bearing to −π/2 exactly.
  g.turn_threshold = 0.25;
  g.noise_floor = 0;
  const IntegratorStated abeam(0, 1e-20, 2);
  REQUIRE(std::abs(turn_to_goal_line(abeam, g.line_eta)) == static_cast<double>(EIGEN_PI / 2));
  const IntegratorInputd quarter = FlooredInvariantLawd::evaluate(g, abeam);
  CHECK(std::abs(quarter[0]) == Approx(g.k2 * kPi / 2).epsilon(1e-12));
  CHECK(std::abs(quarter[1] + (abeam[0] * abeam[1] - abeam[2]) / 2 * quarter[0]) <= 1e-12);
}

TEST_CASE("practical controllers command motion at every grid state but the goal",
          "[practical][rest]") {
  // A rest point of the kinematic closed loop is a pose where (v, ω) = 0; of the dynamic one a
  // state at rest where (F, N) = 0. On the grid (D∞ included: x = 0 and θ = 0 with y ≠ 0), with
  // the default floor, a larger one and none, only the goal itself commands nothing.
  for (const double floor : {0.0, 0.1, 0.4}) {
    PracticalKinematicParamsd kp = tune_practical(KinematicRobotd{});
    kp.invariant.noise_floor = floor;
    PracticalDynamicParamsd dp = tune_practical(DynamicRobotd{});
    dp.kinematic.invariant.noise_floor = floor;
    const PracticalKinematicControllerd k(kp);
    const PracticalDynamicControllerd d(dp);
    long states = 0;
    for (const double x : offsets()) {
      for (const double y : offsets()) {
        for (const double th : headings()) {
          const Posed pose(x, y, th);
          DynamicStated s = DynamicStated::Zero();
          s.head<3>() = pose;
          const bool goal = x == 0 && y == 0 && th == 0;
          INFO("floor " << floor << " pose " << pose.transpose());
          for (const Law previous : {Law::kInvariant, Law::kSingularity}) {
            const Velocityd v = k.compute(pose, previous).input;
            const Wrenchd f = d.compute(s, previous).input;
            CHECK(v.allFinite());
            CHECK(f.allFinite());
            CHECK((v.norm() > 0) == !goal);
            CHECK((f.norm() > 0) == !goal);
          }
          ++states;
        }
      }
    }
    CHECK(states == 9 * 9 * 7);
  }
}

TEST_CASE("practical mode reaches lateral offsets from 1 mm to 1 m on robots from the range",
          "[practical][rest]") {
  // The paper's parking problem: beside the goal at its heading. Robots drawn from the tuner's
  // documented range (speeds, turn rates, periods); kinematic and dynamic.
  auto gen = test_support::rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(gen)); };
  const std::vector<double> lateral = {1e-3, -4e-3, 0.012, -0.05, 0.1, -0.19, 0.25, -0.5, 1.0};
  for (int robot = 0; robot < 4; ++robot) {
    KinematicRobotd kr;
    kr.max_speed = log_uniform(0.2, 2.0);
    kr.max_turn_rate = log_uniform(0.5, 4.0);
    kr.control_period = 1.0 / log_uniform(20, 100);
    DynamicRobotd dr;
    dr.model.mass = log_uniform(5, 50);
    dr.model.inertia = log_uniform(1, 15);
    dr.max_force = dr.model.mass * log_uniform(1.0, 5.0);
    dr.max_torque = dr.model.inertia * log_uniform(1.0, 5.0);
    dr.max_speed = kr.max_speed;
    dr.max_turn_rate = kr.max_turn_rate;
    dr.control_period = kr.control_period;
    const KinematicModeld km;
    const DynamicModeld dm(dr.model);
    for (const double y : lateral) {
      INFO("robot " << robot << " |v| " << kr.max_speed << " |w| " << kr.max_turn_rate << " T "
                    << kr.control_period << " m " << dr.model.mass << " I " << dr.model.inertia
                    << " y " << y);
      SampledSimulationOptionsd options;
      options.control_period = kr.control_period;
      options.duration = 40 + 2 * kPi / kr.max_turn_rate + 4 * std::abs(y) / kr.max_speed;
      ControlLoop<PracticalKinematicControllerd> k(tune_practical(kr),
                                                   practical_loop_params<double>());
      const Posed end_k = run_sampled(km, k, Posed(0, y, 0), options, detail::PerfectMeasurement{},
                                      detail::IdealActuator{}, [](const auto&) {});
      CHECK(k.goal_reached());
      CHECK(std::hypot(end_k[0], end_k[1]) <= 0.01);
      CHECK(std::abs(wrap_angle(end_k[2])) <= kPi / 180);
      DynamicStated start = DynamicStated::Zero();
      start[1] = y;
      ControlLoop<PracticalDynamicControllerd> d(tune_practical(dr),
                                                 practical_loop_params<double>());
      options.duration += 20;
      const DynamicStated end_d = run_sampled(dm, d, start, options, detail::PerfectMeasurement{},
                                              detail::IdealActuator{}, [](const auto&) {});
      CHECK(d.goal_reached());
      CHECK(std::hypot(end_d[0], end_d[1]) <= 0.01);
      CHECK(std::abs(wrap_angle(end_d[2])) <= kPi / 180);
    }
  }
}

TEST_CASE("practical dynamic stopping state is where braking brings the robot to rest",
          "[practical][rest]") {
  // A robot at the edge of the tuner's range (N/I = 0.23 rad/s², F/m = 2.1 m/s²): stop() run
  // on the model at the control period, RK4 at 1 ms, until at rest; the predicted rest pose
  // against where it stopped, from the speeds the goal latch accepts (|v|, |ω| ≤ 0.03) and from
  // full speed or turn rate alone (the prediction is along the heading: the turn while braking
  // is what it leaves out). Kinematic and paper controllers: the state itself.
  DynamicRobotd robot;
  robot.model.mass = 10.2;
  robot.model.inertia = 1.23;
  robot.max_force = 21.3;
  robot.max_torque = 0.279;
  robot.max_speed = 0.682;
  robot.max_turn_rate = 5.97;
  const PracticalDynamicParamsd p = tune_practical(robot);
  const PracticalDynamicControllerd c(p);
  const DynamicModeld model(p.model);
  for (const auto& [v, w] : std::vector<std::pair<double, double>>{
           {0.03, 0.03}, {-0.02, 0.01}, {0.03, -0.03}, {0.5, 0}, {-0.682, 0}, {0, 5.97}, {0, 0}}) {
    DynamicStated s;
    s << 0.1, -0.2, 0.3, v, w;
    const DynamicStated predicted = c.stopping_state(s);
    INFO("v " << v << " w " << w << " predicted " << predicted.transpose());
    CHECK(predicted.tail<2>() == s.tail<2>());
    for (int k = 0; k < 200 * 100; ++k) {  // 200 s at 100 Hz
      const Wrenchd f = c.stop(s);
      for (int i = 0; i < 10; ++i) {
        s = rk4_step([&](double, const DynamicStated& x) { return model.derivative(x, f); }, 0.0, s,
                     1e-3);
      }
    }
    CHECK(std::abs(s[3]) <= 1e-9);
    CHECK(std::abs(s[4]) <= 1e-9);
    // The sampled brake lags the continuous one it is predicted by by at most a period's
    // worth: |v| T and |ω| T.
    CHECK(std::hypot(s[0] - predicted[0], s[1] - predicted[1]) <= std::abs(v) * 0.01 + 1e-9);
    CHECK(std::abs(s[2] - predicted[2]) <= std::abs(w) * 0.01 + 1e-9);
  }
  const Posed pose(0.1, -0.2, 0.3);
  CHECK(PracticalKinematicControllerd().stopping_state(pose) == pose);
  DynamicStated moving;
  moving << 0.1, -0.2, 0.3, 0.5, 0.2;
  CHECK(DynamicControllerd().stopping_state(moving) == moving);
  // In the loop: lateral offsets on this robot end within the tolerance after the stop. The
  // first four are the starts of `compare --starts lateral --seed 3 --samples 40` (this robot,
  // 100 Hz) that ended 0.1-0.7 mm outside it when the latch judged the measured state.
  for (const double y : {-0.0213724321, 0.267658752, -0.313521499, -0.0183206425, 0.5, -0.9}) {
    ControlLoop<PracticalDynamicControllerd> loop(p, practical_loop_params<double>());
    SampledSimulationOptionsd options;
    options.duration = 80;
    DynamicStated start = DynamicStated::Zero();
    start[1] = y;
    const DynamicStated end = run_sampled(model, loop, start, options, detail::PerfectMeasurement{},
                                          detail::IdealActuator{}, [](const auto&) {});
    INFO("y " << y << " end " << end.transpose());
    CHECK(loop.goal_reached());
    CHECK(std::hypot(end[0], end[1]) <= 0.01);
    CHECK(std::abs(wrap_angle(end[2])) <= kPi / 180);
  }
}

namespace {

// A dynamic practical run with the safety guard on, a plant whose force and/or torque channel
// is reversed, and the controller's m, I a factor off the plant's. Returns whether the guard
// tripped, and checks after the trip: |v| and |ω| grow by at most one control period of the
// largest force and torque, and over the last 10 s they do not grow at all.
struct FaultRun {
  bool tripped = false;
  double speed_growth = 0, turn_growth = 0;  // max after the trip, over the value at the trip
  double late_speed_growth = 0, late_turn_growth = 0;  // over the last 10 s
  double final_speed = 0, final_turn = 0;
};

FaultRun fault_run(double force_sign, double torque_sign, double model_factor) {
  const DynamicModeld plant;                                         // m 10, I 15
  PracticalDynamicParamsd params = tune_practical(DynamicRobotd{});  // the plant's robot
  params.model.mass *= model_factor;  // the controller's estimate, a factor off
  params.model.inertia *= model_factor;
  ControlLoopParamsd lp = practical_loop_params<double>();
  lp.safety = SafetyGuardd{};
  ControlLoop<PracticalDynamicControllerd> loop(params, lp);
  SampledSimulationOptionsd options;
  options.duration = 60;
  const auto actuate = [&](double, const DynamicStated&, const Wrenchd& c) {
    return Wrenchd(force_sign * c[0], torque_sign * c[1]);
  };
  FaultRun f;
  double v_trip = 0, w_trip = 0, v_late = -1, w_late = -1;
  DynamicStated start = DynamicStated::Zero();
  start << 3, -2, 0.4, 0, 0;
  const DynamicStated end = run_sampled(
      plant, loop, start, options, detail::PerfectMeasurement{}, actuate, [&](const auto& r) {
        const double v = std::abs(r.state[3]), w = std::abs(r.state[4]);
        if (r.status == LoopStatus::kSafetyStop && !f.tripped) {
          f.tripped = true;
          v_trip = v;
          w_trip = w;
        }
        if (f.tripped) {
          f.speed_growth = std::max(f.speed_growth, v - v_trip);
          f.turn_growth = std::max(f.turn_growth, w - w_trip);
        }
        if (r.t >= options.duration - 10) {
          if (v_late < 0) {
            v_late = v;
            w_late = w;
          }
          f.late_speed_growth = std::max(f.late_speed_growth, v - v_late);
          f.late_turn_growth = std::max(f.late_turn_growth, w - w_late);
        }
      });
  f.final_speed = std::abs(end[3]);
  f.final_turn = std::abs(end[4]);
  return f;
}

}  // namespace

TEST_CASE("safety stop never adds energy under reversed channels or a model ten times off",
          "[practical][rest]") {
  // One control period (10 ms) of the largest force and torque, |F|/m T and |N|/I T.
  const double dv = 20.0 / 10 * 0.01, dw = 20.0 / 15 * 0.01;
  for (const auto& [fs, ts, factor] : std::vector<std::tuple<double, double, double>>{
           {-1, 1, 1}, {1, -1, 1}, {-1, -1, 1}, {-1, -1, 10}, {-1, 1, 0.1}}) {
    INFO("force sign " << fs << " torque sign " << ts << " model factor " << factor);
    const FaultRun f = fault_run(fs, ts, factor);
    CHECK(f.tripped);
    CHECK(f.speed_growth <= dv + 1e-9);
    CHECK(f.turn_growth <= dw + 1e-9);
    CHECK(f.late_speed_growth <= 1e-12);
    CHECK(f.late_turn_growth <= 1e-12);
  }
  // Wired right, a model ten times off in either direction: the guard may or may not trip; the
  // run ends at rest either way (at the goal, or braked by the guard).
  for (const double factor : {10.0, 0.1}) {
    INFO("model factor " << factor);
    const FaultRun f = fault_run(1, 1, factor);
    CHECK(f.late_speed_growth <= 1e-12);
    CHECK(f.final_speed <= 0.01);
    CHECK(f.final_turn <= 0.01);
  }
}

TEST_CASE("safety brake halves a channel that overshoots and releases one that pushes wrong",
          "[practical][rest]") {
  // Hand-driven updates: the guard trips on the heading bound; then the measured response tells
  // the brake what each channel does.
  ControlLoopParamsd lp;
  lp.safety = SafetyGuardd{};
  lp.safety->max_heading_change = 0.5;
  PracticalDynamicParamsd p;
  p.max_force = 1e3;  // no clamping: F = −m b v exactly
  p.max_torque = 1e3;
  ControlLoop<PracticalDynamicControllerd> loop(p, lp);
  const double mb = p.model.mass * p.speed_bandwidth, ib = p.model.inertia * p.turn_bandwidth;
  DynamicStated s;
  s << 1, 0, 0, 0.5, 0.4;
  loop.update(0, s);
  s[2] = 1.0;  // tripped
  Wrenchd c = loop.update(0.01, s).command;
  REQUIRE(loop.safety_stopped());
  CHECK(c[0] == Approx(-mb * 0.5).epsilon(1e-12));
  CHECK(c[1] == Approx(-ib * 0.4).epsilon(1e-12));
  // v grew with its sign (the force channel pushes the wrong way): released. ω overshot to
  // −0.6: its braking halved.
  s[3] = 0.7;
  s[4] = -0.6;
  c = loop.update(0.02, s).command;
  CHECK(c[0] == 0);
  CHECK(c[1] == Approx(ib * 0.6 / 2).epsilon(1e-12));
  // Shrinking speeds keep the gains; the released channel stays released.
  s[3] = 0.7;
  s[4] = -0.3;
  c = loop.update(0.03, s).command;
  CHECK(c[0] == 0);
  CHECK(c[1] == Approx(ib * 0.3 / 2).epsilon(1e-12));
  // reset() forgets it all.
  loop.reset();
  s << 1, 0, 0, 0.5, 0.4;
  loop.update(0, s);
  s[2] = 1.0;
  c = loop.update(0.01, s).command;
  CHECK(c[0] == Approx(-mb * 0.5).epsilon(1e-12));
}

TEST_CASE("escape turns on the spot to the line through the goal when that is cheaper",
          "[practical][rest]") {
  // A far start facing across the goal (the goal 47 m to its right): the exit point of the plain
  // escape is 50 m from the goal (r must grow to |x3| / η_e), so the robot turns first, v = 0.
  PracticalKinematicParamsd p = tune_practical(KinematicRobotd{});
  const PracticalKinematicControllerd k(p);
  const Posed far(46.7, 6.2, -1.49);
  const auto out = k.compute(far);
  REQUIRE(out.law == Law::kSingularity);
  CHECK(std::abs(out.input[0]) <= 1e-12);
  CHECK(out.input[1] != 0);
  // The two lines: facing the goal (bearing atan2(−6.2, −46.7)) or facing away; only the one
  // facing away has |x1| d / r < η_e there (x1 = 0.13), so the turn is positive, to it.
  const double away = std::atan2(-6.2, -46.7) + kPi;
  CHECK(EscapeLawd::turn_to_line(p.singularity, to_integrator(far)) ==
        Approx(wrap_angle(away - (-1.49))).epsilon(1e-12));
  CHECK(out.input[1] > 0);
  // The goal straight along the robot's y axis (x = 0): the lines are ±π/2, both with
  // |η| = (π/2) 30 / √(π²/4 + 900) < η_e; the nearer turn is π/2 − 0.3.
  const Posed beside(0, 30, 0.3);
  CHECK(EscapeLawd::turn_to_line(p.singularity, to_integrator(beside)) ==
        Approx(kPi / 2 - 0.3).epsilon(1e-12));
  // The exit's distance: between the positions of x and of the exit point's pose (θ = p1,
  // x2 = p2, x3 kept), by the library's inverse transform.
  for (const Posed& pose : {far, beside, Posed(-3, 2, 2.2)}) {
    const IntegratorStated xs = to_integrator(pose);
    const Eigen::Vector2d e = EscapeLawd::exit_point(p.singularity, xs);
    const Posed exit = pose_from_integrator(IntegratorStated(e[0], e[1], xs[2]));
    CHECK(EscapeLawd::exit_distance(p.singularity, xs) ==
          Approx(std::hypot(exit[0] - pose[0], exit[1] - pose[1])).epsilon(1e-9));
  }
  // At the goal's position there is no line: no turn.
  CHECK(EscapeLawd::turn_to_line(p.singularity, to_integrator(Posed(0, 0, 2.0))) == 0);
  // Closed loop: the position does not move until law (6) takes over, and the run reaches.
  ControlLoop<PracticalKinematicControllerd> loop(p, practical_loop_params<double>());
  SampledSimulationOptionsd options;
  options.duration = 120;
  double moved_while_turning = 0;
  bool turning = true;
  const Posed end = run_sampled(
      KinematicModeld{}, loop, far, options, detail::PerfectMeasurement{}, detail::IdealActuator{},
      [&](const auto& r) {
        turning = turning && r.law == Law::kSingularity;
        if (turning) {
          moved_while_turning =
              std::max(moved_while_turning, std::hypot(r.state[0] - far[0], r.state[1] - far[1]));
        }
      });
  CHECK(moved_while_turning <= 1e-9);
  CHECK(loop.goal_reached());
  CHECK(loop.switch_count() == 1);
  CHECK(std::hypot(end[0], end[1]) <= 0.01);
  // turn_length = 0 is the plain escape law; a negative one is refused, naming the field.
  p.singularity.turn_length = 0;
  const IntegratorStated x = to_integrator(far);
  const IntegratorInputd plain = EscapeLawd::evaluate(p.singularity, x);
  // The plain escape: ṙ = k_e (ρ − r), ρ = |x3| / η_e (section 10), from u by ṙ = u·x̂.
  const double r = std::hypot(x[0], x[1]);
  CHECK((x[0] * plain[0] + x[1] * plain[1]) / r ==
        Approx(p.singularity.rate * (std::abs(x[2]) / p.singularity.eta_exit - r)).epsilon(1e-9));
  CHECK(std::abs(plain[1] + (x[0] * x[1] - x[2]) / 2 * plain[0]) > 1);  // it drives: v ≠ 0
  p.singularity.turn_length = -0.5;
  CHECK_THROWS_WITH(PracticalKinematicControllerd(p),
                    Catch::Contains("EscapeGains::turn_length = -0.5"));
  // The tuner's L is the robot's v_max / ω_max.
  KinematicRobotd slow;
  slow.max_speed = 0.22;
  slow.max_turn_rate = 2.84;
  CHECK(tune_practical(slow).singularity.turn_length == 0.22 / 2.84);
}

TEST_CASE("practical mode reaches far starts on seeded robots from the range",
          "[practical][rest]") {
  // 20-50 m, any heading: reached, within 1 turn of winding and an excursion of at most 1.10
  // (the comparison's target; driving first, the robot does not bend out on the way).
  auto gen = test_support::rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 12; ++i) {
    KinematicRobotd kr;
    kr.max_speed = 0.5 + 1.5 * unit(gen);
    kr.max_turn_rate = 0.5 + 3.5 * unit(gen);
    kr.control_period = i % 2 == 0 ? 0.01 : 0.05;
    const double d = std::sqrt(400 + 2100 * unit(gen)), b = 2 * kPi * unit(gen);
    const Posed start(d * std::cos(b), d * std::sin(b), wrap_angle(2 * kPi * unit(gen)));
    INFO("robot |v| " << kr.max_speed << " |w| " << kr.max_turn_rate << " start "
                      << start.transpose());
    ControlLoop<PracticalKinematicControllerd> loop(tune_practical(kr),
                                                    practical_loop_params<double>());
    SampledSimulationOptionsd options;
    options.control_period = kr.control_period;
    options.duration = 3 * (d / kr.max_speed + 2 * kPi / kr.max_turn_rate) + 20;
    double excursion = 0, winding = 0;
    const Posed end =
        run_sampled(KinematicModeld{}, loop, start, options, detail::PerfectMeasurement{},
                    detail::IdealActuator{}, [&](const auto& r) {
                      excursion = std::max(excursion, std::hypot(r.state[0], r.state[1]) / d);
                      winding = std::max(winding, std::abs(r.state[2] - start[2]) / (2 * kPi));
                    });
    CHECK(loop.goal_reached());
    CHECK(std::hypot(end[0], end[1]) <= 0.01);
    CHECK(excursion <= 1.10);
    CHECK(winding <= 1.0);
  }
}

TEST_CASE("escape law is its documented rule on a grid of states", "[practical][rest]") {
  // The rule (practical_laws.hpp, section 10), evaluated here from the law's public parts: turn
  // first (u = k_e Δ (1, −z3)) iff Δ ≠ 0 and |Δ| L < exit distance + L |p1 − x1|; else
  // ṙ = u·x̂ = k_e (ρ − r) and ẋ3 = x1 u2 − x2 u1 = k_e (x1 p2 − x2 p1), or u = k_e p on D∞.
  EscapeGainsd g;
  g.rate = 3.5;
  g.eta_exit = 1.7;
  g.max_heading_change = 1.2;
  g.turn_length = 0.6;
  long turned = 0, plain = 0;
  const std::vector<double> x1s = {-3.0, -1.1, -0.2, 0.0, 0.4, 2.5},
                            x2s = {-4.0, -0.7, 0.0, 0.3, 1.9},
                            x3s = {-9.0, -2.2, -0.05, 0.6, 3.1, 12.0};
  for (double x1 : x1s) {
    for (double x2 : x2s) {
      for (double x3 : x3s) {
        const IntegratorStated x(x1, x2, x3);
        INFO("x = " << x.transpose());
        const IntegratorInputd u = EscapeLawd::evaluate(g, x);
        const Eigen::Vector2d p = EscapeLawd::exit_point(g, x);
        const double delta = EscapeLawd::turn_to_line(g, x);
        const bool turn_first =
            delta != 0 && std::abs(delta) * g.turn_length <
                              EscapeLawd::exit_distance(g, x) + g.turn_length * std::abs(p[0] - x1);
        if (turn_first) {
          ++turned;
          const double z3 = (x1 * x2 - x3) / 2;
          CHECK(u[0] == Approx(g.rate * delta).epsilon(1e-12));
          CHECK(u[1] == Approx(-z3 * g.rate * delta).epsilon(1e-12));
          continue;
        }
        ++plain;
        const double r = std::hypot(x1, x2);
        if (r == 0) {
          CHECK(u[0] == Approx(g.rate * p[0]).epsilon(1e-12));
          CHECK(u[1] == Approx(g.rate * p[1]).epsilon(1e-12));
          continue;
        }
        const double rho = std::hypot(p[0], p[1]);
        CHECK((x1 * u[0] + x2 * u[1]) / r ==
              Approx(g.rate * (rho - r)).epsilon(1e-9).margin(1e-12));
        CHECK(x1 * u[1] - x2 * u[0] ==
              Approx(g.rate * (x1 * p[1] - x2 * p[0])).epsilon(1e-9).margin(1e-12));
      }
    }
  }
  // Both branches are exercised.
  CHECK(turned >= 10);
  CHECK(plain >= 10);

  // Δ's tie: the goal straight beside the robot (pose (0, −2, 0): the lines are ±π/2 away) is
  // broken towards facing the goal, the first of the two lines.
  const IntegratorStated beside = to_integrator(Posed(0, -2, 0));
  const double towards_goal = std::atan2(2.0, 0.0);  // the bearing of the goal from (0, −2)
  CHECK(EscapeLawd::turn_to_line(g, beside) == Approx(towards_goal).epsilon(1e-12));
}

TEST_CASE("floored switch is inclusive at the threshold", "[practical][rest]") {
  // |x3| = η̄ √(r² + r_f²) exactly (all values exact in binary): the escape, as for the paper's
  // switch (|η| ≥ η̄ selects law (7)); just below it, law (6).
  CHECK(select_law_floored(IntegratorStated(0.0, 0.0, 2.0), 4.0, 0.5) == Law::kSingularity);
  CHECK(select_law_floored(IntegratorStated(0.0, 0.0, -2.0), 4.0, 0.5) == Law::kSingularity);
  CHECK(select_law_floored(IntegratorStated(0.0, 0.0, 1.9999), 4.0, 0.5) == Law::kInvariant);
  CHECK(select_law_floored(IntegratorStated(0.3, 0.4, 4.0 * std::sqrt(0.5)), 4.0, 0.5) ==
        Law::kSingularity);
  CHECK(select_law_floored(IntegratorStated(0.0, 0.0, 0.0), 4.0, 0.0) == Law::kInvariant);
}
