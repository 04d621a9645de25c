// ControlLoop, simulate_sampled() and the recorded trajectory: limits on every command, each bound
// of the goal tolerance and its documented defaults (1 cm, 1 degree, 0.01 m/s, 0.01 rad/s), the
// measurement callback, the zero-order hold against the exact arc of a constant (v, omega), and
// switch counts and times of a trajectory built by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180;
}  // namespace

TEST_CASE("control loop applies its limits to every command", "[loop]") {
  const Posed far(6.0, -4.0, 2.5);
  const KinematicControllerd controller;
  const Velocityd raw = controller(far);
  const VelocityLimitsd limits{0.3, 0.2, LimitMode::kClamp};
  REQUIRE(std::abs(raw[0]) > 0.3);
  REQUIRE(std::abs(raw[1]) > 0.2);
  ControlLoop<KinematicControllerd> loop({}, {}, limits);
  const auto out = loop.update(0.0, far);
  CHECK(out.command == limit(raw, limits));
  CHECK(std::abs(out.command[0]) == 0.3);
  CHECK(std::abs(out.command[1]) == 0.2);
  CHECK(loop.command() == out.command);
  // Without limits the loop passes the controller's command through.
  ControlLoop<KinematicControllerd> free_loop;
  CHECK(free_loop.update(0.0, far).command == raw);

  // The dynamic loop with wrench limits, keeping the direction.
  DynamicStated s;
  s << 5.0, 3.0, -1.0, 0.5, 0.2;
  const Wrenchd raw_wrench = DynamicControllerd{}(s);
  const WrenchLimitsd wrench_limits{0.5, 0.25, LimitMode::kPreserveDirection};
  ControlLoop<DynamicControllerd> dynamic_loop({}, {}, wrench_limits);
  const Wrenchd w = dynamic_loop.update(0.0, s).command;
  CHECK((w - limit(raw_wrench, wrench_limits)).norm() < 1e-15);
  CHECK(w.cwiseAbs().maxCoeff() > 0.2);
  CHECK(std::abs(w[0]) <= 0.5);
  CHECK(std::abs(w[1]) <= 0.25);
}

TEST_CASE("goal tolerance defaults are one centimetre one degree and 0.01 in v and omega",
          "[loop]") {
  const GoalTolerance<double> tol;
  CHECK(tol.position == 0.01);
  CHECK(tol.heading == Approx(kDegree).epsilon(1e-15));
  CHECK(tol.speed == 0.01);
  CHECK(tol.turn_rate == 0.01);
}

TEST_CASE("goal is reached only when position heading speed and turn rate are all within",
          "[loop]") {
  // Goal (1, 2, 0.5); each probe is off in one quantity, just inside or just outside its bound.
  const Posed goal(1.0, 2.0, 0.5);
  const auto reached = [&](double dx, double dy, double dtheta, double v, double omega) {
    ControlLoop<DynamicControllerd> loop;
    REQUIRE(loop.set_goal(goal));
    DynamicStated s;
    // Offsets in the goal's frame, rotated into the world frame.
    const double c = std::cos(goal[2]), sn = std::sin(goal[2]);
    s << goal[0] + c * dx - sn * dy, goal[1] + sn * dx + c * dy, goal[2] + dtheta, v, omega;
    const auto out = loop.update(0.0, s);
    CHECK(loop.goal_reached() == (out.status == LoopStatus::kGoalReached));
    return out.status == LoopStatus::kGoalReached;
  };
  CHECK(reached(0, 0, 0, 0, 0));
  CHECK(reached(0.0099, 0, 0, 0, 0));
  CHECK_FALSE(reached(0.0101, 0, 0, 0, 0));
  CHECK(reached(0.006, -0.0079, 0, 0, 0));  // 0.99 cm along a diagonal
  CHECK_FALSE(reached(0.006, -0.0081, 0, 0, 0));
  CHECK(reached(0, 0, 0.99 * kDegree, 0, 0));
  CHECK_FALSE(reached(0, 0, 1.01 * kDegree, 0, 0));
  CHECK_FALSE(reached(0, 0, -1.01 * kDegree, 0, 0));
  CHECK(reached(0, 0, 2 * kPi + 0.5 * kDegree, 0, 0));  // the heading is wrapped
  CHECK(reached(0, 0, 0, 0.0099, 0));
  CHECK_FALSE(reached(0, 0, 0, 0.0101, 0));
  CHECK_FALSE(reached(0, 0, 0, -0.0101, 0));
  CHECK(reached(0, 0, 0, 0, -0.0099));
  CHECK_FALSE(reached(0, 0, 0, 0, 0.0101));
  CHECK_FALSE(reached(0, 0, 0, 0, -0.0101));

  // A kinematic loop has no velocities to test; custom bounds replace the defaults.
  ControlLoopParams<double> params;
  params.tolerance.position = 0.1;
  params.tolerance.heading = 0.2;
  ControlLoop<KinematicControllerd> kinematic({}, params);
  CHECK(kinematic.update(0.0, Posed(0.09, 0.0, 0.19)).status == LoopStatus::kGoalReached);
  kinematic.reset();
  CHECK(kinematic.update(0.0, Posed(0.0, 0.11, 0.0)).status == LoopStatus::kRunning);
  kinematic.reset();
  CHECK(kinematic.update(0.0, Posed(0.0, 0.0, -0.21)).status == LoopStatus::kRunning);
  CHECK_FALSE(kinematic.goal_reached());
}

