// Transforms (2), (3) and the input maps of (4), (5): round trips, and the claim that they turn
// the robot models into the nonholonomic integrator (4) and double integrator (5), checked by
// differentiating the transformed trajectory numerically.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/transforms.hpp"

using namespace unicycle_control;

namespace {

// Round-trip tolerance for states of size up to 10 after a sin/cos pair and a product.
template <typename S>
S round_trip_tolerance() {
  return S(200) * std::numeric_limits<S>::epsilon();
}

}  // namespace

TEST_CASE("power form and integrator coordinates at hand-computed poses", "[transforms]") {
  // (0, 2, 0) is the parallel-parking start: z = (0, 0, -2), x = (0, 0, 4), on D-infinity.
  const IntegratorState<double> x = to_integrator(Pose<double>(0.0, 2.0, 0.0));
  CHECK(x[0] == 0.0);
  CHECK(x[1] == 0.0);
  CHECK(x[2] == 4.0);
  // Heading pi/2 at (1, 3): z2 = y = 3, z3 = x = 1, x3 = -2 + (pi/2) 3.
  const double pi = 3.14159265358979323846;
  const PowerForm<double> z = to_power_form(Pose<double>(1.0, 3.0, pi / 2));
  CHECK(z[0] == pi / 2);
  CHECK_THAT(z[1], Catch::Matchers::WithinAbs(3.0, 1e-15));
  CHECK_THAT(z[2], Catch::Matchers::WithinAbs(1.0, 1e-15));
  const IntegratorState<double> xi = to_integrator(Pose<double>(1.0, 3.0, pi / 2));
  CHECK(xi[0] == pi / 2);
  CHECK_THAT(xi[1], Catch::Matchers::WithinAbs(3.0, 1e-15));
  CHECK_THAT(xi[2], Catch::Matchers::WithinAbs(-2.0 + 1.5 * pi, 1e-14));
  // A pose with every coordinate of z non-zero and distinct: (x, y, theta) = (2, -1, 0.3).
  const double c = std::cos(0.3), s = std::sin(0.3);
  const PowerForm<double> w = to_power_form(Pose<double>(2.0, -1.0, 0.3));
  CHECK(w[0] == 0.3);
  CHECK_THAT(w[1], Catch::Matchers::WithinAbs(2 * c - s, 1e-15));
  CHECK_THAT(w[2], Catch::Matchers::WithinAbs(2 * s + c, 1e-15));
  const IntegratorState<double> xw = to_integrator(Pose<double>(2.0, -1.0, 0.3));
  CHECK_THAT(xw[2], Catch::Matchers::WithinAbs(-2 * (2 * s + c) + 0.3 * (2 * c - s), 1e-15));
}

TEMPLATE_TEST_CASE("coordinate transforms round-trip to rounding", "[transforms]", float, double) {
  using S = TestType;
  auto gen = test_support::rng(2);
  const S tol = round_trip_tolerance<S>();
  for (int i = 0; i < 1000; ++i) {
    const auto pose = test_support::uniform<Pose<S>>(gen, -3, 3);
    CHECK((pose_from_integrator(to_integrator(pose)) - pose).norm() < tol);
    const auto x = test_support::uniform<IntegratorState<S>>(gen, -3, 3);
    CHECK((to_integrator(pose_from_integrator(x)) - x).norm() < S(4) * tol);

    const auto state = test_support::uniform<DynamicState<S>>(gen, -3, 3);
    CHECK((state_from_double_integrator(to_double_integrator(state)) - state).norm() < tol);
    const auto rho = test_support::uniform<DoubleIntegratorState<S>>(gen, -3, 3);
    CHECK((to_double_integrator(state_from_double_integrator(rho)) - rho).norm() < S(4) * tol);
  }
}

