// The comparison's baselines (studies/baselines): Nav2's graceful controller against the values
// of navigation2's own tests (test_graceful_controller.cpp, test_egopolar.cpp at a3a97043), the
// polar law against values worked by hand from move_to_pose.py, and both parking the kinematic
// robot through the library's sampled loop; opennav_docking's approach against its sources'
// defaults and its pose filter's test (test_pose_filter.cpp), and its docking server's rules.
#include <catch2/catch.hpp>
#include <cmath>

#include "graceful.hpp"
#include "opennav_docking.hpp"
#include "polar.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/sampled_simulation.hpp"

namespace uc = unicycle_control;
using baselines::GracefulParams;
using baselines::PolarParams;

namespace {

// navigation2's test fixture SCLFixture(1.0, 10.0, 0.2, 2.0, 0.1, 2.5, 0.0, 1.0, 1.0).
GracefulParams nav2_test_params() {
  GracefulParams p;
  p.k_phi = 1.0;
  p.k_delta = 10.0;
  p.beta = 0.2;
  p.lambda = 2.0;
  p.slowdown_radius = 0.1;
  p.deceleration_max = 2.5;
  p.v_linear_min = 0.0;
  p.v_linear_max = 1.0;
  p.v_angular_max = 1.0;
  return p;
}

}  // namespace

TEST_CASE("graceful egocentric polar coordinates match navigation2's test values", "[baselines]") {
  // test_egopolar.cpp, constructorFromPoses (navigation2 computes in float; EXPECT_FLOAT_EQ).
  const auto e = baselines::EgoPolar::of(uc::Posed(3.0, 4.0, 0.8), uc::Posed(1.0, 1.0, -0.2));
  CHECK(e.r == Approx(3.6055512428283691).epsilon(1e-7));
  CHECK(e.phi == Approx(-0.18279374837875384).epsilon(1e-6));
  CHECK(e.delta == Approx(-1.1827937483787536).epsilon(1e-6));
  // constructorFromPose: target (3, 3, pi) from the origin.
  const auto f = baselines::EgoPolar::of(uc::Posed(3.0, 3.0, EIGEN_PI), uc::Posed::Zero());
  CHECK(f.r == Approx(4.2426405).epsilon(1e-7));
  CHECK(f.phi == Approx(2.3561945).epsilon(1e-7));
  CHECK(f.delta == Approx(-EIGEN_PI / 4).epsilon(1e-7));
}

TEST_CASE("graceful curvature and velocity match navigation2's test values", "[baselines]") {
  const GracefulParams p = nav2_test_params();
  const uc::Posed origin = uc::Posed::Zero();
  // test_graceful_controller.cpp, calculateCurvature and calculateRegularVelocity.
  const auto a = baselines::EgoPolar::of(uc::Posed(0.0, 5.0, 0.0), origin);
  CHECK(baselines::graceful_curvature(p, a.r, a.phi, a.delta) == Approx(5.407042).margin(1e-4));
  const auto b = baselines::EgoPolar::of(uc::Posed(4.5, -2.17, -0.785), origin);
  CHECK(baselines::graceful_curvature(p, b.r, b.phi, b.delta) == Approx(-0.416228).margin(1e-4));
  const uc::Velocityd va = baselines::graceful_velocity(p, uc::Posed(0.0, 5.0, 0.0), origin);
  CHECK(va[0] == Approx(0.1460446).margin(1e-4));
  CHECK(va[1] == Approx(0.7896695).margin(1e-4));
  const uc::Velocityd vb = baselines::graceful_velocity(p, uc::Posed(4.5, -2.17, -0.785), origin);
  CHECK(vb[0] == Approx(0.96651200).margin(1e-4));
  CHECK(vb[1] == Approx(-0.4022844).margin(1e-4));
}

