// The control loop's parts, each on its own: the goal latch (the mean of a window), the heading
// unwrapper, the safety monitor and brake; and the practical mode's noise floor rule, with the
// closed loop it is for (held at the goal under 1 cm / 1 degree noise at 20 Hz).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/goal_latch.hpp"
#include "unicycle_control/heading_unwrapper.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/safety_guard.hpp"
#include "unicycle_control/sampled_simulation.hpp"

using namespace unicycle_control;

namespace {

using test_support::kDegree;
using test_support::kPi;

}  // namespace

TEST_CASE("goal tolerance bounds sideways in the goal frame with every bound inclusive",
          "[parts]") {
  // Binary-exact values, so each bound is met with equality and the documented <= is checked.
  GoalToleranced tol;
  tol.position = 0.5;
  tol.lateral = 0.125;
  tol.heading = 0.25;
  tol.speed = 0.0625;
  tol.turn_rate = 0.03125;
  // Along the goal's heading the position bound alone applies; sideways the lateral one too.
  CHECK(tol.contains(Posed(0.375, 0.125, 0)));  // |y| = lateral, |x| well above it
  CHECK(tol.contains(Posed(-0.375, -0.125, 0)));
  CHECK_FALSE(tol.contains(Posed(0.375, 0.1875, 0)));  // inside the position bound, not sideways
  CHECK_FALSE(tol.contains(Posed(0.0625, -0.1875, 0)));
  CHECK(tol.contains(Posed(0.5, 0, 0)));  // the position bound, met exactly
  CHECK_FALSE(tol.contains(Posed(0.5, 0.0078125, 0)));
  CHECK(tol.contains(Posed(0, 0, -0.25)));  // the heading bound, met exactly
  CHECK_FALSE(tol.contains(Posed(0, 0, 0.2578125)));
  CHECK(tol.contains(Posed(0, 0, 2 * kPi - 0.125)));  // wrapped first: -0.125 rad
  DynamicStated at;
  at << 0.375, 0.125, 0.25, -0.0625, 0.03125;  // every bound met exactly
  CHECK(tol.contains(at));
  DynamicStated fast = at;
  fast[3] = 0.0703125;
  CHECK_FALSE(tol.contains(fast));
  DynamicStated turning = at;
  turning[4] = -0.03515625;
  CHECK_FALSE(tol.contains(turning));
}

TEST_CASE("goal latch with one update is the latest measurement within tolerance", "[parts]") {
  GoalLatch<Posed> latch;        // 1 cm, 1 degree, 1 update
  CHECK_FALSE(latch.latched());  // nothing measured yet
  CHECK_FALSE(latch.within());
  CHECK_FALSE(latch.update(Posed(0.011, 0, 0)));
  CHECK_FALSE(latch.within());
  CHECK(latch.update(Posed(0.006, -0.0079, 0.99 * kDegree)));
  CHECK(latch.within());
  // Latched: a later measurement away from the goal changes within() but not latched().
  CHECK(latch.update(Posed(5, 5, 1)));
  CHECK_FALSE(latch.within());
  CHECK(latch.latched());
  latch.reset();
  CHECK_FALSE(latch.latched());
  CHECK_FALSE(latch.update(Posed(5, 5, 1)));
  // The default window is the latest update alone: at the goal after a far one latches, where
  // a window of two would see their mean 2.5 m out.
  CHECK(latch.update(Posed(0, 0, 0)));
  CHECK(latch.within());
  latch.reset();  // forgets the latest state as well: nothing measured is within
  CHECK_FALSE(latch.within());
  CHECK_FALSE(latch.latched());
}

