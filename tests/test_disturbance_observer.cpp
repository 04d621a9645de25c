// The practical dynamic controller's disturbance observer (PracticalDynamicParams::
// disturbance_bandwidth): off, it is the proportional controller bit for bit; against a
// constant disturbance it measures it exactly and converges to it geometrically (closed form),
// so the tracking has no error left (proportional alone leaves d / (m b)); the estimate stays
// within |F|, |N|; in a ControlLoop against drag the model lacks the robot settles nearly as
// soon as the frictionless one; braking against Coulomb friction ends where stopping_state() with
// the estimate says.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/transforms.hpp"

using namespace unicycle_control;

namespace {

// m, I, bounds and bandwidths all distinct, so a swapped channel cannot pass unseen.
PracticalDynamicParamsd distinct_params() {
  DynamicRobotd robot;
  robot.model.mass = 12.5;
  robot.model.inertia = 0.8;
  robot.max_force = 30;
  robot.max_torque = 7.5;
  robot.max_speed = 0.8;
  robot.max_turn_rate = 1.7;
  PracticalDynamicParamsd p = tune_practical(robot);
  p.speed_bandwidth = 9;
  p.turn_bandwidth = 6;
  p.disturbance_bandwidth = 6;  // b_ω, the ratio 1 compare --observer uses
  return p;
}

// The dynamic unicycle (1b) with linear drag: what a caster and tyres oppose to the motion and
// the controller's model leaves out.
struct DragModel {
  using State = DynamicStated;
  using Input = Wrenchd;
  DynamicModeld model;
  double force = 0, torque = 0;  // [N s/m], [N m s/rad]
  State derivative(const State& s, const Input& u) const {
    const Input drag(force * s[state_index::kV], torque * s[state_index::kOmega]);
    return model.derivative(s, Input(u - drag));
  }
};

}  // namespace

TEST_CASE("disturbance observer off is the proportional controller", "[practical][observer]") {
  PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  for (const DynamicStated& s :
       {DynamicStated(0.7, -0.4, 0.3, 0.2, -0.5), DynamicStated(0, 0.05, 0, 0, 0),
        DynamicStated(-2, 1, 3, -0.6, 1.2), DynamicStated(0, 0, 0, 0, 0)}) {
    const auto reference = c.reference(s);
    const auto out = c.compute(s);
    CHECK(reference.law == out.law);
    CHECK(c.track(s, reference.input, Wrenchd::Zero()) == out.input);
    for (const Law previous : {Law::kInvariant, Law::kSingularity}) {
      CHECK(c.reference(s, previous).law == c.compute(s, previous).law);
      CHECK(c.track(s, c.reference(s, previous).input, Wrenchd::Zero()) ==
            c.compute(s, previous).input);
    }
    // By hand: F = m b_v (v_ref − v) + F_d, N = I b_ω (ω_ref − ω) + N_d, here unclamped.
    const Wrenchd d(0.3, -0.07);
    const Wrenchd by_hand(p.model.mass * p.speed_bandwidth * (reference.input[0] - s[3]) + d[0],
                          p.model.inertia * p.turn_bandwidth * (reference.input[1] - s[4]) + d[1]);
    if (std::abs(by_hand[0]) < p.max_force && std::abs(by_hand[1]) < p.max_torque) {
      const Wrenchd tracked = c.track(s, reference.input, d);
      CHECK(tracked[0] == Approx(by_hand[0]).margin(1e-12));
      CHECK(tracked[1] == Approx(by_hand[1]).margin(1e-12));
    }
  }
  // A loop with disturbance_bandwidth 0 commands exactly what compute() does.
  p.disturbance_bandwidth = 0;
  ControlLoop<PracticalDynamicControllerd> loop(p);
  const PracticalDynamicControllerd off(p);
  DynamicStated s(1.2, -0.3, 0.4, 0.1, 0.2);
  Law law = Law::kSingularity;
  for (int k = 0; k < 50; ++k) {
    const auto out = loop.update(0.01 * k, s);
    const auto expected = k == 0 ? off.compute(s) : off.compute(s, law);
    CHECK(out.command == expected.input);
    law = expected.law;
    s[0] -= 0.01;
    s[3] += 0.002;
  }
  CHECK(loop.disturbance().wrench == Wrenchd::Zero());
}