TEST_CASE("graceful rotation in place keeps the minimum turn rate and the sign", "[baselines]") {
  const GracefulParams p;  // rotation_scaling_factor 0.5, v_angular_max 1, min in place 0.25
  CHECK(baselines::rotate_to_target(p, 1.2) == uc::Velocityd(0.0, 0.6));
  CHECK(baselines::rotate_to_target(p, -0.1) == uc::Velocityd(0.0, -0.25));
  CHECK(baselines::rotate_to_target(p, 0.3)[1] == 0.25);
}

TEST_CASE("graceful loop turns first, then drives, then turns in place at the goal",
          "[baselines]") {
  GracefulParams p;
  p.xy_goal_tolerance = 0.01;
  p.yaw_goal_tolerance = EIGEN_PI / 180;
  baselines::GracefulLoop loop(p);
  loop.set_goal(uc::Posed::Zero());
  // Goal straight behind: an initial rotation (v = 0) towards it.
  const auto first = loop.update(0.0, uc::Posed(1.0, 0.0, 0.0));
  CHECK(first.command[0] == 0.0);
  CHECK(std::abs(first.command[1]) > 0.0);
  // Within 1 cm but 0.5 rad off: rotation in place towards the goal heading (negative here).
  const auto last = loop.update(0.0, uc::Posed(0.005, 0.0, 0.5));
  CHECK(last.command[0] == 0.0);
  CHECK(last.command[1] < 0.0);
  // Within both tolerances: stop.
  const auto done = loop.update(0.0, uc::Posed(0.005, 0.0, 0.01));
  CHECK(done.command == uc::Velocityd::Zero());
  CHECK(done.status == uc::LoopStatus::kGoalReached);
}

TEST_CASE("polar law matches values worked by hand from move_to_pose", "[baselines]") {
  PolarParams p;
  p.max_speed = 1e9;  // no clipping for the law's own values
  p.max_turn_rate = 1e9;
  // Goal straight ahead, same heading: rho = 1, alpha = beta = 0.
  CHECK(baselines::polar_command(p, 1.0, 0.0, 0.0, 0.0) == uc::Velocityd(9.0, 0.0));
  // Goal to the left with heading pi/2: alpha = pi/2 (not past pi/2), beta = 0.
  const uc::Velocityd left = baselines::polar_command(p, 0.0, 1.0, 0.0, EIGEN_PI / 2);
  CHECK(left[0] == Approx(9.0).epsilon(1e-15));
  CHECK(left[1] == Approx(15.0 * EIGEN_PI / 2).epsilon(1e-15));
  // Goal behind: alpha = angle_mod(pi) = -pi, so alpha is recomputed from the reversed line of
  // sight (0) and v is negated.
  const uc::Velocityd back = baselines::polar_command(p, -2.0, 0.0, 0.0, 0.0);
  CHECK(back[0] == -18.0);
  CHECK(back[1] == 0.0);
  // beta's sign: goal ahead, goal heading 0.5, robot heading 0: alpha 0, beta 0.5, w = -3 * 0.5.
  CHECK(baselines::polar_command(p, 1.0, 0.0, 0.0, 0.5)[1] == Approx(-1.5).epsilon(1e-15));
  // Clipping each command to its own bound, keeping the sign.
  PolarParams clipped;
  clipped.max_speed = 1.0;
  clipped.max_turn_rate = 2.0;
  const uc::Velocityd c = baselines::polar_command(clipped, 0.0, 1.0, 0.0, EIGEN_PI / 2);
  CHECK(c == uc::Velocityd(1.0, 2.0));
  CHECK(baselines::angle_mod(EIGEN_PI) == Approx(-EIGEN_PI).epsilon(1e-15));
  CHECK(baselines::angle_mod(-4.0) == Approx(2.28318531).epsilon(1e-8));  // angle.py's doctest
}