TEST_CASE("goal latch needs the latest and the window mean within", "[parts]") {
  GoalLatch<Posed> latch(GoalTolerance<double>{}, 3);
  // A start within the tolerance latches at once: the window is what there is.
  CHECK(latch.update(Posed(0.0099, 0, 0)));
  // Before the window fills its mean is over the updates since reset: 0.03 then 0.0 (mean 0.015)
  // is out, then -0.009 (mean 0.007) is in.
  latch.reset();
  CHECK_FALSE(latch.update(Posed(0.03, 0, 0)));
  CHECK_FALSE(latch.update(Posed(0.0, 0, 0)));
  CHECK(latch.update(Posed(-0.009, 0, 0)));
  // A full window slides: (0.05, 0.04, 0.0) has mean 0.03; then (0.04, 0.0, 0.0) 0.0133; then
  // (0.0, 0.0, 0.001): 0.00033, in.
  latch.reset();
  latch.update(Posed(0.05, 0, 0));
  latch.update(Posed(0.04, 0, 0));
  CHECK_FALSE(latch.update(Posed(0.0, 0, 0)));
  CHECK_FALSE(latch.update(Posed(0.0, 0, 0)));
  CHECK(latch.update(Posed(0.001, 0, 0)));

  // Noise-like: 0.03 then two at 0.0 and -0.009 m: mean 0.007 within, latest within: latched,
  // although the first measurement alone was three tolerances out.
  latch.reset();
  latch.update(Posed(0.03, 0, 0));
  latch.update(Posed(0.0, 0, 0));
  CHECK(latch.update(Posed(-0.009, 0, 0)));

  // The mean out (0.03, 0.03, 0.0: mean 0.02) although the latest is at the goal.
  latch.reset();
  latch.update(Posed(0.03, 0, 0));
  latch.update(Posed(0.03, 0, 0));
  CHECK_FALSE(latch.update(Posed(0.0, 0, 0)));
  // The window slides: 0.03 leaves, (0.03, 0, 0) -> mean 0.01, on the bound (inclusive).
  CHECK(latch.update(Posed(0.0, 0, 0)));

  // The mean in ((-0.03, 0, 0.012): mean -0.006) but the latest out: not latched.
  latch.reset();
  CHECK_FALSE(latch.update(Posed(-0.03, 0, 0)));
  CHECK_FALSE(latch.update(Posed(0, 0, 0)));  // in, but the mean -0.015 is out
  CHECK_FALSE(latch.update(Posed(0.012, 0, 0)));

  // Headings are continuous in the loop, so the mean of -0.5 and +0.5 degree about 2 pi is the
  // one about 2 pi, within; +-179 degrees average to 179, not to 0.
  latch.reset();
  latch.update(Posed(0, 0, 2 * kPi - 0.5 * kDegree));
  latch.update(Posed(0, 0, 2 * kPi + 0.5 * kDegree));
  CHECK(latch.update(Posed(0, 0, 2 * kPi)));
  latch.reset();
  latch.update(Posed(0, 0, 179 * kDegree));
  latch.update(Posed(0, 0, 181 * kDegree));
  CHECK_FALSE(latch.update(Posed(0, 0, 180.5 * kDegree)));
}

TEST_CASE("goal latch averages speeds on a dynamic state", "[parts]") {
  GoalLatch<DynamicStated> latch(GoalTolerance<double>{}, 2);  // |v|, |w| <= 0.01
  DynamicStated a, b;
  a << 0, 0, 0, 0.018, 0;  // out alone
  b << 0, 0, 0, 0.0, 0;    // mean v 0.009: in
  latch.update(a);
  CHECK(latch.update(b));
  latch.reset();
  b << 0, 0, 0, -0.011, 0.0;  // v out
  a << 0, 0, 0, 0.0, 0.011;   // omega out; the mean (-0.0055, 0.0055) in
  CHECK_FALSE(latch.update(b));
  CHECK_FALSE(latch.update(a));
}

