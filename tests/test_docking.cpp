// DockingLoop: the docked pose forwards and backwards, the two legs (the approach pose on the
// dock's axis, then along it), the goal frozen in the last stretch, bad measurements ignored, and
// the manoeuvre from seeded staging starts in both directions: never past the dock, on the axis
// before the last 0.2 m, docked within the dock's tolerance.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <type_traits>
#include <vector>

#include "docking_robots.hpp"
#include "test_support.hpp"
#include "unicycle_control/docking_loop.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/error.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/practical_controller.hpp"
#include "unicycle_control/practical_tuning.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/sampled_simulation.hpp"

using namespace unicycle_control;

namespace {

using test_support::kDegree;
using test_support::kPi;

using docking_robots::dynamic_params;
using docking_robots::kinematic_params;

ControlLoopParamsd docking_loop_params() {
  ControlLoopParamsd p = practical_loop_params<double>();
  p.tolerance.position = 0.005;
  p.tolerance.lateral = 0.001;
  p.tolerance.heading = 0.5 * kDegree;
  return p;
}

using KinematicDocking = DockingLoop<PracticalKinematicControllerd>;

}  // namespace

TEST_CASE("the docked pose is the dock's forwards and turned by pi backwards", "[docking]") {
  const Posed dock(1, 2, 3.0);
  CHECK(docked_pose(dock, DockDirection::kForward) == dock);
  const Posed back = docked_pose(dock, DockDirection::kBackward);
  CHECK(back[0] == 1);
  CHECK(back[1] == 2);
  CHECK(back[2] == Approx(3.0 + kPi - 2 * kPi).margin(1e-15));
  CHECK(std::abs(back[2]) <= kPi);
}

TEST_CASE("docking waits for the dock then goes to the approach pose on its axis", "[docking]") {
  for (const DockDirection direction : {DockDirection::kForward, DockDirection::kBackward}) {
    DockingParamsd d;
    d.direction = direction;
    d.approach_distance = 0.6;
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    CHECK(loop.phase() == DockingPhase::kWaiting);
    CHECK(loop.lead() == 0);  // off the second leg
    const auto idle = loop.update(0, Posed(-1, 0.2, 0.1));
    CHECK(idle.command.isZero());
    CHECK_FALSE(loop.has_dock());
    const double psi = 0.4;
    CHECK(loop.perceive(Posed(1, 1, psi), 0.01, 0.02, 0) == GoalUpdate::kRestarted);
    CHECK(loop.phase() == DockingPhase::kApproach);
    CHECK(loop.filter().position_sigma() == Approx(0.01).epsilon(1e-15));  // each σ its own
    CHECK(loop.filter().heading_sigma() == Approx(0.02).epsilon(1e-15));
    // 0.6 m in front of the dock along its axis, at the docked heading
    const Posed goal = loop.loop().goal();
    CHECK(goal[0] == Approx(1 - 0.6 * std::cos(psi)).margin(1e-15));
    CHECK(goal[1] == Approx(1 - 0.6 * std::sin(psi)).margin(1e-15));
    CHECK(goal[2] == Approx(docked_pose(Posed(1, 1, psi), direction)[2]).margin(1e-15));
    // a robot already on the axis in front of the dock, aligned: the second leg at once
    const double heading = goal[2];
    const Posed on_axis(1 - 1.2 * std::cos(psi) + 0.003 * std::sin(psi),
                        1 - 1.2 * std::sin(psi) - 0.003 * std::cos(psi), heading + 0.5 * kDegree);
    loop.update(0.02, on_axis);
    CHECK(loop.phase() == DockingPhase::kInsertion);
    // the second leg's goal: the lead point on the axis, starting at the robot's distance
    CHECK(loop.lead() == Approx(1.2).margin(1e-12));
    const Posed docked = docked_pose(Posed(1, 1, psi), direction);
    const Posed lead = loop.loop().goal();
    CHECK(lead[0] == Approx(1 - 1.2 * std::cos(psi)).margin(1e-12));
    CHECK(lead[1] == Approx(1 - 1.2 * std::sin(psi)).margin(1e-12));
    CHECK(lead[2] == docked[2]);
  }
}