TEST_CASE("disturbance observer step is the measured disturbance low-passed at b_d",
          "[practical][observer]") {
  const PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  DisturbanceEstimated e;
  e.wrench = Wrenchd(0.5, -0.25);
  e.speed = Velocityd(0.1, -0.2);
  e.command = Wrenchd(3, -1);
  e.primed = true;
  const DynamicStated s(0, 0, 0, 0.115, -0.22);  // Δv = 0.015 m/s, Δω = −0.02 rad/s in 0.02 s
  const DisturbanceEstimated next = c.observe(e, s, 0.02);
  const double gain = 1 - std::exp(-6 * 0.02);
  const double f_measured = 3 - 12.5 * 0.015 / 0.02, n_measured = -1 - 0.8 * -0.02 / 0.02;
  CHECK(next.wrench[0] == Approx(0.5 + gain * (f_measured - 0.5)).epsilon(1e-12));
  CHECK(next.wrench[1] == Approx(-0.25 + gain * (n_measured + 0.25)).epsilon(1e-12));
  CHECK(next.speed == Velocityd(0.115, -0.22));
  CHECK(next.command == e.command);  // the caller's to set
  // Unprimed, no time, or off: the estimate is kept and the speed recorded.
  DisturbanceEstimated fresh = e;
  fresh.primed = false;
  CHECK(c.observe(fresh, s, 0.02).wrench == e.wrench);
  CHECK(c.observe(fresh, s, 0.02).primed);
  CHECK(c.observe(e, s, 0.0).wrench == e.wrench);
  PracticalDynamicParamsd off = p;
  off.disturbance_bandwidth = 0;
  CHECK(PracticalDynamicControllerd(off).observe(e, s, 0.02).wrench == e.wrench);
  DisturbanceEstimated given = e;  // off keeps even an estimate the caller set beyond |F|, |N|
  given.wrench = Wrenchd(4 * p.max_force, -3 * p.max_torque);
  CHECK(PracticalDynamicControllerd(off).observe(given, s, 0.02).wrench == given.wrench);
  // Within |F| and |N| whatever it measures.
  DisturbanceEstimated huge = e;
  huge.command = Wrenchd(1e6, -1e6);
  for (int k = 0; k < 100; ++k) huge = c.observe(huge, s, 0.02);
  CHECK(huge.wrench[0] == p.max_force);
  CHECK(huge.wrench[1] == -p.max_torque);
}

TEST_CASE("disturbance observer converges to a constant disturbance and removes its error",
          "[practical][observer]") {
  // Each channel: M v̇ = F − d, F held over T. Then M Δv / T = F − d exactly, the observer
  // measures d every update, and d̂_k = d (1 − (1 − g)^k), g = 1 − e^(−b_d T). Proportional
  // tracking alone settles at v_ref − v = d / (M b).
  const PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  const double period = 0.01, d_force = 4.0, d_torque = 1.1;
  const Velocityd reference(0.3, -0.4);
  const double g = 1 - std::exp(-p.disturbance_bandwidth * period);
  const auto run = [&](bool observe, int updates) {
    DynamicStated s = DynamicStated::Zero();
    DisturbanceEstimated e;
    for (int k = 0; k < updates; ++k) {
      if (observe) e = c.observe(e, s, period);
      const Wrenchd u = c.track(s, reference, e.wrench);
      e.command = u;
      s[3] += period * (u[0] - d_force) / p.model.mass;  // exact for a held force
      s[4] += period * (u[1] - d_torque) / p.model.inertia;
    }
    return std::make_pair(s, e);
  };
  for (const int k : {2, 5, 20}) {
    // The first update primes (k − 1 measurements after it).
    const DisturbanceEstimated e = run(true, k).second;
    CHECK(e.wrench[0] == Approx(d_force * (1 - std::pow(1 - g, k - 1))).epsilon(1e-9));
    CHECK(e.wrench[1] == Approx(d_torque * (1 - std::pow(1 - g, k - 1))).epsilon(1e-9));
  }
  const auto [proportional, none] = run(false, 3000);
  CHECK(none.wrench == Wrenchd::Zero());
  CHECK(reference[0] - proportional[3] ==
        Approx(d_force / (p.model.mass * p.speed_bandwidth)).epsilon(1e-6));
  CHECK(reference[1] - proportional[4] ==
        Approx(d_torque / (p.model.inertia * p.turn_bandwidth)).epsilon(1e-6));
  const auto [observed, e] = run(true, 3000);
  CHECK(observed[3] == Approx(reference[0]).margin(1e-9));
  CHECK(observed[4] == Approx(reference[1]).margin(1e-9));
  CHECK(e.wrench[0] == Approx(d_force).epsilon(1e-9));
  CHECK(e.wrench[1] == Approx(d_torque).epsilon(1e-9));
}