TEST_CASE("goal latch under noise latches at the goal sooner than consecutive updates would",
          "[parts]") {
  // At the goal with 1 cm / 1 degree noise, a single update is within 1 cm / 1 degree with
  // probability (1 - e^-0.5) * 0.683 = 0.27; three in a row 0.02. The mean of 3 has sigma / sqrt 3:
  // with the latest within, the latch fires with probability about 0.27 * 0.8 per update.
  std::mt19937_64 gen(41);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto noisy = [&] {
    return Posed(0.01 * gauss(gen), 0.01 * gauss(gen), kDegree * gauss(gen));
  };
  long latched_mean = 0, latched_consecutive = 0;
  const int trials = 2000, updates = 20;
  for (int k = 0; k < trials; ++k) {
    GoalLatch<Posed> latch(GoalTolerance<double>{}, 3);
    int consecutive = 0;
    bool three_in_a_row = false;
    for (int i = 0; i < updates; ++i) {
      const Posed m = noisy();
      latch.update(m);
      consecutive = GoalTolerance<double>{}.contains(m) ? consecutive + 1 : 0;
      three_in_a_row = three_in_a_row || consecutive >= 3;
    }
    latched_mean += latch.latched() ? 1 : 0;
    latched_consecutive += three_in_a_row ? 1 : 0;
  }
  // Within 20 updates: 1 - (1 - 0.2)^18 = 0.98 for the mean; about 0.3 for three in a row.
  CHECK(static_cast<double>(latched_mean) / trials > 0.9);
  CHECK(static_cast<double>(latched_consecutive) / trials < 0.5);

  // And 2 cm from the goal (the mean's sigma 0.58 cm): the mean stays out nearly always.
  long latched_off = 0;
  for (int k = 0; k < trials; ++k) {
    GoalLatch<Posed> latch(GoalTolerance<double>{}, 3);
    for (int i = 0; i < updates; ++i) latch.update(Posed(0.02, 0, 0) + noisy());
    latched_off += latch.latched() ? 1 : 0;
  }
  CHECK(static_cast<double>(latched_off) / trials < 0.2);
}

TEST_CASE("goal latch refuses a window outside 1 to 64 naming the loop field", "[parts]") {
  CHECK_THROWS_WITH((GoalLatch<Posed>(GoalTolerance<double>{}, 0)),
                    Catch::Contains("ControlLoopParams::settle_updates = 0"));
  CHECK_THROWS_WITH((GoalLatch<Posed>(GoalTolerance<double>{}, 65)),
                    Catch::Contains("ControlLoopParams::settle_updates = 65"));
  CHECK_NOTHROW(GoalLatch<Posed>(GoalTolerance<double>{}, kMaxSettleUpdates));
  ControlLoopParamsd p;
  p.settle_updates = 65;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("ControlLoopParams::settle_updates = 65"));
  GoalToleranced bad;
  bad.position = -1;
  CHECK_THROWS_WITH((GoalLatch<Posed>(bad, 1)), Catch::Contains("GoalTolerance::position"));
}

TEST_CASE("heading unwrapper adds wrapped changes so turns add up across pi", "[parts]") {
  HeadingUnwrapperd h;
  CHECK(h.heading() == 0);  // as constructed: started at 0 from a measurement of 0
  HeadingUnwrapperd fresh;
  CHECK(fresh.update(-0.5) == -0.5);
  CHECK(h.start(0.5, 0.5 + 2 * kPi) == 0.5);  // the start is what the caller chose
  // Measurements wrapped into (-pi, pi] while the robot turns left 1.5 turns in steps of 0.3.
  double truth = 0.5;
  for (int i = 0; i < 31; ++i) {
    truth += 0.3;
    const double wrapped = std::remainder(truth, 2 * kPi);
    CHECK(h.update(wrapped) == Approx(truth).margin(1e-12));
  }
  CHECK(h.heading() == Approx(0.5 + 9.3).margin(1e-12));
  // A measurement given as theta + 2 pi k is the same heading.
  CHECK(h.update(h.heading() + 4 * kPi) == Approx(truth).margin(1e-12));
  // Turning right back through -pi.
  for (int i = 0; i < 40; ++i) {
    truth -= 0.3;
    h.update(std::remainder(truth, 2 * kPi) + 2 * kPi * (i % 3));
  }
  CHECK(h.heading() == Approx(truth).margin(1e-11));
  // shift() moves the continuous heading, not the last measurement, and returns it: a goal
  // heading turned by -0.2 adds 0.2, and the next update adds only the measured change.
  const double last = std::remainder(truth, 2 * kPi) + 2 * kPi * (39 % 3);
  CHECK(h.shift(0.2) == Approx(truth + 0.2).margin(1e-11));
  CHECK(h.heading() == Approx(truth + 0.2).margin(1e-11));
  CHECK(h.update(last + 0.1) == Approx(truth + 0.3).margin(1e-11));
}

