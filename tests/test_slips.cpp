// The one-line slips people write (issue: "tests that catch the bugs people write"): the right
// type but the wrong variable, the right formula in the wrong frame, a flag that does not stay
// set. Each test states the behaviour against an independent truth (a hand computation or the
// documented rule) with parameters that all differ from each other, so a swap cannot pass; each
// was run against its hand-applied bug and failed there.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_laws.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/transforms.hpp"

using namespace unicycle_control;

namespace {

using test_support::kPi;

}  // namespace

TEST_CASE("select_law with the previous law applies the hysteresis threshold", "[slips]") {
  // η̄ = 3, h = 1.25 (distinct, so that swapping them shows): at |η| = 3.5 the memoryless rule
  // and a previous singularity law give the singularity law; a previous invariant law keeps the
  // invariant one (3.5 < η̄ + h = 4.25); at |η| = 4.5 every rule leaves it.
  KinematicControllerParamsd p;
  p.eta_bar = 3;
  p.eta_hysteresis = 1.25;
  const KinematicControllerd k(p);
  const Posed inside = pose_from_integrator(IntegratorStated(0.6, 0.8, 3.5));  // r = 1
  const Posed beyond = pose_from_integrator(IntegratorStated(0.6, -0.8, -4.5));
  CHECK(k.select_law(inside) == Law::kSingularity);
  CHECK(k.select_law(inside, Law::kSingularity) == Law::kSingularity);
  CHECK(k.select_law(inside, Law::kInvariant) == Law::kInvariant);
  CHECK(k.select_law(beyond, Law::kInvariant) == Law::kSingularity);
  // At |η| = 2, above h but below η̄, a previous singularity law gives way to the invariant one:
  // the threshold after the singularity law is η̄, not h.
  const Posed between = pose_from_integrator(IntegratorStated(0.6, 0.8, 2.0));
  CHECK(k.select_law(between, Law::kSingularity) == Law::kInvariant);
  // The same as compute's choice.
  CHECK(k.compute(inside, Law::kInvariant).law == k.select_law(inside, Law::kInvariant));
  // And for a practical controller (floored switch): r_f = 0 here so η is the paper's.
  PracticalKinematicParamsd q;
  q.invariant.noise_floor = 0;
  q.eta_bar = 3;
  q.eta_hysteresis = 1.25;
  q.singularity.eta_exit = 1.5;
  const PracticalKinematicControllerd pk(q);
  CHECK(pk.select_law(inside) == Law::kSingularity);
  CHECK(pk.select_law(inside, Law::kInvariant) == Law::kInvariant);
  CHECK(pk.select_law(beyond, Law::kInvariant) == Law::kSingularity);
  CHECK(pk.select_law(between, Law::kSingularity) == Law::kInvariant);
}

TEST_CASE("safety guard measures the distance from the goal, not the world origin", "[slips]") {
  // Goal at (10, 0); the robot starts 1 m from it, so the bound is 3 x max(1 m, 1 m) = 3 m from
  // the goal: (12.9, 0) is inside, (13.1, 0) outside. Measured from the origin the start would
  // be 11 m away and neither would trip.
  ControlLoopParamsd lp;
  lp.safety = SafetyGuardd{};
  ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
  REQUIRE(loop.set_goal(Posed(10, 0, 0)));
  CHECK(loop.update(0.00, Posed(11, 0, 0)).status != LoopStatus::kSafetyStop);
  CHECK(loop.update(0.01, Posed(12.9, 0, 0)).status != LoopStatus::kSafetyStop);
  CHECK_FALSE(loop.safety_stopped());
  CHECK(loop.update(0.02, Posed(13.1, 0, 0)).status == LoopStatus::kSafetyStop);
  // A goal whose heading is not the world's: the distance is the same in its frame.
  ControlLoop<KinematicControllerd> turned(KinematicControllerParamsd{}, lp);
  REQUIRE(turned.set_goal(Posed(0, 10, kPi / 2)));
  CHECK(turned.update(0.00, Posed(0, 11, kPi / 2)).status != LoopStatus::kSafetyStop);
  CHECK(turned.update(0.01, Posed(0, 12.9, kPi / 2)).status != LoopStatus::kSafetyStop);
  CHECK(turned.update(0.02, Posed(0, 13.1, kPi / 2)).status == LoopStatus::kSafetyStop);
}

