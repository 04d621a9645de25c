// RK4 against closed-form solutions: exactness on low-degree polynomials and the measured order
// of convergence on the unicycle's constant-input arc.
#include <catch2/catch.hpp>
#include <cmath>

#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/rk4.hpp"

using namespace unicycle_control;

TEST_CASE("rk4 integrates a cubic in t exactly", "[rk4]") {
  // xdot = 4 t^3 - 3 t^2 + 1 has x(t) = t^4 - t^3 + t; RK4 reduces to Simpson's rule here,
  // exact for cubic integrands, so the error is rounding only for any step.
  const auto f = [](double t, const Eigen::Matrix<double, 1, 1>& /*x*/) {
    return Eigen::Matrix<double, 1, 1>(4 * t * t * t - 3 * t * t + 1);
  };
  Eigen::Matrix<double, 1, 1> x(0.0);
  const double dt = 0.25;
  for (int k = 0; k < 8; ++k) x = rk4_step(f, k * dt, x, dt);
  const double t = 2.0;
  CHECK_THAT(x[0], Catch::Matchers::WithinAbs(t * t * t * t - t * t * t + t, 1e-13));
}

TEST_CASE("rk4 solves linear decay with the fourth-order Taylor factor", "[rk4]") {
  // For xdot = -a x one RK4 step multiplies by 1 - h a + (h a)^2/2 - (h a)^3/6 + (h a)^4/24.
  const double a = 3.0;
  const double h = 0.1;
  const auto f = [a](double, const Eigen::Vector2d& x) { return Eigen::Vector2d(-a * x); };
  const Eigen::Vector2d x = rk4_step(f, 0.0, Eigen::Vector2d(1.0, -2.0), h);
  const double ha = h * a;
  const double factor = 1 - ha + ha * ha / 2 - ha * ha * ha / 6 + ha * ha * ha * ha / 24;
  CHECK_THAT(x[0], Catch::Matchers::WithinAbs(factor, 1e-15));
  CHECK_THAT(x[1], Catch::Matchers::WithinAbs(-2 * factor, 1e-15));
}

TEMPLATE_TEST_CASE("rk4 is fourth order on the unicycle arc", "[rk4]", float, double) {
  // Constant (v, omega) from (x0, y0, th0): x = x0 + v/w (sin(th0 + w t) - sin th0),
  // y = y0 - v/w (cos(th0 + w t) - cos th0), th = th0 + w t.
  using S = TestType;
  const KinematicModel<S> model;
  const double v = 1.5, w = 0.8, x0 = 0.3, y0 = -0.7, th0 = 0.4, duration = 4.0;
  const Velocity<S> input{S(v), S(w)};
  const auto rhs = [&](S, const Pose<S>& p) { return model.derivative(p, input); };
  const auto error = [&](int steps) {
    const S dt = S(duration / steps);
    Pose<S> p{S(x0), S(y0), S(th0)};
    for (int k = 0; k < steps; ++k) p = rk4_step(rhs, S(k) * dt, p, dt);
    const double th = th0 + w * duration;
    const Eigen::Vector3d exact(x0 + v / w * (std::sin(th) - std::sin(th0)),
                                y0 - v / w * (std::cos(th) - std::cos(th0)), th);
    return (p.template cast<double>() - exact).norm();
  };
  // Coarse steps for float keep truncation error far above float rounding.
  const int base = std::is_same_v<S, float> ? 4 : 8;
  const double e1 = error(base), e2 = error(2 * base), e3 = error(4 * base);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  INFO("errors " << e1 << " " << e2 << " " << e3 << " orders " << order12 << " " << order23);
  CHECK(order12 > 3.7);
  CHECK(order12 < 4.3);
  CHECK(order23 > 3.7);
  CHECK(order23 < 4.3);
}
