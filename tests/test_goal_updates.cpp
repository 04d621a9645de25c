// A goal re-estimated during a run (ControlLoop::update_goal: a dock's pose from perception) and
// the static pose filter that feeds it. Truths: an update equal to the goal is no update (the
// same commands bit for bit); the controller applied to the state relative to the new goal with
// the heading followed continuously (the command after an update); the inverse-variance mean in
// closed form, and its σ measured over seeded trials.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "docking_robots.hpp"
#include "test_support.hpp"
#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/error.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/static_pose_filter.hpp"

using namespace unicycle_control;

namespace {

using test_support::kDegree;
using test_support::kPi;

// A loop whose goal is estimated again before every update: exactly (noise 0) or, after the
// first, with Gaussian noise of the given σ; and what each update_goal() returned.
template <typename Loop>
struct Reestimated {
  using State = typename Loop::State;
  using Input = typename Loop::Input;
  Reestimated(Loop& l, const Posed& g, double sxy = 0, double sth = 0)
      : loop(l), goal(g), sigma_xy(sxy), sigma_theta(sth) {}
  Loop& loop;
  Posed goal;
  double sigma_xy, sigma_theta;
  std::mt19937_64 gen{2024};
  std::vector<GoalUpdate> results;
  typename Loop::Output update(double t, const State& measured) {
    std::normal_distribution<double> n(0, 1);
    Posed estimate = goal;
    if (sigma_xy > 0 && t > 0) {  // the first estimate exact: the start is the same
      estimate[0] += sigma_xy * n(gen);
      estimate[1] += sigma_xy * n(gen);
      estimate[2] += sigma_theta * n(gen);
    }
    results.push_back(loop.update_goal(estimate, t));
    return loop.update(t, measured);
  }
};

template <typename Model, typename Loop>
std::vector<Record<typename Model::State, typename Model::Input>> run(
    const Model& model, Loop& loop, const typename Model::State& x0, double duration) {
  SampledSimulationOptionsd options;
  options.control_period = 0.02;
  options.physics_dt = 0.002;
  options.duration = duration;
  return simulate_sampled(model, loop, x0, options);
}

using docking_robots::dynamic_params;
using docking_robots::kinematic_params;

}  // namespace

TEST_CASE("a goal update equal to the goal changes nothing", "[goal-update]") {
  const Posed goal(1.5, -0.5, 3.0);  // near pi: the heading's representation matters
  SECTION("practical kinematic, from a start whose relative heading crosses pi") {
    using Loop = ControlLoop<PracticalKinematicControllerd>;
    Loop plain(kinematic_params(), practical_loop_params<double>());
    Loop updated(kinematic_params(), practical_loop_params<double>());
    plain.set_goal(goal);
    updated.set_goal(goal);
    Reestimated<Loop> reestimated{updated, goal};
    const Posed x0(0.2, 0.4, -3.0);
    const auto a = run(KinematicModeld{}, plain, x0, 30);
    const auto b = run(KinematicModeld{}, reestimated, x0, 30);
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      REQUIRE(a[k].command == b[k].command);
      REQUIRE(a[k].status == b[k].status);
    }
    for (const GoalUpdate r : reestimated.results) REQUIRE(r == GoalUpdate::kUpdated);
    CHECK(plain.switch_count() == updated.switch_count());
    CHECK(updated.goal_reached());
  }
  SECTION("practical dynamic") {
    using Loop = ControlLoop<PracticalDynamicControllerd>;
    Loop plain(dynamic_params(), practical_loop_params<double>());
    Loop updated(dynamic_params(), practical_loop_params<double>());
    plain.set_goal(goal);
    updated.set_goal(goal);
    Reestimated<Loop> reestimated{updated, goal};
    DynamicStated x0 = DynamicStated::Zero();
    x0.head<3>() = Posed(0.3, 1.0, -2.9);
    DynamicModelParamsd m;
    m.mass = 20;
    m.inertia = 0.8;
    const DynamicModeld model(m);
    const auto a = run(model, plain, x0, 30);
    const auto b = run(model, reestimated, x0, 30);
    for (std::size_t k = 0; k < a.size(); ++k) REQUIRE(a[k].command == b[k].command);
    CHECK(plain.switch_count() == updated.switch_count());
    CHECK(updated.goal_reached());
  }
  SECTION("paper dynamic") {
    using Loop = ControlLoop<DynamicControllerd>;
    DynamicModelParamsd m;
    m.mass = 20;
    m.inertia = 0.8;
    DynamicControllerParamsd p;
    p.model = m;
    Loop plain(p);
    Loop updated(p);
    plain.set_goal(goal);
    updated.set_goal(goal);
    Reestimated<Loop> reestimated{updated, goal};
    DynamicStated x0 = DynamicStated::Zero();
    x0.head<3>() = Posed(0.3, 1.0, 2.9);
    const DynamicModeld model(m);
    const auto a = run(model, plain, x0, 20);
    const auto b = run(model, reestimated, x0, 20);
    for (std::size_t k = 0; k < a.size(); ++k) REQUIRE(a[k].command == b[k].command);
    CHECK(plain.switch_count() == updated.switch_count());
  }
}