TEST_CASE("the second leg's lead point comes in at the insertion rate then the contact speed",
          "[docking]") {
  DockingParamsd d;
  d.contact_speed = 0.05;
  d.insertion_rate = 2;
  KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
  loop.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  loop.update(0, Posed(-0.5, 0, 0));
  REQUIRE(loop.lead() == Approx(0.5).margin(1e-15));
  loop.update(0.02, Posed(-0.5, 0, 0));
  CHECK(loop.lead() == Approx(0.5 - 2 * 0.5 * 0.02).margin(1e-15));  // rate * distance
  double t = 0.02;
  while (loop.lead() > 0.02) {
    t += 0.02;
    loop.update(t, Posed(-0.5, 0, 0));
  }
  const double before = loop.lead();  // below contact_speed / rate = 2.5 cm: the floor
  loop.update(t + 0.02, Posed(-0.5, 0, 0));
  CHECK(loop.lead() == Approx(before - 0.05 * 0.02).margin(1e-15));
  // a robot that keeps up with the lead point before it is in is not docked: its loop reaches
  // the lead point (goal reached) and is started again
  bool reached_lead = false;
  for (int k = 0; k < 6 && loop.lead() > 0; ++k) {
    t += 0.02;
    loop.update(t, Posed(-loop.lead(), 0, 0));
    reached_lead = reached_lead || loop.loop().goal_reached();
    CHECK_FALSE(loop.docked());
  }
  CHECK(reached_lead);
  CHECK(loop.lead() > 0);
  // a dock seen beyond the loop's jump bound sends the robot back to the first leg: no lead
  ControlLoopParamsd jumpy = docking_loop_params();
  jumpy.goal_jump_distance = 0.2;
  d.contact_speed = 0.05;
  KinematicDocking moved(kinematic_params(), jumpy, d);
  moved.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  moved.update(0, Posed(-0.5, 0, 0));
  REQUIRE(moved.phase() == DockingPhase::kInsertion);
  REQUIRE(moved.lead() > 0);
  REQUIRE(moved.perceive(Posed(1, 0, 0), 0.01, 0.01, 0.02) == GoalUpdate::kRestarted);
  CHECK(moved.phase() == DockingPhase::kApproach);
  CHECK(moved.lead() == 0);
  // with no contact speed of its own the goal is the docked pose from the start of the leg
  d.contact_speed = std::numeric_limits<double>::infinity();
  KinematicDocking direct(kinematic_params(), docking_loop_params(), d);
  direct.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  direct.update(0, Posed(-0.5, 0, 0));
  CHECK(direct.lead() == 0);
  CHECK(direct.loop().goal() == Posed(0, 0, 0));
}

