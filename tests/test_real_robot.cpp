// Goal poses, angle wrapping, differential drive, input limits, the control-loop object and
// sampled-data behaviour.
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
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A rigid motion of the plane applied to a pose: rotate by phi about the origin, then shift.
Posed moved(const Posed& p, double phi, double tx, double ty) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * p[0] - s * p[1] + tx, s * p[0] + c * p[1] + ty, p[2] + phi};
}

template <typename Controller>
typename Controller::Input first_command(const typename Controller::State& state,
                                         const Posed& goal) {
  ControlLoop<Controller> loop;
  REQUIRE(loop.set_goal(goal));
  return loop.update(0.0, state).command;
}

}  // namespace

TEST_CASE("wrap_angle maps into the half-open interval minus pi to pi", "[goal]") {
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK_THAT(wrap_angle(3 * kPi / 2), Catch::Matchers::WithinAbs(-kPi / 2, 1e-15));
  CHECK_THAT(wrap_angle(-7.0), Catch::Matchers::WithinAbs(-7.0 + 2 * kPi, 1e-15));
  CHECK(wrap_angle(0.25) == 0.25);
  auto gen = test_support::rng(20);
  std::uniform_real_distribution<double> dist(-1000, 1000);
  for (int i = 0; i < 10000; ++i) {
    const double a = dist(gen), w = wrap_angle(a);
    CHECK(w > -kPi);
    CHECK(w <= kPi);
    CHECK(std::abs(std::remainder(a - w, 2 * kPi)) < 1e-12);
  }
}

TEST_CASE("moving start and goal together leaves the commands unchanged", "[goal]") {
  auto gen = test_support::rng(21);
  std::uniform_real_distribution<double> dist(-5, 5);
  for (int i = 0; i < 200; ++i) {
    const Posed start(dist(gen), dist(gen), dist(gen));
    const Posed goal(dist(gen), dist(gen), dist(gen));
    const double phi = dist(gen), tx = dist(gen), ty = dist(gen);
    const Velocityd a = first_command<KinematicControllerd>(start, goal);
    const Velocityd b =
        first_command<KinematicControllerd>(moved(start, phi, tx, ty), moved(goal, phi, tx, ty));
    CHECK((a - b).norm() < 1e-8 * (1 + a.norm()));
    DynamicStated sa, sb;
    sa << start, 0.3, -0.2;
    sb << moved(start, phi, tx, ty), 0.3, -0.2;
    const Wrenchd fa = first_command<DynamicControllerd>(sa, goal);
    const Wrenchd fb = first_command<DynamicControllerd>(sb, moved(goal, phi, tx, ty));
    CHECK((fa - fb).norm() < 1e-8 * (1 + fa.norm()));
  }
}

TEST_CASE("theta and theta plus 2 pi k give identical commands", "[goal]") {
  auto gen = test_support::rng(22);
  std::uniform_real_distribution<double> dist(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const Posed goal(dist(gen), dist(gen), dist(gen));
    DynamicStated s;
    s << dist(gen), dist(gen), dist(gen), 0.1, 0.2;
    const Wrenchd base = first_command<DynamicControllerd>(s, goal);
    for (int k : {-50, -3, -1, 1, 2, 7, 100}) {
      DynamicStated t = s;
      t[state_index::kTheta] += 2 * kPi * k;
      const Wrenchd w = first_command<DynamicControllerd>(t, goal);
      // Adding 2 pi k is exact only to |2 pi k| ulp: the commands agree to that rounding.
      CHECK((w - base).norm() < 1e-10 * std::abs(k) * (1 + base.norm()));
    }
  }
}

