/// @file
/// @brief The transforms (3) and the input maps of (4), (5), written on the power-form
/// coordinates z of (2) so that a controller computes sin θ and cos θ once per call.
#pragma once

#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control::detail {

// Eq. (3): x1 = z1, x2 = z2, x3 = −2 z3 + z1 z2.
template <typename Scalar>
UNICYCLE_CONTROL_INLINE IntegratorState<Scalar> integrator_from_power_form(
    const PowerForm<Scalar>& z) {
  return IntegratorState<Scalar>(z[0], z[1], Scalar(-2) * z[2] + z[0] * z[1]);
}

// ρ = (x1, x2, x3, ẋ1, ẋ2) with ẋ1 = ω, ẋ2 = v − ω z3.
template <typename Scalar>
UNICYCLE_CONTROL_INLINE DoubleIntegratorState<Scalar> double_integrator_from_power_form(
    const PowerForm<Scalar>& z, const DynamicState<Scalar>& state) {
  const Scalar omega = state[state_index::kOmega];
  DoubleIntegratorState<Scalar> rho;
  rho << integrator_from_power_form(z), omega, state[state_index::kV] - omega * z[2];
  return rho;
}

// Inverse input transform of (4): ω = u1, v = u2 + z3 u1.
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Velocity<Scalar> velocity_from_integrator_input(
    const PowerForm<Scalar>& z, const IntegratorInput<Scalar>& u) {
  return Velocity<Scalar>(u[1] + z[2] * u[0], u[0]);
}

// Inverse input transform of (5): N = I u1, F = m (u2 + u1 z3 + ω² z2).
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Wrench<Scalar> wrench_from_integrator_input(
    const PowerForm<Scalar>& z, const DynamicState<Scalar>& state, const IntegratorInput<Scalar>& u,
    const DynamicModelParams<Scalar>& model) {
  const Scalar omega = state[state_index::kOmega];
  return Wrench<Scalar>(model.mass * (u[1] + u[0] * z[2] + omega * omega * z[1]),
                        model.inertia * u[0]);
}

}  // namespace unicycle_control::detail