TEST_CASE("the lead point waits at the freeze distance until the estimate is good enough",
          "[docking]") {
  // Powers of two throughout, so that the boundaries are exact: measurements of σ = 2^-8 m,
  // n of them give σ / √n, and ratio 1/4 is met at n = 16 exactly; updates every 2^-6 s, and a
  // wait of 1 s is 64 of them.
  const double sigma = std::ldexp(1.0, -8), dt = std::ldexp(1.0, -6);
  DockingParamsd d;
  d.freeze_distance = 0.125;
  d.contact_speed = 0.05;
  d.insertion_rate = 2;
  d.freeze_sigma_ratio = 0.25;
  d.max_freeze_wait = 1.0;
  const auto at_freeze_point = [&](KinematicDocking& loop, double& t) {
    loop.perceive(Posed(0, 0, 0), sigma, 0.01, 0);
    loop.update(0, Posed(-0.5, 0, 0));
    REQUIRE(loop.lead() == 0.5);
    while (loop.lead() > d.freeze_distance) {
      t += dt;
      loop.update(t, Posed(-0.5, 0, 0));
    }
    REQUIRE(loop.lead() == d.freeze_distance);  // stopped exactly there, not passed
  };
  SECTION("it goes on once the estimate's sigma is at most the ratio of a measurement's") {
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    double t = 0;
    at_freeze_point(loop, t);
    for (int n = 2; n <= 16; ++n) {
      for (int k = 0; k < 3; ++k) {
        t += dt;
        loop.update(t, Posed(-0.5, 0, 0));
        CHECK(loop.lead() == d.freeze_distance);  // waiting: n - 1 measurements so far
      }
      loop.perceive(Posed(0, 0, 0), sigma, 0.01, t);
    }
    REQUIRE(loop.filter().position_sigma() == sigma / 4);
    t += dt;
    loop.update(t, Posed(-0.5, 0, 0));
    CHECK(loop.lead() < d.freeze_distance);
    CHECK(loop.lead() == Approx(d.freeze_distance * (1 - 2 * dt)).margin(1e-15));
  }
  SECTION("it goes on with the estimate it has after the longest wait") {
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    double t = 0;
    at_freeze_point(loop, t);
    for (int k = 1; k < 64; ++k) {
      t += dt;
      loop.update(t, Posed(-0.5, 0, 0));
      CHECK(loop.lead() == d.freeze_distance);
    }
    t += dt;  // 64 updates at the freeze distance: 1 s
    loop.update(t, Posed(-0.5, 0, 0));
    CHECK(loop.lead() < d.freeze_distance);
  }
  SECTION("a robot in the last stretch holds the goal only once the estimate is good enough") {
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    double t = 0;
    at_freeze_point(loop, t);
    t += dt;
    loop.update(t, Posed(-0.1, 0, 0));  // within the freeze distance, the estimate not yet good
    REQUIRE(loop.perceive(Posed(0.002, 0, 0), sigma, 0.01, t) == GoalUpdate::kUpdated);
    // the goal still follows the estimate (the lead point's distance in front of it), where a
    // held goal would have stayed at the first estimate's -0.125
    REQUIRE(loop.dock()[0] > 0);
    CHECK(loop.loop().goal()[0] == Approx(loop.dock()[0] - d.freeze_distance).margin(1e-15));
  }
  SECTION("a robot that starts inside the freeze distance waits where it is") {
    // Not confident yet, the lead point is held at min(its distance, freeze_distance): it never
    // moves out to the freeze distance, whatever the time.
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    double t = 8;
    loop.perceive(Posed(0, 0, 0), sigma, 0.01, t);
    loop.update(t, Posed(-0.0625, 0, 0));
    REQUIRE(loop.phase() == DockingPhase::kInsertion);
    REQUIRE(loop.lead() == 0.0625);
    for (int k = 0; k < 8; ++k) {
      t += dt;
      loop.update(t, Posed(-0.0625, 0, 0));
      CHECK(loop.lead() == 0.0625);
    }
  }
  SECTION("once held the goal keeps the estimate of the moment it was held") {
    // With no wait the goal is held as soon as the robot is within the freeze distance; the lead
    // point then still moves in, along the held estimate's axis, not the latest estimate's.
    d.freeze_sigma_ratio = std::numeric_limits<double>::infinity();
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    loop.perceive(Posed(0, 0, 0), sigma, 0.01, 0);
    loop.update(0, Posed(-0.0625, 0, 0));
    REQUIRE(loop.phase() == DockingPhase::kInsertion);
    REQUIRE(loop.perceive(Posed(0.002, 0.003, 0.01), sigma, 0.01, 0) == GoalUpdate::kUpdated);
    REQUIRE(loop.dock()[1] > 0);  // the estimate moved off the held axis
    double t = 0;
    for (int k = 0; k < 8; ++k) {
      t += dt;
      loop.update(t, Posed(-0.0625, 0, 0));
      CHECK(loop.lead() < 0.0625);                             // moving in
      CHECK(loop.loop().goal() == Posed(-loop.lead(), 0, 0));  // on the held estimate's axis
    }
  }
  SECTION("with no ratio it does not wait") {
    d.freeze_sigma_ratio = std::numeric_limits<double>::infinity();
    KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
    loop.perceive(Posed(0, 0, 0), sigma, 0.01, 0);
    loop.update(0, Posed(-0.5, 0, 0));
    double t = 0, previous = loop.lead();
    while (loop.lead() > 0.05) {
      t += dt;
      loop.update(t, Posed(-0.5, 0, 0));
      CHECK(loop.lead() < previous);  // never held
      previous = loop.lead();
    }
  }
}