TEST_CASE("disturbance observer braking distance against Coulomb friction",
          "[practical][observer]") {
  // M v̇ = −M b v − f sign v from v0: an independent RK4 integration to rest against
  // stopping_state() with d̂ = f sign v0 (and with d̂ against the motion: frictionless).
  const PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  const auto brake = [](double v0, double mass, double b, double f) {
    double v = v0, x = 0;
    const double h = 1e-5;
    while (v * v0 > 0) {
      // Friction opposes v0's direction until the stop (the sign fixed: a smooth ODE to v = 0).
      const auto rhs = [&](double speed) { return -b * speed - f / mass * (v0 > 0 ? 1.0 : -1.0); };
      const double k1 = rhs(v), k2 = rhs(v + h / 2 * k1), k3 = rhs(v + h / 2 * k2),
                   k4 = rhs(v + h * k3);
      const double next = v + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (next * v0 <= 0) {  // the last partial step, linear to v = 0
        x += v / 2 * (h * v / (v - next));
        break;
      }
      x += h / 2 * (v + next);
      v = next;
    }
    return x;
  };
  for (const double v0 : {0.02, -0.015}) {
    const DynamicStated s(0.1, -0.2, 0.3, v0, -1.3 * v0);
    const Wrenchd friction(0.9 * (v0 > 0 ? 1 : -1), 0.2 * (v0 < 0 ? 1 : -1));
    const DynamicStated rest = c.stopping_state(s, friction);
    const double along = brake(v0, p.model.mass, p.speed_bandwidth, 0.9);
    const double turn = brake(-1.3 * v0, p.model.inertia, p.turn_bandwidth, 0.2);
    CHECK(rest[0] == Approx(0.1 + along * std::cos(0.3)).margin(2e-7));
    CHECK(rest[1] == Approx(-0.2 + along * std::sin(0.3)).margin(2e-7));
    CHECK(rest[2] == Approx(0.3 + turn).margin(2e-7));
    CHECK(std::abs(along) < std::abs(v0) / p.speed_bandwidth);  // shorter than frictionless
    // A d̂ that pushes along the motion is no friction to brake against.
    CHECK(c.stopping_state(s, Wrenchd(-friction)) == c.stopping_state(s));
  }
}

TEST_CASE("practical dynamic reference is the kinematic law where no braking bound binds",
          "[practical][observer]") {
  // Heading along the goal's axis (x1 = 0: not turning back) and at rest, 2-3 m from the goal:
  // the kinematic law turns on the spot to the line through the goal faster than |v| max (0.8)
  // but within |w| max (1.7); the reference keeps that turn rate, bounded by the turn rate.
  const PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  const PracticalKinematicControllerd kinematic(p.kinematic);
  for (const Posed& pose : {Posed(-2, 0.6, 0), Posed(2, 0.6, 0), Posed(-3, 1, 0)}) {
    INFO("pose " << pose.transpose());
    const Velocityd expected = kinematic.compute(pose).input;
    REQUIRE(std::abs(expected[1]) > p.kinematic.max_speed);
    REQUIRE(std::abs(expected[1]) < p.kinematic.max_turn_rate);
    const Velocityd reference = c.reference(DynamicStated(pose[0], pose[1], 0, 0, 0)).input;
    CHECK(reference[0] == Approx(expected[0]).margin(1e-12));
    CHECK(reference[1] == Approx(expected[1]).margin(1e-12));
  }
}

