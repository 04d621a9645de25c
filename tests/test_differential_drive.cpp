// differential_drive.hpp: the wheel transforms against hand values, their round trips, the wheel
// limits.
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