TEST_CASE("a docking loop reset mid-run is a docking loop as constructed", "[docking]") {
  // Truth: a loop constructed afresh. Stopped in the second leg (the lead point waiting, the goal
  // held) and reset, it forgets the dock, the lead point and its loop's latch, and then docks
  // with the same commands, bit for bit, as one that never ran.
  DockingParamsd d;
  d.freeze_sigma_ratio = 0.1;  // a wait at the freeze distance
  d.max_freeze_wait = 0.5;
  const KinematicModeld model;
  // One control period from update k of a run that began at t0: perception every fifth.
  const auto step = [&](KinematicDocking& loop, double t0, int k, Posed& robot) {
    const double t = t0 + 0.02 * k;
    if (k % 5 == 0) loop.perceive(Posed(0.001 * (k % 3), 0, 0), 0.003, 0.01, t);
    const auto out = loop.update(t, robot);
    const auto f = [&](double, const Posed& x) { return model.derivative(x, out.command); };
    robot = rk4_step(f, t, robot, 0.02);
    return out.command;
  };
  const Posed start(-0.4, 0.002, 0.01);
  const auto run = [&](KinematicDocking& loop, double t0, int updates) {
    std::vector<Velocityd> commands;
    Posed robot = start;
    for (int k = 0; k < updates; ++k) commands.push_back(step(loop, t0, k, robot));
    return commands;
  };
  KinematicDocking used(kinematic_params(), docking_loop_params(), d);
  Posed robot = start;
  int k = 0;  // until the lead point waits at the freeze distance, and a few more
  for (; k < 1000 && !(used.lead() > 0 && used.lead() <= d.freeze_distance); ++k) {
    step(used, 0, k, robot);
  }
  for (const int last = k + 5; k < last; ++k) step(used, 0, k, robot);
  REQUIRE(used.phase() == DockingPhase::kInsertion);
  REQUIRE(used.lead() == d.freeze_distance);
  REQUIRE_FALSE(used.loop().command().isZero());  // still closing on the lead point
  used.reset();
  CHECK(used.loop().command().isZero());  // the loop reset too
  CHECK(used.loop().status() == LoopStatus::kRunning);
  CHECK(used.phase() == DockingPhase::kWaiting);
  CHECK_FALSE(used.has_dock());
  CHECK(used.lead() == 0);
  CHECK_FALSE(used.loop().goal_reached());
  CHECK(used.update(6, start).command.isZero());
  KinematicDocking fresh(kinematic_params(), docking_loop_params(), d);
  CHECK(run(used, 10, 800) == run(fresh, 10, 800));
  CHECK(fresh.docked());
}

TEST_CASE("a dock that jumps mid-run restarts the docking as a loop that first saw it there",
          "[docking]") {
  // Truth: a loop constructed afresh, given the jumped dock as its first measurement at the
  // robot's pose then. The jump comes after the wait at the freeze distance ran out (0.5 s) and
  // the goal was held: nothing of that leg (the hold, the confidence, the time waited) may
  // carry over, or the second approach would not wait, or would keep the old dock's goal.
  DockingParamsd d;
  d.freeze_sigma_ratio = 0.01;  // never met: the wait ends at max_freeze_wait
  d.max_freeze_wait = 0.5;
  const KinematicModeld model;
  const auto run = [&](KinematicDocking& loop, double t0, int updates, Posed& robot,
                       const Posed& dock) {
    std::vector<Velocityd> commands;
    for (int k = 0; k < updates; ++k) {
      const double t = t0 + 0.02 * k;
      if (k % 5 == 0) loop.perceive(dock + Posed(0.001 * (k % 3), 0, 0), 0.003, 0.01, t);
      const auto out = loop.update(t, robot);
      commands.push_back(out.command);
      const auto f = [&](double, const Posed& x) { return model.derivative(x, out.command); };
      robot = rk4_step(f, t, robot, 0.02);
    }
    return commands;
  };
  const Posed first(0, 0, 0), second(0.4, 0.3, 0.2);
  ControlLoopParamsd lp = docking_loop_params();
  lp.goal_jump_distance = 0.2;  // the jump restarts the manoeuvre, in the last stretch too
  KinematicDocking used(kinematic_params(), lp, d);
  Posed robot(-0.4, 0.002, 0.01);
  int k = 0;  // on until the wait is over and the robot within the freeze distance: held
  for (; k < 2000 && !(used.lead() < d.freeze_distance && robot[0] > -0.09); ++k) {
    run(used, 0.02 * k, 1, robot, first);
  }
  REQUIRE(used.phase() == DockingPhase::kInsertion);
  const double t = 0.02 * k;
  const Posed held = used.loop().goal();
  REQUIRE(used.perceive(first + Posed(0.003, 0.003, 0.01), 0.003, 0.01, t) == GoalUpdate::kUpdated);
  REQUIRE(used.loop().goal() == held);  // held against a move within the jump bounds
  REQUIRE(used.perceive(second, 0.003, 0.01, t) == GoalUpdate::kRestarted);
  KinematicDocking fresh(kinematic_params(), lp, d);
  REQUIRE(fresh.perceive(second, 0.003, 0.01, t) == GoalUpdate::kRestarted);
  Posed robot_fresh = robot;
  const auto after_jump = run(used, t, 1500, robot, second);
  CHECK(after_jump == run(fresh, t, 1500, robot_fresh, second));
  CHECK(fresh.docked());
}

