// A custom Scalar, proven: the laws, the coordinate transforms, the models and the RK4 step
// instantiated with Eigen::AutoDiffScalar, their Jacobians against the closed form (law (6)) and
// against central differences of the double instantiation (the rest). The Jacobian of law (6) is
// what a user linearising the closed loop wants.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_laws.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/error.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/rk4.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/transforms.hpp"

using namespace unicycle_control;

namespace {

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

// The vector @p x as AutoDiff scalars seeded with the identity (d x_i / d x_j = δij).
template <typename Out, typename In>
Out seeded(const In& x) {
  constexpr int n = In::RowsAtCompileTime;
  Out out;
  for (int i = 0; i < n; ++i) out[i] = AD<n>(x[i], n, i);
  return out;
}

// The rows' derivatives of an AutoDiff vector as a Jacobian.
template <int M, int N, typename V>
Eigen::Matrix<double, M, N> jacobian(const V& v) {
  Eigen::Matrix<double, M, N> j;
  for (int i = 0; i < M; ++i) j.row(i) = v[i].derivatives().transpose();
  return j;
}

// The central-difference Jacobian of f at x (h = 1e-6: the error is O(h²) + rounding/h ≈ 1e-9).
template <int M, typename F, typename X>
Eigen::Matrix<double, M, X::RowsAtCompileTime> central(const F& f, const X& x) {
  constexpr int n = X::RowsAtCompileTime;
  Eigen::Matrix<double, M, n> j;
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    X plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    j.col(k) =
        (Eigen::Matrix<double, M, 1>(f(plus)) - Eigen::Matrix<double, M, 1>(f(minus))) / (2 * h);
  }
  return j;
}

}  // namespace

TEST_CASE("law 6 with AutoDiff scalars gives its closed-form Jacobian", "[autodiff]") {
  const double k1 = 1.3, k2 = 3.7;
  const std::vector<Eigen::Vector3d> states = {
      {0.3, -0.7, 0.2}, {-1.5, 0.4, 2.0}, {2.0, 1.0, -0.6}, {0.05, -0.02, 0.001}};
  for (const Eigen::Vector3d& v : states) {
    const IntegratorStated x(v);
    INFO("x = " << v.transpose());
    using S = AD<3>;
    const auto u =
        KinematicInvariantLaw<S>::evaluate({S(k1), S(k2)}, seeded<IntegratorState<S>>(x));
    const Eigen::Matrix<double, 2, 3> j = jacobian<2, 3>(u);
    // u1 = −k1 x1 + k2 x3 x2 / r², u2 = −k1 x2 − k2 x3 x1 / r², differentiated by hand.
    const double x1 = x[0], x2 = x[1], x3 = x[2], r2 = x1 * x1 + x2 * x2, r4 = r2 * r2;
    Eigen::Matrix<double, 2, 3> expected;
    expected << -k1 - 2 * k2 * x3 * x2 * x1 / r4, k2 * x3 * (1 / r2 - 2 * x2 * x2 / r4),
        k2 * x2 / r2, -k2 * x3 * (1 / r2 - 2 * x1 * x1 / r4), -k1 + 2 * k2 * x3 * x1 * x2 / r4,
        -k2 * x1 / r2;
    CHECK((j - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1 + expected.cwiseAbs().maxCoeff()));
    // And the values are the double instantiation's, bit for bit.
    const IntegratorInputd ud = KinematicInvariantLawd::evaluate({k1, k2}, x);
    CHECK(u[0].value() == ud[0]);
    CHECK(u[1].value() == ud[1]);
  }
}

