// control_loop.hpp: limits on every command, the goal tolerance (each bound, its defaults), the
// switch log, reset and set_goal, non-finite measurements, stop at goal, hysteresis.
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

using test_support::kDegree;
using test_support::kPi;

}  // namespace

TEST_CASE("control loop holds the command and keeps the law switch count and times", "[loop]") {
  ControlLoop<DynamicControllerd> loop;
  DynamicStated s;
  s << 0, 2, 0, 0, 0;
  const auto first = loop.update(0.0, s);
  CHECK(first.law == Law::kSingularity);  // (0, 2, 0) is on the singular set
  CHECK(first.status == LoopStatus::kRunning);
  CHECK(loop.command() == first.command);
  CHECK(loop.switch_count() == 0);
  const auto records = simulate_sampled(DynamicModeld{}, loop, s, {0.01, 1e-3, 40.0});
  // The sampled run matches the continuous one of docs/reproduction.md: one switch, near 1.67 s.
  CHECK(loop.switch_count() == 1);
  REQUIRE(loop.switch_log().size() == 1);
  CHECK(std::abs(loop.switch_log()[0] - 1.67) < 0.02);
  CHECK(loop.goal_reached());
  CHECK(records.back().status == LoopStatus::kGoalReached);
  CHECK(records.back().command.norm() < 0.05);  // the law keeps acting, gently
  // Reset forgets everything; a new goal is then driven to.
  loop.reset();
  CHECK(loop.switch_count() == 0);
  CHECK(!loop.goal_reached());
  REQUIRE(loop.set_goal(Posed(1.0, -1.0, kPi / 2)));
  const auto again =
      simulate_sampled(DynamicModeld{}, loop, records.back().state, {0.01, 1e-3, 60.0});
  CHECK(loop.goal_reached());
  const DynamicStated end = again.back().state;
  CHECK((end.head<2>() - Eigen::Vector2d(1.0, -1.0)).norm() < 0.011);
  CHECK(std::abs(wrap_angle(end[2] - kPi / 2)) < 0.02);
}

TEST_CASE("stop at goal latches a zero command on a kinematic base", "[loop]") {
  ControlLoopParams<double> params;
  params.stop_at_goal = true;
  ControlLoop<KinematicControllerd> loop({}, params);
  REQUIRE(loop.set_goal(Posed(0.5, 0.5, 1.0)));
  const auto records =
      simulate_sampled(KinematicModeld{}, loop, Posed(0, 2, 0), {0.01, 1e-3, 30.0});
  std::size_t first = records.size();
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].status == LoopStatus::kGoalReached) {
      first = i;
      break;
    }
  }
  REQUIRE(first < records.size());
  for (std::size_t i = first; i < records.size(); ++i) {
    CHECK(records[i].status == LoopStatus::kGoalReached);
    CHECK(records[i].command == Velocityd::Zero());
    CHECK(records[i].state == records[first].state);  // a kinematic robot stops dead
  }
  CHECK((records.back().state.head<2>() - Eigen::Vector2d(0.5, 0.5)).norm() <= 0.01);
}

TEST_CASE("control loop gives a zero command and a status for non-finite measurements", "[loop]") {
  ControlLoop<DynamicControllerd> loop;
  DynamicStated s;
  s << 0.5, 1, 0.2, 0.1, 0;
  const auto ok = loop.update(0.0, s);
  REQUIRE(ok.status == LoopStatus::kRunning);
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (int i = 0; i < 5; ++i) {
      DynamicStated m = s;
      m[i] = bad;
      const auto out = loop.update(0.01, m);
      CHECK(out.status == LoopStatus::kInvalidMeasurement);
      CHECK(out.command == Wrenchd::Zero());
    }
    CHECK(loop.update(bad, s).status == LoopStatus::kInvalidMeasurement);
  }
  CHECK_FALSE(loop.set_goal(Posed(0, std::numeric_limits<double>::quiet_NaN(), 0)));
  // A good measurement afterwards resumes control with the law kept.
  const auto resumed = loop.update(0.02, s);
  CHECK(resumed.status == LoopStatus::kRunning);
  CHECK(resumed.command.allFinite());
  CHECK(resumed.law == ok.law);
  CHECK(loop.switch_count() == 0);
}

TEST_CASE("hysteresis off is the paper's rule and on suppresses chatter", "[loop]") {
  // A measurement sequence whose |eta| alternates around eta_bar = 3: 2.9, 3.1, 2.9, ...
  // Without hysteresis every sample switches; with h = 0.5 the invariant law is kept.
  const auto state_with_eta = [](double eta) {
    const IntegratorStated x(0.6, 0.8, eta);  // r = 1, so eta = x3
    return pose_from_integrator(x);
  };
  ControlLoop<KinematicControllerd> plain;
  KinematicControllerParamsd with_h;
  with_h.eta_hysteresis = 0.5;
  ControlLoop<KinematicControllerd> hysteretic(with_h);
  const KinematicControllerd paper;
  for (int k = 0; k < 20; ++k) {
    const Posed pose = state_with_eta(k % 2 == 0 ? 2.9 : 3.1);
    const auto a = plain.update(0.1 * k, pose);
    CHECK(a.law == paper.select_law(pose));  // h = 0: exactly the memoryless rule
    CHECK(a.command == paper(pose));
    hysteretic.update(0.1 * k, pose);
  }
  CHECK(plain.switch_count() == 19);
  CHECK(hysteretic.switch_count() == 0);
  CHECK(hysteretic.law() == Law::kInvariant);
}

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

TEST_CASE("goal tolerance contains is the loop's goal test on poses and dynamic states", "[loop]") {
  const GoalToleranced tol;                       // 1 cm, 1 degree, 0.01 m/s, 0.01 rad/s
  CHECK(tol.contains(Posed(0.006, 0.008, 0.0)));  // exactly 1 cm away: inclusive
  CHECK_FALSE(tol.contains(Posed(0.006, 0.0081, 0.0)));
  CHECK(tol.contains(Posed(0.0, 0.0, -tol.heading)));
  CHECK_FALSE(tol.contains(Posed(0.0, 0.0, 1.01 * tol.heading)));
  CHECK(tol.contains(Posed(0.0, 0.0, 2 * kPi)));  // theta is wrapped first
  CHECK(tol.contains(DynamicStated(0.0, 0.0, 0.0, 0.01, -0.01)));
  CHECK_FALSE(tol.contains(DynamicStated(0.0, 0.0, 0.0, 0.011, 0.0)));
  CHECK_FALSE(tol.contains(DynamicStated(0.0, 0.0, 0.0, 0.0, -0.011)));
  CHECK_FALSE(tol.contains(DynamicStated(0.02, 0.0, 0.0, 0.0, 0.0)));
}