TEST_CASE("a robot waiting with the lead point keeps its goal latch", "[docking]") {
  // The lead point waits at the freeze distance with the robot at it: the loop is started again
  // only once the lead point moves on, so its latch (kept until a restart) holds while the robot
  // is measured off the point, as ControlLoop's does.
  DockingParamsd d;
  d.freeze_distance = 0.125;
  d.freeze_sigma_ratio = 0.01;
  d.max_freeze_wait = 100;
  KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
  loop.perceive(Posed(0, 0, 0), 0.004, 0.01, 0);
  loop.update(0, Posed(-0.125, 0, 0));
  REQUIRE(loop.phase() == DockingPhase::kInsertion);
  REQUIRE(loop.loop().goal_reached());
  for (int k = 1; k < 10; ++k) {
    loop.update(0.02 * k, Posed(-0.125, 0.003, 0.02));  // 3 mm and 0.02 rad off
    REQUIRE(loop.lead() == 0.125);
    CHECK(loop.loop().goal_reached());
  }
}

TEST_CASE("docking reports its goal reached only at the docked pose", "[docking]") {
  // A robot standing where the lead point waits has reached its loop's goal, not the dock: the
  // docking loop says running until it is docked, then goal reached.
  const double sigma = std::ldexp(1.0, -8), dt = std::ldexp(1.0, -6);
  DockingParamsd d;
  d.freeze_distance = 0.125;
  d.freeze_sigma_ratio = 0.25;  // 16 measurements: one is not enough
  d.max_freeze_wait = 1.0;
  KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
  loop.perceive(Posed(0, 0, 0), sigma, 0.01, 0);
  double t = 0;
  loop.update(t, Posed(-0.125, 0, 0));  // on the axis at the freeze distance
  REQUIRE(loop.phase() == DockingPhase::kInsertion);
  REQUIRE(loop.lead() == d.freeze_distance);
  for (int k = 0; k < 20; ++k) {
    t += dt;
    CHECK(loop.update(t, Posed(-0.125, 0, 0)).status == LoopStatus::kRunning);
  }
  REQUIRE(loop.lead() == d.freeze_distance);  // still waiting
  CHECK(loop.loop().goal_reached());          // at the lead point
  CHECK(loop.loop().status() == LoopStatus::kGoalReached);
  CHECK_FALSE(loop.docked());
  // At the dock after the wait: goal reached exactly when docked.
  bool docked = false;
  for (int k = 0; k < 2000 && !docked; ++k) {
    t += dt;
    const LoopStatus status = loop.update(t, Posed(0, 0, 0)).status;
    docked = loop.docked();
    CHECK((status == LoopStatus::kGoalReached) == docked);
  }
  CHECK(docked);
}

TEST_CASE("docking stays on the first leg off the axis or past the dock", "[docking]") {
  KinematicDocking loop(kinematic_params(), docking_loop_params());
  loop.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  loop.update(0, Posed(-1, 0.006, 0));  // 6 mm off the axis
  CHECK(loop.phase() == DockingPhase::kApproach);
  loop.update(0.02, Posed(-1, 0, 1.1 * kDegree));  // turned
  CHECK(loop.phase() == DockingPhase::kApproach);
  loop.update(0.04, Posed(0.001, 0, 0));  // past the dock's face
  CHECK(loop.phase() == DockingPhase::kApproach);
}

TEST_CASE("the axis includes its bounds exactly", "[docking]") {
  // "Within axis_lateral and axis_heading, in front of the dock": at 5 mm, at 1 degree and at the
  // dock's face itself the robot is on the axis (the dock at the origin, heading 0, so that its
  // frame is exact).
  const DockingParamsd d;
  for (const Posed& start :
       {Posed(-1, d.axis_lateral, 0), Posed(-1, -d.axis_lateral, 0), Posed(-1, 0, d.axis_heading),
        Posed(-1, 0, -d.axis_heading), Posed(0, 0, 0)}) {
    KinematicDocking loop(kinematic_params(), docking_loop_params());
    loop.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
    loop.update(0, start);
    INFO("start " << start.transpose());
    CHECK(loop.phase() == DockingPhase::kInsertion);
  }
}