TEST_CASE(
    "after a goal update the command is the controller's at the state relative to the new "
    "goal with the heading followed continuously",
    "[goal-update]") {
  // The paper's kinematic controller: x1 = theta enters its command, so theta and theta - 2 pi
  // give different commands. The goal's heading moves across pi; the relative heading goes on
  // from 3.0 to 3.2, not to 3.2 - 2 pi.
  using Loop = ControlLoop<KinematicControllerd>;
  Loop loop;
  const Posed goal(0, 0, 0);
  REQUIRE(loop.set_goal(goal));
  const Posed robot(-0.4, 0.3, 3.0);
  loop.update(0, robot);
  const Law law = loop.law();
  const Posed moved(0.01, -0.02, -0.2);
  REQUIRE(loop.update_goal(moved) == GoalUpdate::kUpdated);
  CHECK(loop.goal() == moved);
  const auto out = loop.update(0.01, robot);
  const Posed relative = to_goal_frame(robot, moved);
  Posed continuous = relative;
  continuous[2] = 3.0 + 0.2;  // not the wrapped 3.2 - 2 pi
  REQUIRE(std::abs(wrap_angle(relative[2] - continuous[2])) < 1e-12);
  const auto expected = loop.controller().compute(continuous, law);
  CHECK(out.command == expected.input);
  const auto wrapped = loop.controller().compute(relative, law);
  CHECK_FALSE(out.command.isApprox(wrapped.input, 1e-6));  // the two do differ
  CHECK(loop.switch_count() == (expected.law != law ? 1 : 0));
}