TEST_CASE("practical dynamic reference from beside the goal keeps the opening bound",
          "[practical][observer]") {
  // Beside the goal at its heading (z2 = 0 exactly) a move along the heading does not close the
  // distance (v z2 = 0, not < 0): |v| is held to sqrt(2 a eps max(d, 1 m)), the bound for moving
  // away, along the kinematic law's direction. The law's own |v| is above it here and its |w|
  // (not turning back, x1 = 0) within the turn rate.
  const PracticalDynamicParamsd p = tune_practical(DynamicRobotd{});
  const PracticalDynamicControllerd c(p);
  const PracticalKinematicControllerd kinematic(p.kinematic);
  const double a = p.braking_fraction * p.max_force / p.model.mass;
  const double opening = std::sqrt(2 * a * p.outward_fraction * 1.0);  // d < 1 m
  for (const double side : {0.3, -0.3, 0.5}) {
    INFO("side " << side);
    const Posed pose(0, side, 0);
    REQUIRE(to_power_form(pose)[1] == 0.0);
    const Velocityd wanted = kinematic.compute(pose).input;
    REQUIRE(std::abs(wanted[0]) > opening);
    const Velocityd reference = c.reference(DynamicStated(0, side, 0, 0, 0)).input;
    const double scale = opening / std::abs(wanted[0]);
    CHECK(reference[0] == Approx(scale * wanted[0]).margin(1e-12));
    CHECK(reference[1] == Approx(scale * wanted[1]).margin(1e-12));
  }
}

TEST_CASE("disturbance observer braking beyond the knee is the frictionless distance",
          "[practical][observer]") {
  // Where b |v| exceeds the deceleration bound F/m the brake saturates: the distance is the
  // Spec's frictionless one, friction or not (the rule's own statement). Here F/m = 2.4 m/s^2,
  // b_v = 9 /s: the knee at 0.27 m/s; at 0.5 m/s beyond it, at 0.1 m/s below it (shorter).
  const PracticalDynamicParamsd p = distinct_params();
  const PracticalDynamicControllerd c(p);
  const double knee = p.max_force / p.model.mass / p.speed_bandwidth;
  REQUIRE(knee == Approx(30.0 / 12.5 / 9).epsilon(1e-12));
  const Wrenchd friction(1.5, 0.0);  // opposes a positive v
  const DynamicStated fast(0, 0, 0, 0.5, 0);
  REQUIRE(0.5 > knee);
  CHECK(c.stopping_state(fast, friction) == c.stopping_state(fast));
  const DynamicStated slow(0, 0, 0, 0.1, 0);
  REQUIRE(0.1 < knee);
  CHECK(c.stopping_state(slow, friction)[0] < c.stopping_state(slow)[0]);
  // No estimate is no friction: the frictionless distance.
  CHECK(c.stopping_state(slow, Wrenchd::Zero()) == c.stopping_state(slow));
  // The turn channel's knee is its own: N/I / b_w = 7.5 / 0.8 / 6 = 1.5625 rad/s.
  const double turn_knee = p.max_torque / p.model.inertia / p.turn_bandwidth;
  REQUIRE(turn_knee == Approx(1.5625).epsilon(1e-12));
  const Wrenchd turn_friction(0.0, 0.3);  // opposes a positive ω
  const DynamicStated spinning(0, 0, 0, 0, 2.0), turning(0, 0, 0, 0, 1.2);
  CHECK(c.stopping_state(spinning, turn_friction) == c.stopping_state(spinning));
  CHECK(c.stopping_state(turning, turn_friction)[2] < c.stopping_state(turning)[2]);
}

TEST_CASE("disturbance observer braking exactly at the knee is against the friction",
          "[practical][observer]") {
  // The rule: Coulomb where b |v| <= F/m, inclusive. Binary-exact values put v on the knee:
  // F/m = 25 / 12.5 = 2 m/s^2, b_v = 8 /s, v = 0.25 m/s; closed form
  // (|v| − c ln(1 + |v| / c)) / b with c = f / (m b).
  PracticalDynamicParamsd p = distinct_params();
  p.max_force = 25;
  p.speed_bandwidth = 8;
  const PracticalDynamicControllerd c(p);
  const DynamicStated at_knee(0, 0, 0, 0.25, 0);
  REQUIRE(p.speed_bandwidth * 0.25 == p.max_force / p.model.mass);
  const double f = 1.5, cs = f / (p.model.mass * p.speed_bandwidth);
  const double along = (0.25 - cs * std::log1p(0.25 / cs)) / p.speed_bandwidth;
  CHECK(c.stopping_state(at_knee, Wrenchd(f, 0))[0] == Approx(along).epsilon(1e-12));
  CHECK(along < c.stopping_state(at_knee)[0]);  // the frictionless 0.25 / 8
}