TEST_CASE("docking takes goal updates until the last stretch then holds the goal", "[docking]") {
  DockingParamsd d;
  d.freeze_distance = 0.1;
  d.contact_speed = std::numeric_limits<double>::infinity();  // the goal: the docked pose
  KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
  loop.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  loop.update(0, Posed(-0.5, 0, 0));
  REQUIRE(loop.phase() == DockingPhase::kInsertion);
  CHECK(loop.perceive(Posed(0.004, 0.002, 0), 0.002, 0.01, 0.1) == GoalUpdate::kUpdated);
  const Posed moved = loop.loop().goal();
  CHECK(moved[0] > 0);  // the estimate moved the goal
  CHECK(moved == docked_pose(loop.dock(), DockDirection::kForward));
  loop.update(0.2, Posed(-0.09, 0, 0));  // within 0.1 m of the estimate
  CHECK(loop.perceive(Posed(0.004, -0.004, 0), 0.002, 0.01, 0.3) == GoalUpdate::kUpdated);
  CHECK(loop.loop().goal() == moved);  // held
  CHECK_FALSE(loop.dock() == moved);   // the estimate itself goes on
  CHECK(loop.perceive(Posed(0, 0, 0), 0.002, 0.01, 0.25) == GoalUpdate::kStale);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(loop.perceive(Posed(nan, 0, 0), 0.002, 0.01, 0.4) == GoalUpdate::kRejected);
  CHECK(loop.perceive(Posed(0, 0, 0), 0, 0.01, 0.4) == GoalUpdate::kRejected);
  CHECK(loop.perceive(Posed(0, 0, 0), 0.002, 0.01, nan) == GoalUpdate::kRejected);
  loop.reset();
  CHECK(loop.phase() == DockingPhase::kWaiting);
  CHECK_FALSE(loop.has_dock());
  CHECK(loop.perceive(Posed(1, 0, 0), 0.01, 0.01, 0) == GoalUpdate::kRestarted);
  CHECK(loop.phase() == DockingPhase::kApproach);
}

TEST_CASE("the last stretch starts at the freeze distance itself", "[docking]") {
  // freeze_distance is where the goal stops taking updates: a robot exactly that far out holds
  // it (the boundary belongs to the last stretch).
  DockingParamsd d;
  d.freeze_distance = 0.1;
  d.contact_speed = std::numeric_limits<double>::infinity();
  KinematicDocking loop(kinematic_params(), docking_loop_params(), d);
  loop.perceive(Posed(0, 0, 0), 0.01, 0.01, 0);
  loop.update(0, Posed(-0.1, 0, 0));  // on the axis, 0.1 m out
  REQUIRE(loop.phase() == DockingPhase::kInsertion);
  const Posed held = loop.loop().goal();
  CHECK(loop.perceive(Posed(0.003, 0.002, 0), 0.002, 0.01, 0.1) == GoalUpdate::kUpdated);
  CHECK(loop.loop().goal() == held);
  CHECK_FALSE(loop.dock() == held);  // the estimate moved; the goal did not
}

TEST_CASE("docking takes a measurement stamped as the last one", "[docking]") {
  // Two sensors (or two features) seen in one frame: the same stamp, neither older.
  KinematicDocking loop(kinematic_params(), docking_loop_params());
  REQUIRE(loop.perceive(Posed(0, 0, 0), 0.004, 0.02, 1.0) == GoalUpdate::kRestarted);
  CHECK(loop.perceive(Posed(0.002, 0, 0), 0.004, 0.02, 1.0) == GoalUpdate::kUpdated);
  // Fused: two equal-σ measurements give their mean with σ / √2.
  CHECK(loop.dock()[0] == Approx(0.001).margin(1e-12));
  CHECK(loop.filter().position_sigma() == Approx(0.004 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(loop.perceive(Posed(0, 0, 0), 0.004, 0.02, std::nextafter(1.0, 0.0)) == GoalUpdate::kStale);
}

TEST_CASE("docking parameters are validated by name", "[docking]") {
  DockingParamsd d;
  CHECK_NOTHROW(d.validate());
  d.approach_distance = 0;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("DockingParams::approach_distance"));
  d = {};
  d.axis_lateral = -1;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("DockingParams::axis_lateral"));
  d = {};
  d.axis_heading = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("DockingParams::axis_heading"));
  d = {};
  d.freeze_distance = -0.1;
  CHECK_THROWS_AS(KinematicDocking({}, {}, d), InvalidParameter);
  d.freeze_distance = 0;
  CHECK_NOTHROW(d.validate());
  d.filter.restart_sigmas = 0;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("StaticPoseFilterParams::restart_sigmas"));
}