TEST_CASE("noisy goal updates do not restart the manoeuvre", "[goal-update]") {
  // Estimates with 2 mm and 0.5 degree noise at every 50 Hz update, from a start facing away
  // from the goal's heading (relative heading pi - 0.003): re-wrapped estimates would put it on
  // either side of pi. No restart; the switch count and the end those of the noise-free run.
  const Posed goal(0.5, 0.2, 0.3);
  using Loop = ControlLoop<PracticalKinematicControllerd>;
  ControlLoopParamsd params = practical_loop_params<double>();
  params.goal_jump_distance = 0.05;
  params.goal_jump_heading = 10 * kDegree;
  Loop plain(kinematic_params(), params), noisy(kinematic_params(), params);
  plain.set_goal(goal);
  noisy.set_goal(goal);
  Reestimated<Loop> reestimated{noisy, goal, 0.002, 0.5 * kDegree};
  const Posed x0(-1.2, 0.4, goal[2] + kPi - 0.003);
  const auto a = run(KinematicModeld{}, plain, x0, 40);
  const auto b = run(KinematicModeld{}, reestimated, x0, 40);
  for (const GoalUpdate r : reestimated.results) REQUIRE(r == GoalUpdate::kUpdated);
  // the manoeuvre is the noise-free one: the same turn direction throughout the first second
  for (std::size_t k = 0; k < 50; ++k) {
    REQUIRE(a[k].command[1] != 0);
    CHECK((b[k].command[1] > 0) == (a[k].command[1] > 0));
  }
  CHECK(noisy.switch_count() == plain.switch_count());
  CHECK(noisy.goal_reached());
  const Posed end = b.back().state;
  CHECK(std::hypot(end[0] - goal[0], end[1] - goal[1]) < 0.02);
  CHECK(std::abs(wrap_angle(end[2] - goal[2])) < 3 * kDegree);
  // and a goal-reached latch (stop_at_goal) stays latched through later updates
  for (int k = 0; k < 10; ++k) {
    REQUIRE(noisy.update_goal(Posed(goal[0] + 0.004, goal[1], goal[2])) == GoalUpdate::kUpdated);
    noisy.update(100 + k, end);
    CHECK(noisy.goal_reached());
    CHECK(noisy.command().isZero());
  }
}

TEST_CASE("a goal update beyond a jump bound restarts the loop and says so", "[goal-update]") {
  ControlLoopParamsd params;
  params.goal_jump_distance = 0.05;
  params.goal_jump_heading = 0.1;
  params.stop_at_goal = true;
  ControlLoop<KinematicControllerd> loop({}, params);
  loop.set_goal(Posed(0, 0, 0));
  loop.update(0, Posed(0.001, 0, 0));
  REQUIRE(loop.goal_reached());
  CHECK(loop.update_goal(Posed(0.04, 0, 0.09)) == GoalUpdate::kUpdated);
  CHECK(loop.goal_reached());  // kept
  CHECK(loop.update_goal(Posed(0.04 + 0.051, 0, 0.09)) == GoalUpdate::kRestarted);
  CHECK_FALSE(loop.goal_reached());  // reset
  CHECK(loop.goal() == Posed(0.091, 0, 0.09));
  CHECK(loop.update_goal(Posed(0.091, 0, 0.09 - 0.11)) == GoalUpdate::kRestarted);
  // the heading's change is wrapped: pi - 0.05 to -pi + 0.05 is a change of 0.1
  loop.set_goal(Posed(0, 0, kPi - 0.04));
  CHECK(loop.update_goal(Posed(0, 0, -kPi + 0.04)) == GoalUpdate::kUpdated);
}

TEST_CASE("a goal update that moves exactly a jump bound is taken without a restart",
          "[goal-update]") {
  // "More than this" restarts: at the bound it is an update (0.5 and 0.25 are exact in binary).
  ControlLoopParamsd params;
  params.goal_jump_distance = 0.5;
  params.goal_jump_heading = 0.25;
  ControlLoop<KinematicControllerd> loop({}, params);
  loop.set_goal(Posed(0, 0, 0));
  loop.update(0, Posed(1, 0.2, 0.1));
  CHECK_FALSE(loop.is_jump(Posed(0.5, 0, 0)));
  CHECK_FALSE(loop.is_jump(Posed(0, 0, -0.25)));
  CHECK(loop.is_jump(Posed(0.5000001, 0, 0)));
  CHECK(loop.is_jump(Posed(0, 0, 0.2500001)));
  CHECK(loop.is_jump(Posed(0, 0, 2 * kPi + 0.26)));  // wrapped: 0.26
  CHECK_FALSE(loop.is_jump(Posed(0, 0, 2 * kPi + 0.24)));
  CHECK(loop.update_goal(Posed(0.5, 0, 0)) == GoalUpdate::kUpdated);
  CHECK(loop.update_goal(Posed(0.5, 0, 0.25)) == GoalUpdate::kUpdated);
  CHECK(loop.update_goal(Posed(0.5, -0.5, 0.25)) == GoalUpdate::kUpdated);
  CHECK(loop.update_goal(Posed(0.5, -0.5, 0)) == GoalUpdate::kUpdated);
  CHECK(loop.update_goal(Posed(0.5, 0.0000001, 0)) == GoalUpdate::kRestarted);
}