TEST_CASE("disturbance observer validation names the field", "[practical][observer]") {
  PracticalDynamicParamsd p = distinct_params();
  for (const double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    p.disturbance_bandwidth = bad;
    CHECK_THROWS_WITH(PracticalDynamicControllerd(p),
                      Catch::Contains("PracticalDynamicParams::disturbance_bandwidth"));
  }
  p.disturbance_bandwidth = 0;
  CHECK_NOTHROW(PracticalDynamicControllerd(p));
  CHECK(PracticalDynamicParamsd{}.disturbance_bandwidth == 0.0);  // off by default
}

TEST_CASE("disturbance observer loop state resets with the loop and survives goal updates",
          "[practical][observer]") {
  const PracticalDynamicParamsd p = distinct_params();
  ControlLoop<PracticalDynamicControllerd> loop(p);
  const PracticalDynamicControllerd c(p);
  const DynamicStated s0(1, 0.2, 0.1, 0, 0), s1(1, 0.2, 0.1, 0.01, -0.02);
  const auto first = loop.update(0, s0);
  CHECK(loop.disturbance().primed);
  CHECK(loop.disturbance().wrench == Wrenchd::Zero());  // nothing measured yet
  CHECK(loop.disturbance().command == first.command);
  const auto second = loop.update(0.01, s1);
  // The loop's estimate is the controller's observe() over the 0.01 s since the first update.
  DisturbanceEstimated e;
  e = c.observe(e, s0, 0);
  e.command = first.command;
  e = c.observe(e, s1, 0.01);
  CHECK(loop.disturbance().wrench == e.wrench);
  CHECK(loop.disturbance().wrench != Wrenchd::Zero());
  const auto reference = c.reference(s1, first.law);
  CHECK(second.command == c.track(s1, reference.input, e.wrench));
  loop.update(0.01, s1);  // the same stamp again: no time has passed
  CHECK(loop.disturbance().wrench == e.wrench);
  CHECK(loop.update_goal(Posed(0.001, 0, 0)) == GoalUpdate::kUpdated);
  CHECK(loop.disturbance().wrench == e.wrench);
  loop.reset();
  CHECK(loop.disturbance().wrench == Wrenchd::Zero());
  CHECK(!loop.disturbance().primed);
}

TEST_CASE("the loop's observer runs at any positive bandwidth and at updates later than its last",
          "[practical][observer]") {
  // The loop's estimate against the controller's own observe(), step by step. Three loops: b_d
  // = 0.5 (below 1, and distinct from b_v and b_ω), goal updates stamped at the update's own
  // time (zero latency), and a second measurement at an update's time, which is not taken.
  PracticalDynamicParamsd p = distinct_params();
  p.disturbance_bandwidth = 0.5;
  const PracticalDynamicControllerd c(p);
  const DynamicStated s0(1, 0.2, 0.1, 0, 0), s1(1, 0.2, 0.1, 0.01, -0.02),
      again(1, 0.2, 0.1, 0.03, 0.04), s2(0.99, 0.2, 0.1, 0.02, -0.01);
  const auto by_hand = [&](const std::vector<std::pair<DynamicStated, Wrenchd>>& taken, double dt) {
    DisturbanceEstimated e;
    for (const auto& [state, command] : taken) {
      e = c.observe(e, state, dt);
      e.command = command;
    }
    return e;
  };
  {
    ControlLoop<PracticalDynamicControllerd> loop(p);
    const auto first = loop.update(0, s0);
    const auto second = loop.update(0.01, s1);
    const DisturbanceEstimated e = by_hand({{s0, first.command}, {s1, second.command}}, 0.01);
    CHECK(e.wrench != Wrenchd::Zero());
    CHECK(loop.disturbance().wrench == e.wrench);
  }
  {
    ControlLoop<PracticalDynamicControllerd> loop(p);
    const Posed goal(0.001, 0.002, 0.003);
    CHECK(loop.update_goal(goal, 0.0) == GoalUpdate::kUpdated);
    const auto first = loop.update(0, s0);
    CHECK(loop.update_goal(goal, 0.01) == GoalUpdate::kUpdated);
    const auto second = loop.update(0.01, s1);
    CHECK(loop.update_goal(goal, 0.02) == GoalUpdate::kUpdated);
    loop.update(0.02, s2);
    // observe() reads the speeds alone, which the goal's frame leaves as they are.
    const DisturbanceEstimated e =
        by_hand({{s0, first.command}, {s1, second.command}, {s2, Wrenchd::Zero()}}, 0.01);
    CHECK(loop.disturbance().wrench == e.wrench);
    CHECK(loop.disturbance().wrench != Wrenchd::Zero());
  }
  {
    ControlLoop<PracticalDynamicControllerd> loop(p);
    const auto first = loop.update(0, s0);
    loop.update(0.01, s1);
    const auto repeated = loop.update(0.01, again);              // the same instant, measured again
    CHECK(loop.disturbance().speed == Velocityd(s1[3], s1[4]));  // the first's speed kept
    CHECK(loop.disturbance().command == repeated.command);       // the command held from here
    loop.update(0.02, s2);
    const DisturbanceEstimated e =
        by_hand({{s0, first.command}, {s1, repeated.command}, {s2, Wrenchd::Zero()}}, 0.01);
    CHECK(loop.disturbance().wrench == e.wrench);
  }
}