TEST_CASE("transforms models and laws 7 8 9 with AutoDiff match central differences",
          "[autodiff]") {
  const auto near = [](const auto& a, const auto& b) {
    return (a - b).cwiseAbs().maxCoeff() <= 1e-6 * (1 + b.cwiseAbs().maxCoeff());
  };
  const Posed pose(1.2, -0.4, 0.7);
  {
    using S = AD<3>;
    const auto x = to_integrator(seeded<Pose<S>>(pose));
    CHECK(
        near(jacobian<3, 3>(x), central<3>([](const Posed& p) { return to_integrator(p); }, pose)));
    const IntegratorStated xd = to_integrator(pose);
    const auto back = pose_from_integrator(seeded<IntegratorState<S>>(xd));
    CHECK(near(jacobian<3, 3>(back),
               central<3>([](const IntegratorStated& q) { return pose_from_integrator(q); }, xd)));
    // η = x3 / r: its gradient, and the value on D∞ (±inf, as for double).
    const auto eta = singularity_measure(seeded<IntegratorState<S>>(xd));
    const Eigen::RowVector3d grad = eta.derivatives().transpose();
    CHECK(near(grad, central<1>(
                         [](const IntegratorStated& q) {
                           return Eigen::Matrix<double, 1, 1>(singularity_measure(q));
                         },
                         xd)));
    CHECK(singularity_measure(IntegratorState<S>(S(0), S(0), S(0.5))).value() ==
          std::numeric_limits<double>::infinity());
    // The inverse's Jacobian is the forward one's inverse (round trip).
    CHECK(near(Eigen::Matrix3d(jacobian<3, 3>(back) * jacobian<3, 3>(x)),
               Eigen::Matrix3d(Eigen::Matrix3d::Identity())));
    const KinematicSingularityGainsd g{2.1, 0.8};
    const auto us =
        KinematicSingularityLaw<S>::evaluate({S(g.ks), S(g.kp)}, seeded<IntegratorState<S>>(xd));
    CHECK(near(jacobian<2, 3>(us), central<2>(
                                       [&](const IntegratorStated& q) {
                                         return KinematicSingularityLawd::evaluate(g, q);
                                       },
                                       xd)));
  }
  {
    using S = AD<5>;
    DynamicStated s;
    s << 1.2, -0.4, 0.7, 0.3, -0.2;
    const DynamicModeld model;
    const DynamicModel<S> model_ad;
    const Wrenchd w(2.0, -1.5);
    const auto f = model_ad.derivative(seeded<DynamicState<S>>(s), Wrench<S>(S(w[0]), S(w[1])));
    CHECK(near(jacobian<5, 5>(f),
               central<5>([&](const DynamicStated& q) { return model.derivative(q, w); }, s)));
    const DoubleIntegratorStated rho = to_double_integrator(s);
    const auto ui =
        DynamicInvariantLaw<S>::evaluate({S(1), S(3), S(2)}, seeded<DoubleIntegratorState<S>>(rho));
    CHECK(near(jacobian<2, 5>(ui), central<2>(
                                       [](const DoubleIntegratorStated& q) {
                                         return DynamicInvariantLawd::evaluate({1, 3, 2}, q);
                                       },
                                       rho)));
    // One RK4 step of the dynamic model: the sensitivity of the next state to this one.
    const auto step_ad = rk4_step(
        [&](const S&, const DynamicState<S>& q) {
          return model_ad.derivative(q, Wrench<S>(S(w[0]), S(w[1])));
        },
        S(0), seeded<DynamicState<S>>(s), S(0.01));
    CHECK(near(jacobian<5, 5>(step_ad), central<5>(
                                            [&](const DynamicStated& q) {
                                              return rk4_step(
                                                  [&](double, const DynamicStated& z) {
                                                    return model.derivative(z, w);
                                                  },
                                                  0.0, q, 0.01);
                                            },
                                            s)));
  }
}

TEST_CASE("finiteness and NaN tests of a scalar other than float and double", "[autodiff]") {
  // Neither float nor double: the generic branch, x - x == 0 and x != x.
  const auto check = [](auto type) {
    using S = decltype(type);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const double finite : {0.0, -0.0, 1.5, -3e300, 4.9e-324}) {
      CHECK(detail::is_finite(S(finite)));
      CHECK_FALSE(detail::is_nan(S(finite)));
    }
    for (const double infinite : {inf, -inf}) {
      CHECK_FALSE(detail::is_finite(S(infinite)));
      CHECK_FALSE(detail::is_nan(S(infinite)));
    }
    CHECK_FALSE(detail::is_finite(S(nan)));
    CHECK(detail::is_nan(S(nan)));
  };
  check(AD<2>());
  check(static_cast<long double>(0));
}

TEST_CASE("a refusal prints a custom scalar's value with 17 significant digits", "[autodiff]") {
  for (const double value : {-0.1, -2.0 / 3.0, -1e-300}) {
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.17g", value);
    CHECK(std::string(detail::format_value(AD<2>(value, 2, 0)).c_str()) == expected);
    try {
      detail::require_positive("Gains::k1", AD<2>(value));
      FAIL("no refusal of " << value);
    } catch (const InvalidParameter& e) {
      CHECK(std::string(e.what()).find(std::string("Gains::k1 = ") + expected + " ") !=
            std::string::npos);
    }
  }
}