TEST_CASE("a new loop takes a stamped goal update of any time", "[goal-update]") {
  // No estimate taken yet, so none is older: a negative stamp (a clock started before the
  // loop's) is taken.
  ControlLoop<KinematicControllerd> loop;
  CHECK(loop.update_goal(Posed(0.01, 0, 0), -3.0) == GoalUpdate::kUpdated);
  CHECK(loop.goal() == Posed(0.01, 0, 0));
  CHECK(loop.update_goal(Posed(0.02, 0, 0), -4.0) == GoalUpdate::kStale);
}

TEST_CASE("stamped goal updates never move the goal back and bad ones are ignored",
          "[goal-update]") {
  ControlLoop<KinematicControllerd> loop;
  loop.set_goal(Posed(1, 0, 0));
  CHECK(loop.update_goal(Posed(1.01, 0, 0), 2.0) == GoalUpdate::kUpdated);
  CHECK(loop.update_goal(Posed(1.02, 0, 0), 1.5) == GoalUpdate::kStale);
  CHECK(loop.goal() == Posed(1.01, 0, 0));
  CHECK(loop.update_goal(Posed(1.03, 0, 0), 2.0) == GoalUpdate::kUpdated);  // same time: taken
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(loop.update_goal(Posed(nan, 0, 0), 3.0) == GoalUpdate::kRejected);
  CHECK(loop.update_goal(Posed(1, 0, 0), nan) == GoalUpdate::kRejected);
  CHECK(loop.update_goal(Posed(1, 0, std::numeric_limits<double>::infinity())) ==
        GoalUpdate::kRejected);
  CHECK(loop.goal() == Posed(1.03, 0, 0));
  loop.set_goal(Posed(2, 0, 0));  // a new goal forgets the stamp
  CHECK(loop.update_goal(Posed(2.01, 0, 0), 0.5) == GoalUpdate::kUpdated);
}

TEST_CASE("goal jump bounds are validated by name", "[goal-update]") {
  const double inf = std::numeric_limits<double>::infinity();
  ControlLoopParamsd p;
  CHECK_NOTHROW(p.validate());  // +inf by default
  p.goal_jump_distance = 0;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("ControlLoopParams::goal_jump_distance"));
  p.goal_jump_distance = inf;
  p.goal_jump_heading = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("ControlLoopParams::goal_jump_heading"));
  p.goal_jump_heading = -1;
  CHECK_THROWS_AS(ControlLoop<KinematicControllerd>({}, p), InvalidParameter);
}

