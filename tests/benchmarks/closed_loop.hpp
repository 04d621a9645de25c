// The closed loop measured by the benchmarks and the instruction counter: the dynamic model under
// the switched dynamic controller, stepped by this library, by Boost.Odeint's runge_kutta4 (with a
// std::array and with an Eigen state) and by a naive dynamic-size Eigen RK4.
#pragma once

#include <array>
#include <functional>

#include <Eigen/Core>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "unicycle_control/unicycle_control.hpp"

namespace bench {

namespace uc = unicycle_control;

inline uc::DynamicStated parking_start() {
  uc::DynamicStated s;
  s << 0.0, 2.0, 0.0, 0.0, 0.0;
  return s;
}

// The library: the law selected at the step's start, held over the four stages.
struct LibraryStepper {
  uc::DynamicModeld model;
  uc::DynamicControllerd controller;
  void step(uc::DynamicStated& s, double t, double dt) const {
    s = uc::closed_loop_step(model, controller, s, t, dt).next;
  }
};

// What a user writes with odeint: the same model and controller in the system function, which
// evaluates the switched controller at each of the four stages (as many evaluations as ours).
using ArrayState = std::array<double, 5>;
struct OdeintArraySystem {
  const uc::DynamicModeld* model;
  const uc::DynamicControllerd* controller;
  void operator()(const ArrayState& x, ArrayState& dxdt, double /*t*/) const {
    const uc::DynamicStated s = Eigen::Map<const uc::DynamicStated>(x.data());
    Eigen::Map<uc::DynamicStated>(dxdt.data()) = model->derivative(s, (*controller)(s));
  }
};

struct OdeintEigenSystem {
  const uc::DynamicModeld* model;
  const uc::DynamicControllerd* controller;
  void operator()(const uc::DynamicStated& x, uc::DynamicStated& dxdt, double /*t*/) const {
    dxdt = model->derivative(x, (*controller)(x));
  }
};

using OdeintArrayStepper = boost::numeric::odeint::runge_kutta4<ArrayState>;
using OdeintEigenStepper =
    boost::numeric::odeint::runge_kutta4<uc::DynamicStated, double, uc::DynamicStated, double,
                                         boost::numeric::odeint::vector_space_algebra>;

// The pattern to avoid: dynamic-size vectors and a std::function right-hand side.
struct NaiveEigenStepper {
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> f;
  void step(Eigen::VectorXd& x, double dt) const {
    const Eigen::VectorXd k1 = f(x);
    const Eigen::VectorXd k2 = f(x + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = f(x + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
};

inline NaiveEigenStepper make_naive(const uc::DynamicModeld& model,
                                    const uc::DynamicControllerd& controller) {
  return {[&model, &controller](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const uc::DynamicStated s = x;
    return model.derivative(s, controller(s));
  }};
}

}  // namespace bench