TEST_CASE("simulate sampled feeds the loop what measure returns", "[sampled]") {
  // The loop sees measure(t, state); the records keep the true state.
  ControlLoop<KinematicControllerd> loop;
  const Posed start(2.0, -1.0, 0.3);
  int calls = 0;
  const auto records = simulate_sampled(KinematicModeld{}, loop, start, {0.1, 0.01, 1.0},
                                        [&](double t, const Posed& s) {
                                          CHECK(t == Approx(0.1 * calls).margin(1e-12));
                                          ++calls;
                                          return Posed(s + Posed(0.5, 0.0, 0.0));
                                        });
  CHECK(calls == 10);
  REQUIRE(records.size() == 10);
  CHECK(records[0].state == start);
  const KinematicControllerd controller;
  CHECK(records[0].command == controller(start + Posed(0.5, 0.0, 0.0)));
  CHECK(records[0].command != controller(start));
  // A measurement that is never finite: every update commands zero, and the robot stays put.
  ControlLoop<KinematicControllerd> blind;
  const auto stuck =
      simulate_sampled(KinematicModeld{}, blind, start, {0.1, 0.01, 1.0}, [](double, const Posed&) {
        return Posed::Constant(std::numeric_limits<double>::quiet_NaN());
      });
  for (const auto& r : stuck) {
    CHECK(r.status == LoopStatus::kInvalidMeasurement);
    CHECK(r.command == Velocityd::Zero());
    CHECK(r.state == start);
  }
}

TEST_CASE("simulate sampled holds each command over its period along the exact arc", "[sampled]") {
  // Between updates the kinematic robot drives a constant (v, omega): the arc
  // x = x0 + v/w (sin(th0 + w T) - sin th0), y = y0 - v/w (cos(th0 + w T) - cos th0).
  ControlLoop<KinematicControllerd> loop;
  const Posed start(3.0, 1.0, -0.4);
  const double period = 0.05;
  const auto records = simulate_sampled(KinematicModeld{}, loop, start, {period, 0.005, 0.5});
  REQUIRE(records.size() == 10);
  for (std::size_t k = 0; k + 1 < records.size(); ++k) {
    INFO("update " << k);
    CHECK(records[k].t == Approx(period * static_cast<double>(k)).margin(1e-15));
    const Posed& p = records[k].state;
    const double v = records[k].command[0], w = records[k].command[1];
    REQUIRE(std::abs(w) > 1e-3);
    const Posed exact(p[0] + v / w * (std::sin(p[2] + w * period) - std::sin(p[2])),
                      p[1] - v / w * (std::cos(p[2] + w * period) - std::cos(p[2])),
                      p[2] + w * period);
    CHECK((records[k + 1].state - exact).norm() < 1e-11);
  }
}

TEST_CASE("simulate records every step at k dt and the final state's command", "[simulation]") {
  const KinematicControllerd controller;
  const Posed start(1.0, 1.0, 0.2);
  const auto run = simulate(KinematicModeld{}, controller, start, {0.01, 0.5});
  REQUIRE(run.samples.size() == 51);
  CHECK(run.samples.front().state == start);
  CHECK(run.samples.front().input == controller(start));
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    CHECK(run.samples[k].t == 0.01 * static_cast<double>(k));
  }
  const auto& last = run.samples.back();
  CHECK(last.input == controller(last.state));
  CHECK(last.law == controller.compute(last.state).law);
  // Each step advances the state by the held law's RK4 step.
  const auto step = closed_loop_step(KinematicModeld{}, controller, start, 0.0, 0.01);
  CHECK(run.samples[1].state == step.next);
}