TEST_CASE("both baselines bring the kinematic robot to the goal through the sampled loop",
          "[baselines]") {
  // 100 Hz, |v| <= 1 m/s and |w| <= 2 rad/s. Graceful parks within 1 cm and 1 degree. The polar
  // law, as move_to_pose.py runs it, gets within a few centimetres: it stops on distance alone
  // (1 mm), so the heading may still be off there, and at 100 Hz near the goal its forward /
  // backward switch at |alpha| = pi/2 can settle into a two-sample cycle (seen from two of these
  // three starts: 2-3 cm away, the command alternating). The comparison measures how often.
  const uc::SampledSimulationOptionsd options{0.01, 1e-3, 60.0};
  const auto perfect = [](double, const uc::Posed& s) { return s; };
  const auto ideal = [](double, const uc::Posed&, const uc::Velocityd& c) { return c; };
  for (const uc::Posed& start :
       {uc::Posed(3.0, 2.0, 0.5), uc::Posed(-4.0, 1.0, -2.0), uc::Posed(0.0, 2.0, 0.0)}) {
    INFO("start " << start.transpose());
    GracefulParams gp;
    gp.v_linear_max = 1.0;
    gp.v_angular_max = 2.0;
    gp.xy_goal_tolerance = 0.01;
    gp.yaw_goal_tolerance = EIGEN_PI / 180;
    baselines::GracefulLoop graceful(gp);
    graceful.set_goal(uc::Posed::Zero());
    double graceful_peak_v = 0;
    double graceful_peak_w = 0;
    const uc::Posed g = uc::run_sampled(
        uc::KinematicModeld{}, graceful, start, options, perfect, ideal, [&](const auto& r) {
          graceful_peak_v = std::max(graceful_peak_v, std::abs(r.command[0]));
          graceful_peak_w = std::max(graceful_peak_w, std::abs(r.command[1]));
        });
    CHECK(std::hypot(g[0], g[1]) <= 0.01);
    CHECK(std::abs(uc::wrap_angle(g[2])) <= EIGEN_PI / 180 + 1e-12);
    CHECK(graceful_peak_v <= 1.0);  // the law keeps its own speed limit
    // Nav2's rotateToTarget does not clamp to v_angular_max (the controller server's limits do
    // that): in place it turns at up to rotation_scaling_factor * pi * v_angular_max.
    CHECK(graceful_peak_w <= gp.rotation_scaling_factor * EIGEN_PI * gp.v_angular_max);
    PolarParams pp;
    pp.max_speed = 1.0;
    pp.max_turn_rate = 2.0;
    baselines::PolarLoop polar(pp);
    polar.set_goal(uc::Posed::Zero());
    const uc::Posed q = uc::run_sampled(uc::KinematicModeld{}, polar, start, options, perfect,
                                        ideal, [](const auto&) {});
    CHECK(std::hypot(q[0], q[1]) <= 0.05);
  }
}

TEST_CASE("graceful backward egocentric polar coordinates match navigation2's test values",
          "[baselines]") {
  // test_egopolar.cpp, constructorFromPosesBackward.
  const auto e =
      baselines::EgoPolar::of(uc::Posed(-3.0, -4.0, 0.8), uc::Posed(1.0, 1.0, -0.2), true);
  CHECK(e.r == Approx(6.4031243).epsilon(1e-7));
  CHECK(e.phi == Approx(-0.096055523).margin(1e-6));  // navigation2's float rounding
  CHECK(e.delta == Approx(-1.0960555).margin(1e-6));
}

TEST_CASE("graceful backwards drives with v below zero and mirrors the forward command",
          "[baselines]") {
  // A target straight behind, turned by pi, is the forward case seen from the other end:
  // calculateRegularVelocity negates both the curvature and v.
  const GracefulParams p = nav2_test_params();
  const uc::Velocityd fwd =
      baselines::graceful_velocity(p, uc::Posed(2.0, 0.5, 0.3), uc::Posed::Zero());
  const uc::Velocityd back = baselines::graceful_velocity(
      p, uc::Posed(-2.0, -0.5, 0.3), uc::Posed::Zero(), true);  // rotated by pi about the robot
  CHECK(back[0] == Approx(-fwd[0]).margin(1e-12));
  CHECK(back[1] == Approx(fwd[1]).margin(1e-12));
  CHECK(back[0] < 0);
}

