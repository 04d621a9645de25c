/// @file
/// @brief Coefficient-by-coefficient arithmetic on fixed-size vectors for rk4_step(): constant
/// indices, so that the compiler keeps the stages in registers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <utility>

#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control::detail {

template <typename State, std::size_t... I>
UNICYCLE_CONTROL_INLINE std::array<typename State::Scalar, sizeof...(I)> coefficients(
    const State& v, std::index_sequence<I...> /*unused*/) {
  return {v[static_cast<Eigen::Index>(I)]...};
}

// x0 + h k, coefficient by coefficient.
template <typename State, typename Coefficients, std::size_t... I>
UNICYCLE_CONTROL_INLINE State axpy(const Coefficients& x0, const typename State::Scalar& h,
                                   const Coefficients& k, std::index_sequence<I...> /*unused*/) {
  State out;
  ((out[static_cast<Eigen::Index>(I)] = x0[I] + h * k[I]), ...);
  return out;
}

// f(t, x0 + h k), as coefficients.
template <typename State, typename Rhs, typename Coefficients, std::size_t... I>
UNICYCLE_CONTROL_INLINE Coefficients rk4_stage(Rhs& f, const typename State::Scalar& t,
                                               const Coefficients& x0,
                                               const typename State::Scalar& h,
                                               const Coefficients& k,
                                               std::index_sequence<I...> indices) {
  return coefficients(State(f(t, axpy<State>(x0, h, k, indices))), indices);
}

// x0 + (dt / 6) (k1 + 2 (k2 + k3) + k4), associated as Eigen evaluates the vector expression.
template <typename State, typename Coefficients, std::size_t... I>
UNICYCLE_CONTROL_INLINE State rk4_combination(const Coefficients& x0,
                                              const typename State::Scalar& sixth_dt,
                                              const Coefficients& k1, const Coefficients& k2,
                                              const Coefficients& k3, const Coefficients& k4,
                                              std::index_sequence<I...> /*unused*/) {
  using Scalar = typename State::Scalar;
  State out;
  ((out[static_cast<Eigen::Index>(I)] =
        x0[I] + sixth_dt * (k1[I] + Scalar(2) * (k2[I] + k3[I]) + k4[I])),
   ...);
  return out;
}

}  // namespace unicycle_control::detail