TEST_CASE("the loop keeps no disturbance estimate with the observer off", "[practical][observer]") {
  PracticalDynamicParamsd p = distinct_params();
  p.disturbance_bandwidth = 0;
  ControlLoop<PracticalDynamicControllerd> loop(p);
  loop.update(0, DynamicStated(1, 0.2, 0.1, 0, 0));
  const auto out = loop.update(0.01, DynamicStated(1, 0.2, 0.1, 0.01, -0.02));
  CHECK_FALSE(loop.disturbance().primed);
  CHECK(loop.disturbance().wrench == Wrenchd::Zero());
  CHECK(loop.disturbance().speed == Velocityd::Zero());
  CHECK(loop.disturbance().command == out.command);
}

TEST_CASE("the loop with an observer keeps the law's hysteresis", "[practical][observer]") {
  // η̄ = 4, h = 2: a state at |η| ≈ 5 is the singularity law's for the memoryless rule and the
  // invariant law's after the invariant law; the loop feeds its last law, observer or not.
  for (const double bandwidth : {0.0, 6.0}) {
    INFO("disturbance_bandwidth " << bandwidth);
    PracticalDynamicParamsd p = distinct_params();
    p.disturbance_bandwidth = bandwidth;
    const PracticalDynamicControllerd c(p);
    const auto state = [](double x3) {
      DynamicStated s = DynamicStated::Zero();
      s.head<3>() = pose_from_integrator(IntegratorStated(0.6, 0.8, x3));  // r = 1
      return s;
    };
    const DynamicStated near = state(0.5), band = state(5.0);
    REQUIRE(c.reference(near).law == Law::kInvariant);
    REQUIRE(c.reference(band).law == Law::kSingularity);
    REQUIRE(c.reference(band, Law::kInvariant).law == Law::kInvariant);
    // Between h and η̄ (|η| = 3): the memoryless rule compares with η̄, not with h.
    REQUIRE(p.kinematic.eta_bar == 4);
    REQUIRE(p.kinematic.eta_hysteresis == 2);
    CHECK(c.reference(state(3.0)).law == Law::kInvariant);
    CHECK(c.reference(state(-3.0)).law == Law::kInvariant);
    // After the invariant law the threshold is η̄ + h = 6: at |η| = 7 the singularity law, at
    // 5.9 still the invariant one; after the singularity law it is η̄.
    CHECK(c.reference(state(7.0), Law::kInvariant).law == Law::kSingularity);
    CHECK(c.reference(state(5.9), Law::kInvariant).law == Law::kInvariant);
    CHECK(c.reference(state(4.1), Law::kSingularity).law == Law::kSingularity);
    CHECK(c.reference(state(3.9), Law::kSingularity).law == Law::kInvariant);
    ControlLoop<PracticalDynamicControllerd> loop(p);
    CHECK(loop.update(0, near).law == Law::kInvariant);
    CHECK(loop.update(0.01, band).law == Law::kInvariant);
    CHECK(loop.switch_count() == 0);
    ControlLoop<PracticalDynamicControllerd> fresh(p);
    CHECK(fresh.update(0, band).law == Law::kSingularity);
  }
}