namespace {

// One docking run of Controller at 50 Hz from @p start (the dock seen exactly at t = 0) on the
// robots of the docking study: what the docking checks look at.
struct DockRun {
  double lateral_at_020 = -1;  // |y| when first within 0.2 m of the dock along its axis
  double max_along = -1;       // the furthest past the dock along its axis [m]
  bool docked = false;
  bool status_is_docked = true;  // every update's status kGoalReached exactly when docked()
  Posed end = Posed::Zero();     // in the dock's frame
};

template <typename Controller>
DockRun dock_from(const Posed& dock, const Posed& start, bool backward) {
  using State = typename Controller::State;
  constexpr bool kDynamic = std::is_same_v<State, DynamicStated>;
  DockingParamsd d;
  d.direction = backward ? DockDirection::kBackward : DockDirection::kForward;
  typename Controller::Params params;
  if constexpr (kDynamic) {
    params = dynamic_params();
  } else {
    params = kinematic_params();
  }
  DockingLoop<Controller> loop(params, docking_loop_params(), d);
  State x0 = State::Zero();
  x0.template head<3>() = start;
  SampledSimulationOptionsd options;
  options.control_period = 0.02;
  options.physics_dt = 0.002;
  options.duration = 40;
  DockRun run;
  const auto measure = [&](double t, const State& x) {
    if (t == 0) loop.perceive(dock, 0.002, 0.01, t);
    return x;
  };
  const auto observe = [&](const auto& r) {
    const Posed in_dock = to_goal_frame(Posed(r.state.template head<3>()), dock);
    run.max_along = std::max(run.max_along, in_dock[0]);
    if (run.lateral_at_020 < 0 && in_dock[0] >= -0.2) run.lateral_at_020 = std::abs(in_dock[1]);
    run.docked = loop.docked();
    run.status_is_docked =
        run.status_is_docked && ((r.status == LoopStatus::kGoalReached) == run.docked);
  };
  const auto actuate = [](double, const State&, const auto& command) { return command; };
  State end;
  if constexpr (kDynamic) {
    DynamicModelParamsd m;
    m.mass = 20;
    m.inertia = 0.8;
    end = run_sampled(DynamicModeld(m), loop, x0, options, measure, actuate, observe);
  } else {
    end = run_sampled(KinematicModeld{}, loop, x0, options, measure, actuate, observe);
  }
  run.end = to_goal_frame(Posed(end.template head<3>()), dock);
  return run;
}

template <typename Controller>
void require_docked_straight_in(const DockRun& run, bool backward) {
  CHECK(run.max_along <= 0.01);       // never past the dock by more than its 1 cm
  CHECK(run.lateral_at_020 <= 0.01);  // on the axis for the last 0.2 m
  CHECK(run.docked);
  CHECK(run.status_is_docked);
  CHECK(std::abs(run.end[0]) <= 0.01);
  CHECK(std::abs(run.end[1]) <= 0.005);
  CHECK(std::abs(wrap_angle(run.end[2] - (backward ? kPi : 0))) <= kDegree);
}

}  // namespace

TEMPLATE_TEST_CASE("docking from staging starts is straight in and within the dock's tolerance",
                   "[docking]", PracticalKinematicControllerd, PracticalDynamicControllerd) {
  // Seeded staging starts 0.5-2 m in front of a dock at (0.3, -0.2, 0.5), within 0.3 m of its
  // axis and 30 degrees of the docked heading, both directions, the dock seen exactly.
  const Posed dock(0.3, -0.2, 0.5);
  const double c = std::cos(dock[2]), s = std::sin(dock[2]);
  std::mt19937_64 gen(99);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 12; ++k) {
    const bool backward = k % 2 == 1;
    const double along = 0.5 + 1.5 * u(gen), side = -0.3 + 0.6 * u(gen);
    const double heading = dock[2] + (backward ? kPi : 0) + (-30 + 60 * u(gen)) * kDegree;
    const Posed start(dock[0] - along * c - side * s, dock[1] - along * s + side * c, heading);
    INFO("start " << k << " along " << along << " side " << side);
    require_docked_straight_in<TestType>(dock_from<TestType>(dock, start, backward), backward);
  }
}