TEST_CASE("crossing plus or minus pi causes no jump in omega", "[goal]") {
  // The robot at (1, 0.5) turns at a constant rate through theta_rel = +-pi. The loop follows the
  // heading continuously, so x1 does not jump by 2 pi and omega changes by a step's worth only.
  // A stateless controller fed the wrapped heading jumps; that is what the loop avoids.
  ControlLoop<KinematicControllerd> loop;
  const KinematicControllerd stateless;
  double previous = 0, stateless_previous = 0, max_step = 0, stateless_max_step = 0;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double theta = kPi - 0.1 + 0.2 * k / n;  // through pi, measured wrapped
    const Posed pose(1.0, 0.5, wrap_angle(theta));
    const double omega = loop.update(0.01 * k, pose).command[input_index::kAngular];
    const double stateless_omega = stateless(pose)[input_index::kAngular];
    if (k > 0) {
      max_step = std::max(max_step, std::abs(omega - previous));
      stateless_max_step =
          std::max(stateless_max_step, std::abs(stateless_omega - stateless_previous));
    }
    previous = omega;
    stateless_previous = stateless_omega;
  }
  INFO("max step " << max_step << ", wrapped stateless max step " << stateless_max_step);
  CHECK(max_step < 0.05);
  CHECK(stateless_max_step > 1.0);
}

TEMPLATE_TEST_CASE("differential drive transforms round-trip and match hand values", "[drive]",
                   float, double) {
  using S = TestType;
  DifferentialDriveParams<S> p;
  p.wheel_radius = S(0.1);
  p.track_width = S(0.5);
  const DifferentialDrive<S> drive(p);
  // v = 1, omega = 2: wheels at (1 - 0.5) / 0.1 = 5 and (1 + 0.5) / 0.1 = 15 rad/s.
  const WheelSpeeds<S> w = drive.wheel_speeds(Velocity<S>(S(1), S(2)));
  CHECK(std::abs(w[wheel_index::kLeft] - S(5)) < S(1e-5));
  CHECK(std::abs(w[wheel_index::kRight] - S(15)) < S(1e-5));
  // F = 10 N, N = 2 N m: tau = 0.05 (10 -+ 8) = (0.1, 0.9) N m.
  const WheelTorques<S> tau = drive.wheel_torques(Wrench<S>(S(10), S(2)));
  CHECK(std::abs(tau[wheel_index::kLeft] - S(0.1)) < S(1e-5));
  CHECK(std::abs(tau[wheel_index::kRight] - S(0.9)) < S(1e-5));
  auto gen = test_support::rng(23);
  for (int i = 0; i < 1000; ++i) {
    const auto vel = test_support::uniform<Velocity<S>>(gen, -3, 3);
    CHECK((drive.velocity(drive.wheel_speeds(vel)) - vel).norm() <
          S(20) * test_support::tight<S>());
    const auto wrench = test_support::uniform<Wrench<S>>(gen, -30, 30);
    CHECK((drive.wrench(drive.wheel_torques(wrench)) - wrench).norm() <
          S(200) * test_support::tight<S>());
    const auto speeds = test_support::uniform<WheelSpeeds<S>>(gen, -30, 30);
    CHECK((drive.wheel_speeds(drive.velocity(speeds)) - speeds).norm() <
          S(200) * test_support::tight<S>());
    const auto torques = test_support::uniform<WheelTorques<S>>(gen, -30, 30);
    CHECK((drive.wheel_torques(drive.wrench(torques)) - torques).norm() <
          S(200) * test_support::tight<S>());
  }
}

TEST_CASE("wheel limits bound each wheel and keep the direction when asked", "[drive]") {
  DifferentialDriveParamsd p;
  p.max_wheel_speed = 10;
  p.max_wheel_torque = 1;
  const DifferentialDrived keep(p);
  p.mode = LimitMode::kClamp;
  const DifferentialDrived clamp(p);
  auto gen = test_support::rng(24);
  for (int i = 0; i < 1000; ++i) {
    const auto vel = test_support::uniform<Velocityd>(gen, -4, 4);
    const Velocityd kept = keep.achievable_velocity(vel);
    const Velocityd clamped = clamp.achievable_velocity(vel);
    CHECK(keep.wheel_speeds(kept).cwiseAbs().maxCoeff() <= 10 * (1 + 1e-12));
    CHECK(clamp.wheel_speeds(clamped).cwiseAbs().maxCoeff() <= 10 * (1 + 1e-12));
    // Same direction: zero cross product and a non-negative dot product.
    CHECK(std::abs(kept[0] * vel[1] - kept[1] * vel[0]) < 1e-12 * (1 + vel.squaredNorm()));
    CHECK(kept.dot(vel) >= 0);
    if (keep.wheel_speeds(vel).cwiseAbs().maxCoeff() <= 10) {
      CHECK((kept - vel).norm() < 1e-12);  // inside the limits nothing changes
      CHECK((clamped - vel).norm() < 1e-12);
    }
    const auto wrench = test_support::uniform<Wrenchd>(gen, -40, 40);
    const Wrenchd w = keep.achievable_wrench(wrench);
    CHECK(keep.wheel_torques(w).cwiseAbs().maxCoeff() <= 1 * (1 + 1e-12));
    CHECK(std::abs(w[0] * wrench[1] - w[1] * wrench[0]) < 1e-10 * (1 + wrench.squaredNorm()));
    CHECK(clamp.wheel_torques(clamp.achievable_wrench(wrench)).cwiseAbs().maxCoeff() <= 1 + 1e-12);
  }
}

