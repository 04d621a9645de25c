/// @file
/// @brief Fixed-step classical Runge–Kutta (RK4), generic over the right-hand side and the state.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <utility>

#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control {

/// @brief One classical RK4 step of ẋ = f(t, x) from (t, x) to t + dt, given the first stage
/// k1 = f(t, x) (a caller that has already evaluated f there saves one evaluation).
///
/// Fourth-order accurate where f is smooth over the step; across a discontinuity of f (a law
/// switch inside the step) only first-order, which is why closed_loop_step() holds the law over
/// a step. No allocation: the stages are fixed-size Eigen vectors on the stack.
/// @param f callable `f(t, x)` returning the derivative (convertible to @p State)
/// @param t time at the start of the step [s]
/// @param x state at t; any fixed-size Eigen column vector
/// @param dt step [s]
/// @param k1 f(t, x)
/// @return the state at t + dt
template <typename Rhs, typename State>
UNICYCLE_CONTROL_INLINE State rk4_step(Rhs&& f, const typename State::Scalar& t, const State& x,
                                       const typename State::Scalar& dt, const State& k1) {
  static_assert(State::SizeAtCompileTime != Eigen::Dynamic,
                "rk4_step: the state must be a fixed-size Eigen vector");
  static_assert(State::ColsAtCompileTime == 1, "rk4_step: the state must be a column vector");
  using Scalar = typename State::Scalar;
  const Scalar half = dt / Scalar(2);
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + dt, State(x + dt * k3));
  return x + (dt / Scalar(6)) * (k1 + Scalar(2) * (k2 + k3) + k4);
}

/// @brief One classical RK4 step of ẋ = f(t, x) from (t, x) to t + dt.
/// @param f callable `f(t, x)` returning the derivative (convertible to @p State)
/// @param t time at the start of the step [s]
/// @param x state at t; any fixed-size Eigen column vector
/// @param dt step [s]
/// @return the state at t + dt
template <typename Rhs, typename State>
UNICYCLE_CONTROL_INLINE State rk4_step(Rhs&& f, const typename State::Scalar& t, const State& x,
                                       const typename State::Scalar& dt) {
  const State k1 = f(t, x);
  return rk4_step(std::forward<Rhs>(f), t, x, dt, k1);
}

}  // namespace unicycle_control