TEST_CASE("safety guard counts the heading change continuously, turns adding up", "[slips]") {
  // max_heading_change 2.5 pi: turning on the spot in steps of 1 rad, the guard trips at the
  // first step beyond 2.5 pi = 7.85 rad in total (the 8th), though the wrapped difference from the
  // start heading is never above pi.
  ControlLoopParamsd lp;
  lp.safety = SafetyGuardd{};
  lp.safety->max_heading_change = 2.5 * kPi;
  ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
  int tripped_at = -1;
  for (int k = 0; k <= 12; ++k) {
    const double theta = wrap_angle(0.2 + k * 1.0);  // measured, wrapped as a sensor gives it
    if (loop.update(0.01 * k, Posed(1.5, -0.5, theta)).status == LoopStatus::kSafetyStop &&
        tripped_at < 0) {
      tripped_at = k;
    }
  }
  CHECK(tripped_at == 8);
}

TEST_CASE("goal reached and the stop at the goal stay latched until reset or set_goal", "[slips]") {
  for (const bool stop : {true, false}) {
    INFO("stop_at_goal " << stop);
    ControlLoopParamsd lp;
    lp.stop_at_goal = stop;
    ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
    CHECK(loop.update(0.0, Posed(0.5, 0.3, 0.2)).status == LoopStatus::kRunning);
    CHECK(loop.update(0.01, Posed(0.001, -0.002, 0.003)).status == LoopStatus::kGoalReached);
    CHECK(loop.goal_reached());
    // Pushed away (a bump, a bad measurement): the latch holds.
    const auto away = loop.update(0.02, Posed(0.4, -0.3, 0.5));
    CHECK(loop.goal_reached());
    if (stop) {
      CHECK(away.status == LoopStatus::kGoalReached);
      CHECK(away.command.isZero());  // still the stop, not the law
    } else {
      CHECK(away.status == LoopStatus::kRunning);  // status reports this update
      CHECK(away.command.norm() > 0);
    }
    loop.reset();
    CHECK_FALSE(loop.goal_reached());
    CHECK(loop.update(0.03, Posed(0.4, -0.3, 0.5)).command.norm() > 0);
    loop.update(0.04, Posed(0, 0, 0));
    CHECK(loop.goal_reached());
    REQUIRE(loop.set_goal(Posed(1, 1, 0)));
    CHECK_FALSE(loop.goal_reached());
  }
}

TEST_CASE("the safety guard watches a loop that stopped at its goal on its first update",
          "[slips]") {
  // Started at the goal with stop_at_goal, the loop never runs the controller; the guard still
  // has the run's start, max(0, 1 m) = 1 m, and a robot dragged 3.5 m from the goal (> 3 x 1 m)
  // or turned by more than 2 rad trips it; within both bounds it does not.
  ControlLoopParamsd lp;
  lp.stop_at_goal = true;
  lp.safety = SafetyGuardd{3, 2};
  for (const Posed& dragged : {Posed(3.5, 0, 0), Posed(0, 0, 2.5)}) {
    ControlLoop<KinematicControllerd> loop(KinematicControllerParamsd{}, lp);
    CHECK(loop.update(0.0, Posed(0, 0, 0)).status == LoopStatus::kGoalReached);
    CHECK(loop.update(0.01, Posed(2.9, 0, 1.9)).status == LoopStatus::kGoalReached);
    const auto out = loop.update(0.02, dragged);
    CHECK(out.status == LoopStatus::kSafetyStop);
    CHECK(loop.safety_stopped());
    CHECK(out.command.isZero());
  }
}