TEST_CASE("trajectory counts law changes and reports their times", "[simulation]") {
  Trajectory<Posed, Velocityd> run;
  const Law sequence[] = {Law::kSingularity, Law::kSingularity, Law::kInvariant,
                          Law::kInvariant,   Law::kSingularity, Law::kInvariant};
  for (int k = 0; k < 6; ++k) {
    run.samples.push_back({0.5 * k, Posed::Zero(), Velocityd::Zero(), sequence[k]});
  }
  CHECK(run.switch_count() == 3);
  CHECK(run.switch_times() == std::vector<double>{1.0, 2.0, 2.5});
  Trajectory<Posed, Velocityd> steady;
  for (int k = 0; k < 4; ++k) {
    steady.samples.push_back({0.5 * k, Posed::Zero(), Velocityd::Zero(), Law::kInvariant});
  }
  CHECK(steady.switch_count() == 0);
  CHECK(steady.switch_times().empty());
  // A change between the first two samples counts too.
  Trajectory<Posed, Velocityd> early;
  for (const Law law : {Law::kSingularity, Law::kInvariant, Law::kInvariant}) {
    early.samples.push_back(
        {0.5 * static_cast<double>(early.samples.size()), Posed::Zero(), Velocityd::Zero(), law});
  }
  CHECK(early.switch_count() == 1);
  CHECK(early.switch_times() == std::vector<double>{0.5});
}

TEST_CASE("the loop's law switches are logged at the update times", "[loop]") {
  // Alternating |eta| 2.9 / 3.1 around eta_bar = 3 at r = 1: a switch at every update after the
  // first, each logged at that update's time.
  ControlLoop<KinematicControllerd> loop;
  for (int k = 0; k < 6; ++k) {
    const IntegratorStated x(0.6, 0.8, k % 2 == 0 ? 2.9 : 3.1);
    loop.update(0.25 * k, pose_from_integrator(x));
  }
  CHECK(loop.switch_count() == 5);
  REQUIRE(loop.switch_log().size() == 5);
  for (int i = 0; i < 5; ++i) CHECK(loop.switch_log()[i] == 0.25 * (i + 1));
  CHECK(loop.law() == Law::kSingularity);
}

TEST_CASE("goal tolerance bounds are inclusive", "[loop]") {
  // Every quantity exactly at its bound (binary fractions, so no rounding): reached; one step
  // beyond any of them: not.
  ControlLoopParams<double> params;
  params.tolerance = {0.5, 0.25, 0.125, 0.0625};
  const auto status = [&](double x, double y, double theta, double v, double omega) {
    ControlLoop<DynamicControllerd> loop({}, params);
    DynamicStated s;
    s << x, y, theta, v, omega;
    return loop.update(0.0, s).status;
  };
  CHECK(status(0.5, 0, 0.25, 0.125, 0.0625) == LoopStatus::kGoalReached);
  CHECK(status(0, -0.5, -0.25, -0.125, -0.0625) == LoopStatus::kGoalReached);
  CHECK(status(std::nextafter(0.5, 1.0), 0, 0, 0, 0) == LoopStatus::kRunning);
  CHECK(status(0, 0, std::nextafter(0.25, 1.0), 0, 0) == LoopStatus::kRunning);
  CHECK(status(0, 0, 0, std::nextafter(0.125, 1.0), 0) == LoopStatus::kRunning);
  CHECK(status(0, 0, 0, 0, std::nextafter(0.0625, 1.0)) == LoopStatus::kRunning);
}

TEST_CASE("reset and set goal return the loop to its state before the first update", "[loop]") {
  // Documented: before the first update the command is zero, the law kSingularity, the status
  // kRunning, no switch logged and the goal not reached.
  const auto fresh = [](const ControlLoop<KinematicControllerd>& loop) {
    CHECK(loop.command() == Velocityd::Zero());
    CHECK(loop.law() == Law::kSingularity);
    CHECK(loop.status() == LoopStatus::kRunning);
    CHECK(loop.switch_count() == 0);
    CHECK(loop.switch_log().size() == 0);
    CHECK_FALSE(loop.goal_reached());
  };
  ControlLoop<KinematicControllerd> loop;
  fresh(loop);
  const auto drive = [&] {  // ends in the invariant law, at the goal, after switches
    for (int k = 0; k < 4; ++k) {
      loop.update(0.1 * k, pose_from_integrator(IntegratorStated(0.6, 0.8, k % 2 ? 3.1 : 2.9)));
    }
    loop.update(1.0, Posed(0.001, 0.0, 0.0));
    REQUIRE(loop.goal_reached());
    REQUIRE(loop.law() == Law::kInvariant);
    REQUIRE(loop.status() == LoopStatus::kGoalReached);
    REQUIRE(loop.switch_count() == 4);  // 2.9, 3.1, 2.9, 3.1, then the goal: four changes
    REQUIRE(loop.command() != Velocityd::Zero());
  };
  drive();
  loop.reset();
  fresh(loop);
  drive();
  REQUIRE(loop.set_goal(Posed(1.0, 0.0, 0.0)));
  fresh(loop);
  CHECK(loop.goal() == Posed(1.0, 0.0, 0.0));
  // The new goal is what the loop drives to: the old goal's pose is 1 m away from it.
  CHECK(loop.update(2.0, Posed(0.001, 0.0, 0.0)).status == LoopStatus::kRunning);
  CHECK_FALSE(loop.goal_reached());
}