TEST_CASE("safety monitor measures from the goal frame and trips for good", "[parts]") {
  SafetyGuardd guard;  // 3 x max(start distance, 1 m), 4 pi
  SafetyMonitord m(guard);
  CHECK_FALSE(m.start(0.4, 0.3, 0.0));  // 0.5 m from the goal: the scale is 1 m
  CHECK_FALSE(m.check(2.9, 0.0, 0.0));
  CHECK(m.check(0.0, 3.01, 0.0));
  CHECK(m.check(0.0, 0.0, 0.0));  // latched
  CHECK(m.tripped());
  CHECK_FALSE(m.start(0, 20, 0.0));  // a start is within its own bounds however far it is
  CHECK_FALSE(m.start(6, 8, 1.0));   // 10 m: the scale is 10 m
  CHECK_FALSE(m.check(29.9, 0, 1.0));
  CHECK_FALSE(m.check(0, 0, 1.0 + 4 * kPi - 0.01));
  CHECK(m.check(0, 0, 1.0 - 4 * kPi - 0.01));
  m.reset();
  CHECK_FALSE(m.tripped());
  SafetyMonitord off;  // no guard: never trips
  CHECK_FALSE(off.start(1e9, 0, 0));
  CHECK_FALSE(off.check(1e12, 0, 1e6));
  SafetyGuardd bad;
  bad.max_heading_change = 0;
  CHECK_THROWS_WITH(SafetyMonitord(bad), Catch::Contains("SafetyGuard::max_heading_change"));
}

TEST_CASE("safety brake passes a pose command and scales a channel by its response", "[parts]") {
  SafetyBraked brake;
  CHECK(brake.apply(Posed(1, 2, 3), Velocityd(0.5, -0.25)) == Velocityd(0.5, -0.25));
  DynamicStated s;
  s << 0, 0, 0, 1.0, 1.0;
  CHECK(brake.apply(s, Wrenchd(-4, -4)) == Wrenchd(-4, -4));  // first: full gain
  s << 0, 0, 0, 1.2, -1.5;  // v grew with its sign (pushes wrong), w grew with a flip (overshot)
  CHECK(brake.apply(s, Wrenchd(-4, 4)) == Wrenchd(0, 2));
  s << 0, 0, 0, 1.1, -1.0;  // both shrink: the gains stay
  CHECK(brake.apply(s, Wrenchd(-4, 4)) == Wrenchd(0, 2));
  brake.reset();
  CHECK(brake.apply(s, Wrenchd(-4, 4)) == Wrenchd(-4, 4));
  CHECK(brake.apply(s, Wrenchd(-4, 4)) == Wrenchd(-4, 4));  // the same speeds: none grew
  // After reset() no response has been seen: a first speed that grew with its sign since the
  // last apply() before it leaves the gain whole.
  brake.reset();
  s << 0, 0, 0, 1.3, -1.2;
  CHECK(brake.apply(s, Wrenchd(-4, 4)) == Wrenchd(-4, 4));
  // From rest the rule is the same both ways: halved whether the speed grew to + or -, then
  // released if it keeps growing with that sign.
  for (const double sign : {1.0, -1.0}) {
    INFO("sign " << sign);
    SafetyBraked rest;
    DynamicStated r;
    r << 0, 0, 0, 0.0, 0.0;
    CHECK(rest.apply(r, Wrenchd(sign * 2, -sign * 2)) == Wrenchd(sign * 2, -sign * 2));
    CHECK(rest.apply(r, Wrenchd(sign * 2, -sign * 2)) == Wrenchd(sign * 2, -sign * 2));  // still
    r << 0, 0, 0, sign * 0.1, -sign * 0.1;
    CHECK(rest.apply(r, Wrenchd(sign * 2, -sign * 2)) == Wrenchd(sign * 1, -sign * 1));
    r << 0, 0, 0, sign * 0.2, -sign * 0.2;
    CHECK(rest.apply(r, Wrenchd(sign * 2, -sign * 2)) == Wrenchd(0, 0));
  }
}

