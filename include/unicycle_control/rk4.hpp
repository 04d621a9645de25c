/// @file
/// @brief Fixed-step classical Runge–Kutta (RK4), generic over the right-hand side and the state.
#pragma once

#include <Eigen/Core>
#include <type_traits>
#include <utility>
#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control {

namespace detail {

// a + h b, coefficient by coefficient. Element loops rather than Eigen's packet expressions: the
// stages' derivatives are built one coefficient at a time, and a 16-byte packet load of such a
// vector stalls store-to-load forwarding on x86 (README, Performance).
template <typename State>
UNICYCLE_CONTROL_INLINE State axpy(const State& a, const typename State::Scalar& h,
                                   const State& b) {
  State out;
  for (int i = 0; i < State::SizeAtCompileTime; ++i) out.coeffRef(i) = a.coeff(i) + h * b.coeff(i);
  return out;
}

}  // namespace detail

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
  const State k2 = f(t + half, detail::axpy(x, half, k1));
  const State k3 = f(t + half, detail::axpy(x, half, k2));
  const State k4 = f(t + dt, detail::axpy(x, dt, k3));
  const Scalar sixth = dt / Scalar(6);
  State next;
  for (int i = 0; i < State::SizeAtCompileTime; ++i) {
    next.coeffRef(i) =
        x.coeff(i) + sixth * (k1.coeff(i) + Scalar(2) * (k2.coeff(i) + k3.coeff(i)) + k4.coeff(i));
  }
  return next;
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