TEST_CASE("practical dynamic tracking uses the speed bandwidth on F and the turn bandwidth on N",
          "[slips]") {
  // m 7, I 3, b_v 4, b_w 9 and bounds that do not clamp: F = m b_v (v_ref − v),
  // N = I b_w (w_ref − w).
  PracticalDynamicParamsd p;
  p.model.mass = 7;
  p.model.inertia = 3;
  p.speed_bandwidth = 4;
  p.turn_bandwidth = 9;
  p.max_force = 1e4;
  p.max_torque = 2e4;
  p.braking_fraction = 1;
  const PracticalDynamicControllerd d(p);
  DynamicStated s;
  s << 4, -3, 0.7, 0.5, -0.2;
  const Wrenchd braking = d.stop(s);
  CHECK(braking[0] == Approx(7 * 4 * -0.5).epsilon(1e-12));
  CHECK(braking[1] == Approx(3 * 9 * 0.2).epsilon(1e-12));
  // compute(): the reference is the practical kinematic command (the braking bounds do not bind
  // at 5 m with a = 1e4 / 7), tracked the same way.
  const Velocityd ref = PracticalKinematicControllerd(p.kinematic).compute(Posed(4, -3, 0.7)).input;
  const Wrenchd w = d.compute(s).input;
  CHECK(w[0] == Approx(7 * 4 * (ref[0] - 0.5)).epsilon(1e-12));
  CHECK(w[1] == Approx(3 * 9 * (ref[1] + 0.2)).epsilon(1e-12));
}

TEST_CASE("the tuner carries the robot's own force and torque bounds, model and speeds",
          "[slips]") {
  DynamicRobotd robot;
  robot.model.mass = 13;
  robot.model.inertia = 6;
  robot.max_force = 37;
  robot.max_torque = 23;
  robot.max_speed = 1.7;
  robot.max_turn_rate = 2.9;
  robot.control_period = 0.02;
  const PracticalDynamicParamsd p = tune_practical(robot);
  CHECK(p.max_force == 37);
  CHECK(p.max_torque == 23);
  CHECK(p.model.mass == 13);
  CHECK(p.model.inertia == 6);
  CHECK(p.kinematic.max_speed == 1.7);
  CHECK(p.kinematic.max_turn_rate == 2.9);
  // The documented gains: k1 = min(max(2.9, 1.7), 0.5 / (3 x 0.02)) = 2.9, b = min(5 k1, 0.5 / T).
  CHECK(p.kinematic.invariant.k1 == 2.9);
  CHECK(p.speed_bandwidth == Approx(std::min(5 * 2.9, 0.5 / 0.02)).epsilon(1e-15));
  CHECK(p.turn_bandwidth == p.speed_bandwidth);
}

TEST_CASE("the practical command is scaled into the limits along its direction", "[slips]") {
  // The unscaled (v, w) from the law and the inverse input transform of (4), by hand; then one
  // factor s = min(1, V / |v|, W / |w|). A per-channel clamp would change v / w.
  PracticalKinematicParamsd p;
  p.max_speed = 0.7;
  p.max_turn_rate = 1.3;
  const PracticalKinematicControllerd k(p);
  for (const Posed& pose : {Posed(3, -2, 0.4), Posed(-4, 1, 2.5), Posed(6, 5, -1)}) {
    INFO("pose " << pose.transpose());
    const auto out = k.compute(pose);
    const PowerForm<double> z = to_power_form(pose);
    const IntegratorStated x = to_integrator(pose);
    const IntegratorInputd u = out.law == Law::kInvariant
                                   ? FlooredInvariantLawd::evaluate(p.invariant, x)
                                   : EscapeLawd::evaluate(p.singularity, x);
    const double v = u[1] + z[2] * u[0], w = u[0];  // v = u2 + z3 u1, w = u1
    // (a zero channel does not bind: divide by at least its bound's scale, never by 0)
    const double s =
        std::min({1.0, 0.7 / std::max(std::abs(v), 1e-300), 1.3 / std::max(std::abs(w), 1e-300)});
    REQUIRE(s < 1);  // the limits bind here
    CHECK(out.input[0] == Approx(s * v).epsilon(1e-12));
    CHECK(out.input[1] == Approx(s * w).epsilon(1e-12));
  }
}