TEST_CASE("static pose filter is the inverse-variance mean", "[pose-filter]") {
  StaticPoseFilterd filter;
  CHECK_FALSE(filter.has_estimate());
  CHECK(std::isinf(filter.position_sigma()));
  CHECK(std::isinf(filter.heading_sigma()));
  const std::vector<Posed> m = {Posed(1.00, 2.00, 0.10), Posed(1.03, 1.98, 0.14),
                                Posed(0.99, 2.01, 0.09), Posed(1.01, 2.00, 0.11)};
  const std::vector<double> sp = {0.02, 0.01, 0.005, 0.004}, sh = {0.03, 0.02, 0.02, 0.01};
  double wx = 0, sx = 0, sy = 0, wt = 0, st = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto r = filter.update(m[i], sp[i], sh[i]);
    CHECK(r == (i == 0 ? StaticPoseFilterd::Result::kStarted : StaticPoseFilterd::Result::kFused));
    wx += 1 / (sp[i] * sp[i]);
    sx += m[i][0] / (sp[i] * sp[i]);
    sy += m[i][1] / (sp[i] * sp[i]);
    wt += 1 / (sh[i] * sh[i]);
    st += m[i][2] / (sh[i] * sh[i]);
  }
  CHECK(filter.estimate()[0] == Approx(sx / wx).margin(1e-14));
  CHECK(filter.estimate()[1] == Approx(sy / wx).margin(1e-14));
  CHECK(filter.estimate()[2] == Approx(st / wt).margin(1e-14));
  CHECK(filter.position_sigma() == Approx(1 / std::sqrt(wx)).epsilon(1e-14));
  CHECK(filter.heading_sigma() == Approx(1 / std::sqrt(wt)).epsilon(1e-14));
  filter.reset();
  CHECK_FALSE(filter.has_estimate());
  // forgotten: no weight left, σ back to +inf and the estimate to zero
  CHECK(filter.position_sigma() == std::numeric_limits<double>::infinity());
  CHECK(filter.heading_sigma() == std::numeric_limits<double>::infinity());
  CHECK(filter.estimate() == Posed::Zero());
  // and the next measurement starts it afresh, its own σ the estimate's
  filter.update(Posed(0.3, -0.1, 0.2), 0.02, 0.05);
  CHECK(filter.position_sigma() == Approx(0.02).epsilon(1e-14));
  CHECK(filter.heading_sigma() == Approx(0.05).epsilon(1e-14));
}

TEST_CASE("static pose filter averages headings across pi without a 2 pi jump", "[pose-filter]") {
  StaticPoseFilterd filter;
  filter.update(Posed(0, 0, kPi - 0.01), 0.01, 0.02);
  filter.update(Posed(0, 0, -kPi + 0.03), 0.01, 0.02);  // 0.04 further on, across pi
  const double h = filter.estimate()[2];
  CHECK(std::abs(wrap_angle(h - (kPi + 0.01))) < 1e-12);
  CHECK(std::abs(h) <= kPi);
}

TEST_CASE("static pose filter judges each jump by its own channel's sigma", "[pose-filter]") {
  // After one measurement with sigma_p 1 mm and sigma_h 0.1 rad, the next one's difference has
  // sigma sqrt(2) * 0.1 = 0.141 rad in heading (the estimate's heading sigma, not its position
  // one: that would give 0.1, and 6 of it 0.6): 0.7 rad is 4.95 of it, within the default 6, so
  // fused.
  StaticPoseFilterd filter;
  filter.update(Posed(0, 0, 0), 0.001, 0.1);
  CHECK(filter.update(Posed(0, 0, 0.7), 0.001, 0.1) == StaticPoseFilterd::Result::kFused);
  // and in position the position's: 1 mm each, 8 mm is 5.7 sigma (fused), 9 mm 6.4 (restarted)
  StaticPoseFilterd other;
  other.update(Posed(0, 0, 0), 0.001, 0.1);
  CHECK(other.update(Posed(0.008, 0, 0), 0.001, 0.1) == StaticPoseFilterd::Result::kFused);
  StaticPoseFilterd third;
  third.update(Posed(0, 0, 0), 0.001, 0.1);
  CHECK(third.update(Posed(0, 0.009, 0), 0.001, 0.1) == StaticPoseFilterd::Result::kRestarted);
}