TEMPLATE_TEST_CASE("input transforms round-trip to rounding", "[transforms]", float, double) {
  using S = TestType;
  auto gen = test_support::rng(3);
  const S tol = round_trip_tolerance<S>();
  DynamicModelParams<S> model;
  model.mass = S(7);
  model.inertia = S(3);
  for (int i = 0; i < 1000; ++i) {
    const auto state = test_support::uniform<DynamicState<S>>(gen, -3, 3);
    const Pose<S> pose = state.template head<3>();
    const auto vel = test_support::uniform<Velocity<S>>(gen, -3, 3);
    CHECK(
        (integrator_input_to_velocity(pose, velocity_to_integrator_input(pose, vel)) - vel).norm() <
        tol);
    const auto u = test_support::uniform<IntegratorInput<S>>(gen, -3, 3);
    CHECK((velocity_to_integrator_input(pose, integrator_input_to_velocity(pose, u)) - u).norm() <
          tol);
    const auto wrench = test_support::uniform<Wrench<S>>(gen, -30, 30);
    CHECK((integrator_input_to_wrench(state, wrench_to_integrator_input(state, wrench, model),
                                      model) -
           wrench)
              .norm() < S(30) * tol);
    CHECK(
        (wrench_to_integrator_input(state, integrator_input_to_wrench(state, u, model), model) - u)
            .norm() < S(10) * tol);
  }
}

TEST_CASE("kinematic unicycle in x coordinates is the nonholonomic integrator 4", "[transforms]") {
  // d/dt to_integrator(pose(t)) along (1a), by a central difference, equals
  // (u1, u2, x1 u2 - x2 u1) with u = velocity_to_integrator_input(pose, (v, omega)).
  const KinematicModel<double> model;
  auto gen = test_support::rng(4);
  const double h = 1e-5;
  for (int i = 0; i < 200; ++i) {
    const auto pose = test_support::uniform<Pose<double>>(gen, -2, 2);
    const auto vel = test_support::uniform<Velocity<double>>(gen, -2, 2);
    const Pose<double> dot = model.derivative(pose, vel);
    const Eigen::Vector3d numeric = (to_integrator(Pose<double>(pose + h * dot)) -
                                     to_integrator(Pose<double>(pose - h * dot))) /
                                    (2 * h);
    const IntegratorInput<double> u = velocity_to_integrator_input(pose, vel);
    const IntegratorState<double> x = to_integrator(pose);
    const Eigen::Vector3d expected(u[0], u[1], x[0] * u[1] - x[1] * u[0]);
    CHECK((numeric - expected).norm() < 1e-7);
  }
}

TEST_CASE("dynamic unicycle in rho coordinates is the double integrator 5", "[transforms]") {
  // d/dt rho along (1a)+(1b) equals (xdot1, xdot2, x1 xdot2 - x2 xdot1, u1, u2) with
  // u = wrench_to_integrator_input(state, (F, N)).
  const DynamicModel<double> model;
  auto gen = test_support::rng(5);
  const double h = 1e-5;
  for (int i = 0; i < 200; ++i) {
    const auto state = test_support::uniform<DynamicState<double>>(gen, -2, 2);
    const auto wrench = test_support::uniform<Wrench<double>>(gen, -20, 20);
    const DynamicState<double> dot = model.derivative(state, wrench);
    const Eigen::Matrix<double, 5, 1> numeric =
        (to_double_integrator(DynamicState<double>(state + h * dot)) -
         to_double_integrator(DynamicState<double>(state - h * dot))) /
        (2 * h);
    const DoubleIntegratorState<double> rho = to_double_integrator(state);
    const IntegratorInput<double> u = wrench_to_integrator_input(state, wrench, model.params());
    Eigen::Matrix<double, 5, 1> expected;
    expected << rho[3], rho[4], rho[0] * rho[4] - rho[1] * rho[3], u[0], u[1];
    // The second-order term of a central difference along a curved path is O(h^2 |x'''|).
    CHECK((numeric - expected).norm() < 1e-5);
  }
}
