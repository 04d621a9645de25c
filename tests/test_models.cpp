// The robot models (1a), (1b) against hand-evaluated derivatives.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/kinematic_model.hpp"

using namespace unicycle_control;

TEMPLATE_TEST_CASE("kinematic model moves along the heading and turns at omega", "[model]", float,
                   double) {
  using S = TestType;
  const KinematicModel<S> model;
  const S pi = S(3.14159265358979323846);
  // Heading pi/2: all forward motion goes into y.
  const Pose<S> dot = model.derivative(Pose<S>(S(1), S(-2), pi / S(2)), Velocity<S>(S(2), S(-0.5)));
  CHECK(std::abs(dot[0]) < test_support::tight<S>());
  CHECK(std::abs(dot[1] - S(2)) < test_support::tight<S>());
  CHECK(dot[2] == S(-0.5));
  // The rolling constraint xdot sin(theta) - ydot cos(theta) = 0 holds at any pose.
  auto gen = test_support::rng(1);
  for (int i = 0; i < 100; ++i) {
    const auto pose = test_support::uniform<Pose<S>>(gen, -10, 10);
    const Pose<S> d = model.derivative(pose, test_support::uniform<Velocity<S>>(gen, -3, 3));
    CHECK(std::abs(d[0] * std::sin(pose[2]) - d[1] * std::cos(pose[2])) <
          S(10) * test_support::tight<S>());
  }
}

TEMPLATE_TEST_CASE("dynamic model accelerates at F over m and N over I", "[model]", float, double) {
  using S = TestType;
  DynamicModelParams<S> params;
  params.mass = S(4);
  params.inertia = S(2);
  const DynamicModel<S> model(params);
  DynamicState<S> state;
  state << S(1), S(2), S(0), S(3), S(0.25);
  const DynamicState<S> dot = model.derivative(state, Wrench<S>(S(8), S(-1)));
  CHECK(dot[0] == S(3));  // v cos 0
  CHECK(dot[1] == S(0));  // v sin 0
  CHECK(dot[2] == S(0.25));
  CHECK(dot[3] == S(2));
  CHECK(dot[4] == S(-0.5));
}

TEST_CASE("dynamic model defaults are Table 1", "[model]") {
  const DynamicModelParamsd params;
  CHECK(params.mass == 10.0);
  CHECK(params.inertia == 15.0);
}