TEST_CASE("static pose filter takes any sigma whose inverse square is finite and no other",
          "[pose-filter]") {
  // The weight is 1 / sigma²: a sigma is refused exactly where that is not a finite positive
  // number, wherever it is in magnitude, and the estimate's sigma is 1 / sqrt(weight).
  const double just_in = std::sqrt(0.375 * std::numeric_limits<double>::min());  // 1/σ² = 1.2e308
  const double subnormal = 1e-160;  // σ² = 1e-320 > 0, but 1 / σ² overflows
  StaticPoseFilterd small;
  REQUIRE(std::isfinite(1 / (just_in * just_in)));
  REQUIRE_FALSE(std::isfinite(2 / (just_in * just_in)));  // within a factor 2 of overflowing
  CHECK(small.update(Posed(0, 0, 0), just_in, 0.01) == StaticPoseFilterd::Result::kStarted);
  CHECK(small.position_sigma() == Approx(just_in).epsilon(1e-14));
  StaticPoseFilterd tiny;
  REQUIRE(subnormal * subnormal > 0);
  CHECK(tiny.update(Posed(0, 0, 0), subnormal, 0.01) == StaticPoseFilterd::Result::kRejected);
  CHECK(tiny.update(Posed(0, 0, 0), 0.01, subnormal) == StaticPoseFilterd::Result::kRejected);
  CHECK_FALSE(tiny.has_estimate());
  // Sigmas above 1 (weights below 1) are as good as any: 2 m and 3 rad.
  StaticPoseFilterd coarse;
  CHECK(coarse.update(Posed(0, 0, 0), 2.0, 3.0) == StaticPoseFilterd::Result::kStarted);
  CHECK(coarse.position_sigma() == Approx(2.0).epsilon(1e-14));
  CHECK(coarse.heading_sigma() == Approx(3.0).epsilon(1e-14));
  // The first measurement's heading is wrapped into (-pi, pi] like every later estimate.
  StaticPoseFilterd turned;
  turned.update(Posed(1, 2, 4.0), 0.01, 0.01);
  CHECK(turned.estimate()[2] == Approx(4.0 - 2 * kPi).epsilon(1e-14));
  CHECK(turned.estimate().head<2>() == Eigen::Vector2d(1, 2));
}

TEST_CASE("static pose filter restarts on a jump and ignores bad measurements", "[pose-filter]") {
  StaticPoseFilterParamsd params;
  params.restart_sigmas = 4;
  StaticPoseFilterd filter(params);
  filter.update(Posed(0, 0, 0), 0.01, 0.01);
  // difference sigma sqrt(2) * 0.01: 5.5 sigma in x
  CHECK(filter.update(Posed(0.078, 0, 0), 0.01, 0.01) == StaticPoseFilterd::Result::kRestarted);
  CHECK(filter.estimate() == Posed(0.078, 0, 0));
  CHECK(filter.position_sigma() == Approx(0.01).epsilon(1e-14));
  CHECK(filter.heading_sigma() == Approx(0.01).epsilon(1e-14));  // as new: the measurement's
  // A restart with sigmas that differ takes each channel's own, as a first measurement does.
  StaticPoseFilterd uneven(params);
  uneven.update(Posed(0, 0, 0), 0.01, 0.03);
  REQUIRE(uneven.update(Posed(0.5, 0, 0), 0.02, 0.05) == StaticPoseFilterd::Result::kRestarted);
  CHECK(uneven.position_sigma() == Approx(0.02).epsilon(1e-14));
  CHECK(uneven.heading_sigma() == Approx(0.05).epsilon(1e-14));
  CHECK(filter.update(Posed(0.078, 0.05, 0), 0.01, 0.01) == StaticPoseFilterd::Result::kFused);
  CHECK(filter.update(Posed(0.078, 0.02, 0.2), 0.01, 0.01) ==
        StaticPoseFilterd::Result::kRestarted);  // heading
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Posed before = filter.estimate();
  CHECK(filter.update(Posed(nan, 0, 0), 0.01, 0.01) == StaticPoseFilterd::Result::kRejected);
  CHECK(filter.update(Posed(0, 0, 0), 0, 0.01) == StaticPoseFilterd::Result::kRejected);
  CHECK(filter.update(Posed(0, 0, 0), 0.01, inf) == StaticPoseFilterd::Result::kRejected);
  CHECK(filter.update(Posed(0, 0, 0), 1e-200, 0.01) == StaticPoseFilterd::Result::kRejected);
  CHECK(filter.estimate() == before);
  params.restart_sigmas = 0;
  CHECK_THROWS_WITH(StaticPoseFilterd(params),
                    Catch::Contains("StaticPoseFilterParams::restart_sigmas"));
  params.restart_sigmas = inf;
  CHECK_NOTHROW(StaticPoseFilterd(params));
}

