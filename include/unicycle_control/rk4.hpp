/// @file
/// @brief Fixed-step classical Runge–Kutta (RK4), generic over the right-hand side and the state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <utility>

#include "unicycle_control/detail/coefficients.hpp"
#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control {

/// @brief One classical RK4 step of ẋ = f(t, x) from (t, x) to t + dt, given the first stage
/// k1 = f(t, x) (a caller that has already evaluated f there saves one evaluation).
///
/// Fourth-order accurate where f is smooth over the step; across a discontinuity of f (a law
/// switch inside the step) only first-order, which is why closed_loop_step() holds the law over
/// a step. No allocation: the stages are fixed-size arrays on the stack.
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
  using Coefficients = std::array<Scalar, static_cast<std::size_t>(State::SizeAtCompileTime)>;
  using Indices = std::make_index_sequence<static_cast<std::size_t>(State::SizeAtCompileTime)>;
  // The stages live in std::arrays and are combined one coefficient at a time with constant
  // indices, so the compiler keeps them in registers; as Eigen expressions, 2-wide packets over
  // 3- and 5-element vectors built coefficient by coefficient went through memory and took a
  // third of the step's time (docs/performance.md). Same operations, same order, same results.
  const Coefficients x0 = detail::coefficients(x, Indices{});
  const Scalar half = dt / Scalar(2);
  const Coefficients c1 = detail::coefficients(k1, Indices{});
  const Coefficients c2 = detail::rk4_stage<State>(f, t + half, x0, half, c1, Indices{});
  const Coefficients c3 = detail::rk4_stage<State>(f, t + half, x0, half, c2, Indices{});
  const Coefficients c4 = detail::rk4_stage<State>(f, t + dt, x0, dt, c3, Indices{});
  return detail::rk4_combination<State>(x0, dt / Scalar(6), c1, c2, c3, c4, Indices{});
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