TEST_CASE("opennav docking defaults are its sources' values", "[baselines]") {
  // controller.cpp, parameter_handler.cpp, simple_charging_dock.cpp, docking_server.cpp
  const baselines::OpennavDockingParams p;
  CHECK(p.k_phi == 3.0);
  CHECK(p.k_delta == 2.0);
  CHECK(p.beta == 0.4);
  CHECK(p.lambda == 2.0);
  CHECK(p.v_linear_min == 0.1);
  CHECK(p.v_linear_max == 0.25);
  CHECK(p.v_angular_max == 0.75);
  CHECK(p.slowdown_radius == 0.25);
  CHECK(p.deceleration_max == 2.5);
  CHECK(p.initial_perception_timeout == 5.0);
  CHECK(p.dock_approach_timeout == 30.0);
  CHECK(p.undock_linear_tolerance == 0.05);
  CHECK(p.undock_angular_tolerance == 0.05);
  CHECK(p.max_retries == 3);
  CHECK(p.docking_threshold == 0.05);
  CHECK(p.staging_x_offset == -0.7);
  CHECK(p.staging_yaw_offset == 0.0);
  CHECK(p.filter_coef == 0.1);
  CHECK(p.external_detection_timeout == 1.0);
  CHECK(p.backward_projection == 0.25);
  const GracefulParams law = p.law();
  CHECK(law.k_phi == 3.0);
  CHECK(law.v_linear_max == 0.25);
  CHECK(law.slowdown_radius == 0.25);
}

TEST_CASE("opennav pose filter matches navigation2's test values", "[baselines]") {
  // test_pose_filter.cpp: coef 0.5, timeout 1 s
  baselines::OpennavPoseFilter filter(0.5, 1.0);
  uc::Posed pose = filter.update(uc::Posed(1.0, 3.0, 0.0), 1.0);
  CHECK(pose == uc::Posed(1.0, 3.0, 0.0));
  pose = filter.update(uc::Posed(2.0, 4.0, 0.5), 1.0 + 500e-9);
  CHECK(pose[0] == Approx(1.5).margin(1e-4));
  CHECK(pose[1] == Approx(3.5).margin(1e-4));
  CHECK(pose[2] == Approx(0.25).margin(1e-4));
  pose = filter.update(uc::Posed(2.0, 4.0, 0.5), 1.0 + 500e-9);  // the same measurement again
  CHECK(pose[0] == Approx(1.75).margin(1e-4));
  CHECK(pose[1] == Approx(3.75).margin(1e-4));
  CHECK(pose[2] == Approx(0.375).margin(1e-4));
  pose = filter.update(uc::Posed(2.0, 4.0, 0.5), 3.0);  // past the timeout: the measurement
  CHECK(pose[0] == Approx(2.0).margin(1e-4));
  CHECK(pose[1] == Approx(4.0).margin(1e-4));
  baselines::OpennavPoseFilter none(0.0, 1.0);
  CHECK(none.update(uc::Posed(1.0, 3.0, 0.2), 1.0) == uc::Posed(1.0, 3.0, 0.2));
  // the yaw's slerp goes the short way round pi
  baselines::OpennavPoseFilter wrap(0.5, 1.0);
  wrap.update(uc::Posed(0, 0, EIGEN_PI - 0.1), 0);
  CHECK(std::abs(uc::wrap_angle(wrap.update(uc::Posed(0, 0, -EIGEN_PI + 0.1), 0)[2] - EIGEN_PI)) <
        1e-12);
}