TEST_CASE("static pose filter restarts exactly beyond restart_sigmas of the difference's sigma",
          "[pose-filter]") {
  // After one measurement of sigma 0.01 the estimate's sigma is 0.01, so the difference with
  // another of sigma 0.01 has sigma sqrt(2) 0.01: the gate at 4 sigma is 0.05657 in x, y, theta.
  StaticPoseFilterParamsd params;
  params.restart_sigmas = 4;
  const double gate = 4 * std::sqrt(2.0) * 0.01;
  for (int channel = 0; channel < 3; ++channel) {
    for (const double factor : {0.99, 1.01}) {
      StaticPoseFilterd filter(params);
      filter.update(Posed(0, 0, 0), 0.01, 0.01);
      Posed m(0, 0, 0);
      m[channel] = factor * gate;
      INFO("channel " << channel << " at " << factor << " of the gate");
      CHECK(filter.update(m, 0.01, 0.01) == (factor < 1 ? StaticPoseFilterd::Result::kFused
                                                        : StaticPoseFilterd::Result::kRestarted));
    }
  }
}

TEST_CASE("static pose filter fuses a measurement exactly at the gate", "[pose-filter]") {
  // Exact in binary: sigma 1 then 0.75 in position (difference sigma 1.25, gate 5 at 4 sigma),
  // 0.25 then 0.1875 in heading (difference sigma 0.3125, gate 1.25).
  StaticPoseFilterParamsd params;
  params.restart_sigmas = 4;
  for (const Posed& at_gate : {Posed(5, 0, 0), Posed(0, 5, 0), Posed(0, 0, 1.25), Posed(-5, 0, 0),
                               Posed(0, -5, 0), Posed(0, 0, -1.25)}) {
    StaticPoseFilterd filter(params);
    filter.update(Posed(0, 0, 0), 1.0, 0.25);
    INFO(at_gate.transpose());
    CHECK(filter.update(at_gate, 0.75, 0.1875) == StaticPoseFilterd::Result::kFused);
  }
}

TEST_CASE("static pose filter's error has the sigma it reports and beats the last measurement",
          "[pose-filter]") {
  // A dock seen from 2 m down to 0.05 m, sigma 2 mm + 1 % of the distance, 0.5 + 0.5 deg per m.
  std::mt19937_64 gen{7};
  std::normal_distribution<double> n(0, 1);
  const Posed dock(0.3, -0.2, 1.0);
  const int trials = 2000, count = 60;
  double ex = 0, eh = 0, reported_p = 0, reported_h = 0;
  for (int trial = 0; trial < trials; ++trial) {
    StaticPoseFilterd filter;
    for (int i = 0; i < count; ++i) {
      const double d = 2.0 - (2.0 - 0.05) * i / (count - 1);
      const double sp = 0.002 + 0.01 * d, sh = (0.5 + 0.5 * d) * kDegree;
      filter.update(Posed(dock[0] + sp * n(gen), dock[1] + sp * n(gen), dock[2] + sh * n(gen)), sp,
                    sh);
    }
    ex += std::pow(filter.estimate()[0] - dock[0], 2);
    eh += std::pow(wrap_angle(filter.estimate()[2] - dock[2]), 2);
    reported_p = filter.position_sigma();
    reported_h = filter.heading_sigma();
  }
  const double measured_p = std::sqrt(ex / trials), measured_h = std::sqrt(eh / trials);
  // 2000 trials: the sample sigma is within about 3 % of the true one (1.6 % standard error)
  CHECK(measured_p == Approx(reported_p).epsilon(0.06));
  CHECK(measured_h == Approx(reported_h).epsilon(0.06));
  CHECK(reported_p < 0.002 + 0.01 * 0.05);
  CHECK(reported_h < (0.5 + 0.5 * 0.05) * kDegree);
}