TEST_CASE("control loop runs its parts in order the same as each alone", "[parts]") {
  // A loop with a safety guard, goal (10, 0, 0): its statuses are the parts' verdicts.
  ControlLoopParamsd p;
  p.safety = SafetyGuardd{};
  p.stop_at_goal = true;
  p.settle_updates = 2;
  ControlLoop<KinematicControllerd> loop({}, p);
  REQUIRE(loop.set_goal(Posed(10, 0, 0)));
  SafetyMonitord monitor(SafetyGuardd{});
  GoalLatch<Posed> latch(p.tolerance, 2);
  HeadingUnwrapperd heading;
  const std::vector<Posed> world = {
      Posed(11, 0, 0.1),     Posed(10.004, 0, 3.0), Posed(10.002, 0, -3.0 + 0.1),
      Posed(10.001, 0, 0.0), Posed(10.001, 0, 0.0), Posed(10.0, 0, 0.0)};
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Posed rel(world[i][0] - 10, world[i][1], world[i][2]);
    const double h = i == 0 ? heading.start(rel[2], rel[2]) : heading.update(rel[2]);
    const bool tripped =
        i == 0 ? monitor.start(rel[0], rel[1], h) : monitor.check(rel[0], rel[1], h);
    const bool latched = !tripped && latch.update(Posed(rel[0], rel[1], h));
    const auto out = loop.update(0.1 * static_cast<double>(i), world[i]);
    INFO("update " << i);
    CHECK(loop.safety_stopped() == tripped);
    CHECK(loop.goal_reached() == latched);
    if (latched) CHECK(out.status == LoopStatus::kGoalReached);
    if (latched) CHECK(out.command == Velocityd::Zero());
  }
  CHECK(loop.goal_reached());  // the last three at the goal, headings continuous through pi
}

TEST_CASE("tuner raises the noise floor by the mean square stability rule", "[parts]") {
  // r_f = max(0.1, sqrt(2 k2 (2 sigma) sqrt(T / (2 k1)))), by hand for k1 = 2, k2 = 6.
  KinematicRobotd robot;  // 1 m/s, 2 rad/s: k1 = 2, k2 = 6 at 100 Hz and at 20 Hz
  robot.control_period = 0.05;
  CHECK(tune_practical(robot).invariant.noise_floor == 0.1);  // noise-free: the default
  robot.position_noise = 0.01;
  const double expected = std::sqrt(2 * 6 * 0.02 * std::sqrt(0.05 / 4));
  CHECK(expected == Approx(0.1638).margin(1e-4));
  CHECK(tune_practical(robot).invariant.noise_floor == Approx(expected).epsilon(1e-12));
  robot.control_period = 0.01;  // 100 Hz: sqrt(0.24 * 0.05) = 0.1095
  CHECK(tune_practical(robot).invariant.noise_floor == Approx(0.10954).margin(1e-5));
  robot.control_period = 0.001;  // below the default: the default stays
  CHECK(tune_practical(robot).invariant.noise_floor == 0.1);
  DynamicRobotd dynamic;
  dynamic.control_period = 0.05;
  dynamic.position_noise = 0.01;
  CHECK(tune_practical(dynamic).kinematic.invariant.noise_floor == Approx(expected).epsilon(1e-12));
  robot.position_noise = 0.0625;
  CHECK_THROWS_WITH(tune_practical(robot),
                    Catch::Contains("KinematicRobot::position_noise = 0.0625"));
  dynamic.position_noise = -0.001;
  CHECK_THROWS_WITH(tune_practical(dynamic), Catch::Contains("DynamicRobot::position_noise"));
  // the robots' own validate() refuses it (not only the tuner's range check), with the reason
  KinematicRobotd negative;
  negative.position_noise = -0.001;
  CHECK_THROWS_WITH(
      negative.validate(),
      Catch::Contains("KinematicRobot::position_noise = -0.001") && Catch::Contains(">= 0"));
  CHECK_THROWS_WITH(dynamic.validate(), Catch::Contains("DynamicRobot::position_noise = -0.001") &&
                                            Catch::Contains(">= 0"));
  dynamic.position_noise = 0.0625;  // valid alone, outside the tuner's range
  CHECK_NOTHROW(dynamic.validate());
  CHECK_THROWS_WITH(tune_practical(dynamic),
                    Catch::Contains("DynamicRobot::position_noise = 0.0625"));
}