TEST_CASE("input limits clamp or keep direction and never pass NaN", "[limits]") {
  WrenchLimitsd clamp{10, 2, LimitMode::kClamp};
  WrenchLimitsd keep{10, 2, LimitMode::kPreserveDirection};
  CHECK(limit(Wrenchd(20, 1), clamp) == Wrenchd(10, 1));
  CHECK((limit(Wrenchd(20, 1), keep) - Wrenchd(10, 0.5)).norm() < 1e-15);
  CHECK((limit(Wrenchd(5, -4), keep) - Wrenchd(2.5, -2)).norm() < 1e-15);
  CHECK(limit(Wrenchd(3, 1), keep) == Wrenchd(3, 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& limits : {clamp, keep}) {
    CHECK(limit(Wrenchd(nan, 1), limits).allFinite());
    CHECK(limit(Wrenchd(inf, -inf), limits).allFinite());
    CHECK(limit(Wrenchd(inf, 1), limits)[0] == 10);
  }
  const VelocityLimitsd vlim{0.5, 1.0, LimitMode::kPreserveDirection};
  CHECK((limit(Velocityd(1.0, 1.0), vlim) - Velocityd(0.5, 0.5)).norm() < 1e-15);
}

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
  // The sampled run matches the continuous one of README: one switch, near 1.67 s.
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

TEST_CASE("sampled dynamic control converges at 1 kHz 100 Hz and 20 Hz", "[sampled]") {
  // The continuous dynamic model (RK4 at 1 ms inside each period) under the dynamic and the
  // velocity-tracked kinematic controllers, the command held over each control period.
  for (double period : {0.001, 0.01, 0.05}) {
    INFO("control period " << period << " s");
    DynamicStated s;
    s << 0, 2, 0, 0, 0;
    ControlLoop<DynamicControllerd> dynamic;
    simulate_sampled(DynamicModeld{}, dynamic, s, {period, 1e-3, 40.0});
    CHECK(dynamic.goal_reached());
    CHECK(dynamic.switch_count() == 1);
    ControlLoop<TrackedKinematicControllerd> kinematic;
    simulate_sampled(DynamicModeld{}, kinematic, s, {period, 1e-3, 40.0});
    CHECK(kinematic.goal_reached());
    CHECK(kinematic.switch_count() == 1);
  }
}

TEST_CASE("sampled velocity tracking diverges beyond its discrete stability bound", "[sampled]") {
  // Holding F = kF (v_ref - v) over T gives v a discrete pole 1 - kF T / m: unstable for
  // T > 2 m / kF = 0.1 s with Table 1. At 5 Hz the tracked kinematic loop blows up; the
  // dynamic controller, whose gains are slow, still parks (README: up to T = 1 s).
  DynamicStated s;
  s << 0, 2, 0, 0, 0;
  ControlLoop<TrackedKinematicControllerd> kinematic;
  const auto k = simulate_sampled(DynamicModeld{}, kinematic, s, {0.2, 1e-3, 40.0});
  CHECK_FALSE(kinematic.goal_reached());
  CHECK(k.back().state.head<2>().norm() > 10.0);
  ControlLoop<DynamicControllerd> dynamic;
  simulate_sampled(DynamicModeld{}, dynamic, s, {0.2, 1e-3, 40.0});
  CHECK(dynamic.goal_reached());
}