TEST_CASE("disturbance observer settles sooner against drag the model lacks",
          "[practical][observer]") {
  // Linear drag (5 N s/m, 1.5 N m s/rad: proportional tracking's steady lag is d / (m b + d),
  // 4 % in v and 24 % in ω) slows the proportional robot down along much the same path (the
  // practical mode's scaling keeps the path); the observer removes most of that lag, and the
  // robot ends at the goal.
  const PracticalDynamicParamsd p = distinct_params();
  PracticalDynamicParamsd proportional = p;
  proportional.disturbance_bandwidth = 0;
  DragModel ideal, drag;
  ideal.model = drag.model = DynamicModeld(p.model);
  drag.force = 5;
  drag.torque = 1.5;
  SampledSimulationOptionsd options;
  options.duration = 25;
  const auto exact = [](double, const DynamicStated& s) { return s; };
  const auto path = [&](const DragModel& plant, const PracticalDynamicParamsd& params,
                        const DynamicStated& start) {
    ControlLoop<PracticalDynamicControllerd> loop(params);
    std::vector<Posed> poses;
    const DynamicStated end = run_sampled(
        plant, loop, start, options, exact, detail::IdealActuator{},
        [&poses](const auto& record) { poses.push_back(record.state.template head<3>()); });
    poses.push_back(end.head<3>());
    return poses;
  };
  // The time from which the robot stays within 1 cm and 1° of the goal.
  const auto settle_time = [&options](const std::vector<Posed>& poses) {
    std::size_t k = poses.size();
    while (k > 0 && std::hypot(poses[k - 1][0], poses[k - 1][1]) < 0.01 &&
           std::abs(poses[k - 1][2]) < test_support::kDegree) {
      --k;
    }
    return static_cast<double>(k) * options.control_period;
  };
  for (const DynamicStated& start :
       {DynamicStated(1.5, 0.4, 0.3, 0, 0), DynamicStated(-0.8, -1.1, -2.0, 0, 0),
        DynamicStated(0, 0.3, 0, 0, 0), DynamicStated(2.5, -1.5, 2.8, 0, 0)}) {
    const auto planned = path(ideal, p, start);
    const auto observed = path(drag, p, start);
    const auto lagging = path(drag, proportional, start);
    // Proportional tracking settles 17-30 % later than on the frictionless robot here, the
    // observer 2-14 %: it gains back at least a quarter second on each start.
    CHECK(settle_time(observed) + 0.25 < settle_time(lagging));
    CHECK(settle_time(planned) < settle_time(lagging));
    CHECK(std::hypot(observed.back()[0], observed.back()[1]) < 1e-3);
    CHECK(std::abs(observed.back()[2]) < 0.1 * test_support::kDegree);
  }
}

TEST_CASE("goal latch needs the measurement within tolerance as well as the braked rest",
          "[practical][observer][latch]") {
  // Reversing onto the goal at 2 cm/s from 1.2 cm: the model's brake (v / b_v = 2.2 mm) would
  // rest at 0.98 cm, inside the 1 cm tolerance, but the robot itself is outside; a brake
  // stronger than the model's (friction) would stop it there. It latches once it is inside too.
  ControlLoopParamsd lp;
  lp.stop_at_goal = true;
  lp.tolerance.position = 0.01;
  lp.tolerance.speed = 0.05;
  lp.tolerance.turn_rate = 0.05;
  ControlLoop<PracticalDynamicControllerd> loop(distinct_params(), lp);
  const PracticalDynamicControllerd c(distinct_params());
  const DynamicStated outside(0.012, 0, 0, -0.02, 0);
  REQUIRE(std::abs(c.stopping_state(outside)[0] - (0.012 - 0.02 / 9)) < 1e-12);
  CHECK(loop.update(0, outside).status == LoopStatus::kRunning);
  CHECK(!loop.goal_reached());
  const DynamicStated inside(0.0099, 0, 0, -0.02, 0);
  CHECK(loop.update(0.01, inside).status == LoopStatus::kGoalReached);
  CHECK(loop.goal_reached());
}