TEMPLATE_TEST_CASE("docking from inside the approach distance backs away before it goes in",
                   "[docking]", PracticalKinematicControllerd, PracticalDynamicControllerd) {
  // Starts nearer the dock than the approach pose, far off the axis and heading towards it (the
  // staging region's corner): with the approach pose 0.6 m out the manoeuvre drove forwards to
  // within 0.2 m of the dock 0.12 m off its axis before backing out. The pose is placed as far
  // behind the robot as the robot is off the axis, so the first leg leads away from the dock.
  const Posed dock = Posed::Zero();
  for (const bool backward : {false, true}) {
    for (const double side : {-0.28, 0.28, -0.2}) {
      for (const double along : {0.5, 0.55}) {
        const double heading = (side < 0 ? 1 : -1) * 0.5 + (backward ? kPi : 0);
        const Posed start(-along, side, wrap_angle(heading));
        INFO("along " << along << " side " << side << " backward " << backward);
        require_docked_straight_in<TestType>(dock_from<TestType>(dock, start, backward), backward);
      }
    }
  }
}

TEST_CASE("docking places the approach pose behind a robot that starts in front of it",
          "[docking]") {
  // By the rule: along + |y| where the robot is less than approach_distance + |y| in front of
  // the dock, approach_distance otherwise; placed at the first update, again after a restart.
  const Posed dock(1, 1, 0.4);
  const double c = std::cos(dock[2]), s = std::sin(dock[2]);
  const auto at = [&](double along, double side) {
    return Posed(dock[0] - along * c - side * s, dock[1] - along * s + side * c, dock[2] + 0.3);
  };
  for (const auto& [along, side, expected] :
       {std::tuple{0.5, -0.28, 0.78}, std::tuple{0.7, 0.2, 0.9}, std::tuple{0.81, 0.2, 0.6},
        std::tuple{0.5, 0.05, 0.6}, std::tuple{1.5, 0.3, 0.6}}) {
    KinematicDocking loop(kinematic_params(), docking_loop_params(), {});
    loop.perceive(dock, 0.002, 0.01, 0);
    loop.update(0, at(along, side));
    INFO("along " << along << " side " << side);
    const Posed goal = to_goal_frame(loop.loop().goal(), dock);
    CHECK(-goal[0] == Approx(expected).margin(1e-12));
    CHECK(goal[1] == Approx(0).margin(1e-12));
    loop.update(0.02, at(0.3, 0.0));  // placed once: a later pose does not move it
    CHECK(-to_goal_frame(loop.loop().goal(), dock)[0] == Approx(expected).margin(1e-12));
  }
  // Exactly approach_distance + |y| in front (0.6 + 0.25 = 0.85 in binary too, the dock at the
  // origin so that its frame adds no rounding) is not less: approach_distance.
  for (const auto& [along, expected] :
       {std::pair{0.85, 0.6}, std::pair{0.85 - 1e-9, 0.85 - 1e-9 + 0.25}}) {
    KinematicDocking loop(kinematic_params(), docking_loop_params(), {});
    loop.perceive(Posed(0, 0, 0), 0.002, 0.01, 0);
    loop.update(0, Posed(-along, 0.25, 0.1));
    INFO("along " << along);
    CHECK(-loop.loop().goal()[0] == Approx(expected).margin(1e-12));
  }
  // A dock seen beyond the loop's jump bound restarts the manoeuvre: the pose is placed again,
  // for where the robot is relative to the new estimate.
  const Posed first(dock[0] + c, dock[1] + s, dock[2]);  // 1 m further along the same axis
  ControlLoopParamsd jumpy = docking_loop_params();
  jumpy.goal_jump_distance = 0.2;  // what makes the loop restart on a moved dock
  KinematicDocking loop(kinematic_params(), jumpy, {});
  loop.perceive(first, 0.002, 0.01, 0);
  loop.update(0, at(0.5, -0.28));  // 1.5 m in front of that one: approach_distance
  REQUIRE(-to_goal_frame(loop.loop().goal(), first)[0] == Approx(0.6).margin(1e-12));
  REQUIRE(loop.perceive(dock, 0.002, 0.01, 0.02) == GoalUpdate::kRestarted);
  loop.update(0.04, at(0.5, -0.28));  // 0.5 m in front of the new one: along + |y|
  CHECK(-to_goal_frame(loop.loop().goal(), dock)[0] == Approx(0.78).margin(1e-12));
}