TEST_CASE("opennav docking loop: the staging pose, the projected target, the docked check",
          "[baselines]") {
  baselines::OpennavDockingParams p;
  const uc::Posed dock(1.0, 2.0, 0.5);
  baselines::OpennavDockingLoop loop(p, dock);
  // getStagingPose: 0.7 m behind the dock along its yaw
  CHECK(loop.staging_pose()[0] == Approx(1.0 - 0.7 * std::cos(0.5)).margin(1e-15));
  CHECK(loop.staging_pose()[1] == Approx(2.0 - 0.7 * std::sin(0.5)).margin(1e-15));
  // no detection yet: waits (zero), then gives up after initial_perception_timeout
  const uc::Posed robot(1.0 - 1.0 * std::cos(0.5), 2.0 - 1.0 * std::sin(0.5), 0.5);
  CHECK(loop.update(0.0, robot).command.isZero());
  CHECK(loop.update(5.0, robot).status == uc::LoopStatus::kRunning);
  CHECK(loop.update(5.02, robot).status == uc::LoopStatus::kSafetyStop);
  CHECK(loop.failure() == baselines::OpennavFailure::kFailedToDetectDock);

  baselines::OpennavDockingLoop approach(p, dock);
  approach.perceive(dock, 0.0);
  // on the axis facing the dock, 1 m out: the target 1.25 m ahead, straight: full speed, no turn
  const auto out = approach.update(0.0, robot);
  CHECK(out.command[0] == Approx(0.25).margin(1e-12));
  CHECK(out.command[1] == Approx(0.0).margin(1e-12));
  // inside docking_threshold of the (filtered) dock pose: docked, zero from then on
  const uc::Posed close(1.0 - 0.049 * std::cos(0.5), 2.0 - 0.049 * std::sin(0.5), 0.5);
  const auto docked = approach.update(0.02, close);
  CHECK(docked.command.isZero());
  CHECK(docked.status == uc::LoopStatus::kGoalReached);
  CHECK(approach.docked());
  CHECK(approach.update(0.04, robot).command.isZero());

  // backwards: the robot's rear to the dock, v < 0
  p.dock_backwards = true;
  baselines::OpennavDockingLoop back(p, dock);
  back.perceive(dock, 0.0);
  const uc::Posed rear(robot[0], robot[1], 0.5 + EIGEN_PI);
  const auto b = back.update(0.0, rear);
  CHECK(b.command[0] == Approx(-0.25).margin(1e-12));
  CHECK(b.command[1] == Approx(0.0).margin(1e-9));
}

TEST_CASE("opennav docking loop retries after its approach timeout and then gives up",
          "[baselines]") {
  baselines::OpennavDockingParams p;
  p.max_retries = 1;
  const uc::Posed dock = uc::Posed::Zero();
  baselines::OpennavDockingLoop loop(p, dock);
  const uc::Posed stuck(-0.3, 0.0, 0.0);  // a robot that never moves, short of the dock
  double t = 0;
  loop.perceive(dock, t);
  loop.update(t, stuck);
  t = 30.0 + 0.02;  // past dock_approach_timeout
  loop.perceive(dock, t);
  loop.update(t, stuck);  // FailedToControl: the first retry, back to the staging pose
  CHECK(loop.retries() == 1);
  const auto reset = loop.update(t + 0.02, stuck);
  CHECK(reset.command[0] < 0);  // resetApproach backs out to the staging pose, 0.7 m out
  // at the staging pose: the approach again
  loop.perceive(dock, t + 0.04);
  const auto again = loop.update(t + 0.04, uc::Posed(-0.7, 0.0, 0.0));
  CHECK(again.command[0] > 0);
  CHECK(again.status == uc::LoopStatus::kRunning);
  // a stale detection (older than external_detection_timeout) is a failure: retries used up
  const auto lost = loop.update(t + 1.1, uc::Posed(-0.7, 0.0, 0.0));
  CHECK(lost.status == uc::LoopStatus::kSafetyStop);
  CHECK(loop.failure() == baselines::OpennavFailure::kFailedToDetectDock);
}