TEST_CASE("practical loop holds the goal under 1 cm and 1 degree noise at 20 Hz", "[parts]") {
  // Near starts on robots from the tuner's range, noise sigma 1 cm / 1 degree, 20 Hz. Held: the
  // true pose within 3 cm and 3 degrees over the last 10 s of 60. Without the floor rule the
  // sampled loop about the goal is mean-square unstable here ((1 - k1 T)^2 + (k2 T 2 sigma /
  // r_f^2)^2 = 1.17 > 1 at r_f = 0.1) and wanders out of that box.
  const std::vector<std::pair<double, double>> robots = {{1, 2}, {0.3, 5}, {2.5, 0.5}};
  std::mt19937_64 gen(77);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [v, w] : robots) {
    KinematicRobotd robot;
    robot.max_speed = v;
    robot.max_turn_rate = w;
    robot.control_period = 0.05;
    robot.position_noise = 0.01;
    const auto params = tune_practical(robot);
    const VelocityLimitsd limits{v, w, LimitMode::kPreserveDirection};
    for (int k = 0; k < 8; ++k) {
      ControlLoop<PracticalKinematicControllerd> loop(params, practical_loop_params<double>());
      Posed start(0.3 * unit(gen), 0.3 * unit(gen), kPi * unit(gen));
      SampledSimulationOptionsd options;
      options.control_period = 0.05;
      options.duration = 60;
      bool held = true;
      run_sampled(
          KinematicModeld{}, loop, start, options,
          [&](double, const Posed& s) {
            return Posed(s[0] + 0.01 * gauss(gen), s[1] + 0.01 * gauss(gen),
                         s[2] + kDegree * gauss(gen));
          },
          [&](double, const Posed&, const Velocityd& c) { return limit(c, limits); },
          [&](const auto& r) {
            if (r.t >= 50) {
              held = held && std::hypot(r.state[0], r.state[1]) <= 0.03 &&
                     std::abs(std::remainder(r.state[2], 2 * kPi)) <= 3 * kDegree;
            }
          });
      INFO("robot " << v << ", " << w << ", start " << start.transpose());
      CHECK(held);
    }
  }
}

TEST_CASE("a safety monitor checked before any start counts from the goal with heading 0",
          "[parts]") {
  // Before start() the run's start is the goal itself: scale max(0, 1 m) = 1 m, heading 0.
  SafetyGuardd guard;
  guard.max_distance_ratio = 2;
  guard.max_heading_change = 1;
  SafetyMonitord near(guard);
  CHECK_FALSE(near.check(1.99, 0, 0.99));  // within 2 x 1 m and 1 rad of heading 0
  SafetyMonitord far(guard);
  CHECK(far.check(2.01, 0, 0));  // beyond 2 x 1 m
  SafetyMonitord turned(guard);
  CHECK(turned.check(0, 0, 1.01));  // more than 1 rad from heading 0
  SafetyMonitord back(guard);
  CHECK(back.check(0, 0, -1.01));
}

TEST_CASE("a safety distance ratio below 1 is refused by name and 1 keeps every start in bounds",
          "[parts]") {
  // Below 1 a start farther than the ratio in metres is out of bounds before it moves (the
  // scale is max(start distance, 1 m)); at 1 every start is in, and any move away trips.
  SafetyGuardd guard;
  guard.max_distance_ratio = std::nextafter(1.0, 0.0);
  try {
    guard.validate();
    FAIL("a ratio below 1 was accepted");
  } catch (const InvalidParameter& e) {
    CHECK(e.field() == "SafetyGuard::max_distance_ratio");
    CHECK_THAT(e.what(), Catch::Contains("0.99999999999999989") && Catch::Contains(">= 1"));
  }
  CHECK_THROWS_AS(SafetyMonitord(guard), InvalidParameter);
  guard.max_distance_ratio = 1;
  REQUIRE_NOTHROW(guard.validate());
  for (const double distance : {0.3, 1.0, 2.5, 40.0}) {
    SafetyMonitord monitor(guard);
    CHECK_FALSE(monitor.start(0.6 * distance, -0.8 * distance, 0.2));
    CHECK_FALSE(monitor.check(0.6 * distance, -0.8 * distance, 0.2));
    const double scale = distance > 1.0 ? distance : 1.0;
    CHECK(monitor.check(0.6 * scale * 1.001, -0.8 * scale * 1.001, 0.2));
  }
}