TEMPLATE_TEST_CASE("limits turn a NaN input into zero and keep infinities at the bound", "[limits]",
                   float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (const LimitMode mode : {LimitMode::kClamp, LimitMode::kPreserveDirection}) {
    const VelocityLimits<S> limits{S(2), S(3), mode};
    CHECK(limit(Velocity<S>(nan, S(1)), limits) == Velocity<S>(S(0), S(1)));
    CHECK(limit(Velocity<S>(S(1), nan), limits) == Velocity<S>(S(1), S(0)));
    CHECK(limit(Wrench<S>(nan, nan), WrenchLimits<S>{S(5), S(5), mode}) == Wrench<S>::Zero());
    const Velocity<S> big = limit(Velocity<S>(inf, -inf), limits);
    CHECK(big[0] == S(2));
    CHECK(big[1] == S(-3));
  }
  // Direction kept: (4, 1) against |v| <= 2, |w| <= 3 scales both by 1/2.
  const Velocity<S> kept =
      limit(Velocity<S>(S(4), S(1)), VelocityLimits<S>{S(2), S(3), LimitMode::kPreserveDirection});
  CHECK(kept[0] == S(2));
  CHECK(kept[1] == S(0.5));
  // The second bound binds after the first: (4, 6) against (2, 1) scales by 1/6.
  const Velocity<S> both =
      limit(Velocity<S>(S(4), S(6)), VelocityLimits<S>{S(2), S(1), LimitMode::kPreserveDirection});
  CHECK(both[0] == Approx(S(4) / S(6)).epsilon(1e-6));
  CHECK(both[1] == Approx(S(1)).epsilon(1e-6));
}

TEST_CASE("simulate sampled splits each period into round of period over physics dt RK4 steps",
          "[sampled]") {
  // Documented: control_period is split into round(control_period / physics_dt) equal RK4 steps.
  // With T = 0.3 and physics_dt = 0.11 that is 3 steps of 0.1 (not 2 of 0.15, nor of 0.11): the
  // first period must equal three rk4_step() calls of 0.1 under the held command, to the bit.
  ControlLoop<DynamicControllerd> loop;
  DynamicStated start;
  start << 2.0, -1.0, 0.5, 0.4, -0.3;
  const DynamicModeld model;
  const auto records = simulate_sampled(model, loop, start, {0.3, 0.11, 0.6});
  REQUIRE(records.size() == 2);
  const Wrenchd held = records[0].command;
  const auto rhs = [&](double, const DynamicStated& s) { return model.derivative(s, held); };
  DynamicStated manual = start;
  for (int j = 0; j < 3; ++j) manual = rk4_step(rhs, 0.1 * j, manual, 0.1);
  CHECK(records[1].state == manual);
  DynamicStated two = start;
  for (int j = 0; j < 2; ++j) two = rk4_step(rhs, 0.15 * j, two, 0.15);
  CHECK((records[1].state - two).norm() > 1e-9);  // the step count is visible at this size
}

TEST_CASE("simulate and simulate sampled refuse invalid options naming the field", "[simulation]") {
  const auto message = [](auto&& run) {
    try {
      run();
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  ControlLoop<KinematicControllerd> loop;
  const Posed start(1.0, 0.0, 0.0);
  CHECK_THAT(message([&] {
               simulate_sampled(KinematicModeld{}, loop, start, {0.0, 1e-3, 1.0});
             }),
             Catch::Matchers::Contains("SampledSimulationOptions::control_period = 0"));
  CHECK_THAT(message([&] {
               simulate_sampled(KinematicModeld{}, loop, start, {0.01, 0.02, 1.0});
             }),
             Catch::Matchers::Contains("SampledSimulationOptions::physics_dt = 0.02"));
  CHECK_THAT(message([&] {
               simulate(KinematicModeld{}, KinematicControllerd{}, start, {-1, 1});
             }),
             Catch::Matchers::Contains("SimulationOptions::dt = -1"));
  CHECK_THAT(message([&] {
               simulate(KinematicModeld{}, KinematicControllerd{}, start, {0.1, 0});
             }),
             Catch::Matchers::Contains("SimulationOptions::duration = 0"));
}

TEST_CASE("a run shorter than half a step records the start alone", "[simulation]") {
  // round(duration / dt) = 0 steps: one sample, at t = 0, with the start's command.
  const KinematicControllerd controller;
  const Posed start(1.0, 2.0, 0.5);
  const auto run = simulate(KinematicModeld{}, controller, start, {1e-3, 4e-4});
  REQUIRE(run.samples.size() == 1);
  CHECK(run.samples[0].t == 0.0);
  CHECK(run.samples[0].state == start);
  CHECK(run.samples[0].input == controller(start));
  CHECK(run.switch_count() == 0);
}
