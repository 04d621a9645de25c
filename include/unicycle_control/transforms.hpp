/// @file
/// @brief Coordinate and input transforms (2), (3) between the unicycle and the nonholonomic
/// integrator (4) / extended nonholonomic double integrator (5), and their inverses.
///
/// Derivations: docs/derivations.md, sections 2-4. Along the robot ż1 = ω, ż2 = v − ω z3, ż3 = ω
/// z2, so ẋ1 = ω and ẋ2 = v − ω z3; differentiating once more, z̈2 = v̇ − ω̇ z3 − ω² z2. θ is used as
/// given (not wrapped): x1 = θ.
#pragma once

#include <cmath>
#include "unicycle_control/detail/inline.hpp"

#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Eq. (2) with sin θ and cos θ supplied: z1 = θ, z2 = x cos θ + y sin θ,
/// z3 = x sin θ − y cos θ.
/// @param pose (x, y, θ), or any vector whose first three entries are the pose
/// @param heading θ = pose's θ with its sine and cosine
template <typename Derived>
UNICYCLE_CONTROL_INLINE PowerForm<typename Derived::Scalar> to_power_form(
    const Eigen::MatrixBase<Derived>& pose, const HeadingTrig<typename Derived::Scalar>& heading) {
  using Scalar = typename Derived::Scalar;
  const Scalar x = pose[state_index::kX];
  const Scalar y = pose[state_index::kY];
  const Scalar c = heading.cos_theta;
  const Scalar s = heading.sin_theta;
  return PowerForm<Scalar>(pose[state_index::kTheta], x * c + y * s, x * s - y * c);
}

/// @brief Eq. (2): z1 = θ, z2 = x cos θ + y sin θ, z3 = x sin θ − y cos θ.
/// @param pose (x, y, θ), or any vector whose first three entries are the pose
template <typename Derived>
UNICYCLE_CONTROL_INLINE PowerForm<typename Derived::Scalar> to_power_form(
    const Eigen::MatrixBase<Derived>& pose) {
  using Scalar = typename Derived::Scalar;
  return to_power_form(pose, HeadingTrig<Scalar>::of(pose[state_index::kTheta]));
}

/// @brief Eqs. (2), (3): pose → (x1, x2, x3) with x1 = z1, x2 = z2, x3 = −2 z3 + z1 z2.
/// @param pose (x, y, θ), or any vector whose first three entries are the pose.
template <typename Derived>
IntegratorState<typename Derived::Scalar> to_integrator(const Eigen::MatrixBase<Derived>& pose) {
  return detail::integrator_from_power_form(to_power_form(pose));
}

/// @brief Inverse of to_integrator: θ = x1, z3 = (x1 x2 − x3) / 2,
/// x = z2 cos θ + z3 sin θ, y = z2 sin θ − z3 cos θ.
template <typename Scalar>
Pose<Scalar> pose_from_integrator(const IntegratorState<Scalar>& x) {
  using std::cos;
  using std::sin;
  const Scalar theta = x[0];
  const Scalar z2 = x[1];
  const Scalar z3 = (x[0] * x[1] - x[2]) / Scalar(2);
  const Scalar c = cos(theta);
  const Scalar s = sin(theta);
  return Pose<Scalar>(z2 * c + z3 * s, z2 * s - z3 * c, theta);
}

/// @brief Kinematic input transform of (4): u1 = ω, u2 = v − z3 ω.
///
/// The same map takes the dynamic state's (v, ω) to (ẋ1, ẋ2).
/// @param pose (x, y, θ) at which the input acts
/// @param velocity (v [m/s], ω [rad/s])
template <typename Scalar>
IntegratorInput<Scalar> velocity_to_integrator_input(const Pose<Scalar>& pose,
                                                     const Velocity<Scalar>& velocity) {
  const Scalar z3 = to_power_form(pose)[2];
  const Scalar omega = velocity[input_index::kAngular];
  return IntegratorInput<Scalar>(omega, velocity[input_index::kLinear] - z3 * omega);
}

/// @brief Inverse kinematic input transform: ω = u1, v = u2 + z3 u1.
template <typename Scalar>
Velocity<Scalar> integrator_input_to_velocity(const Pose<Scalar>& pose,
                                              const IntegratorInput<Scalar>& u) {
  return detail::velocity_from_integrator_input(to_power_form(pose), u);
}

/// @brief Dynamic state (x, y, θ, v, ω) → ρ = (x1, x2, x3, ẋ1, ẋ2) with ẋ1 = ω, ẋ2 = v − ω z3.
template <typename Scalar>
DoubleIntegratorState<Scalar> to_double_integrator(const DynamicState<Scalar>& state) {
  return detail::double_integrator_from_power_form(to_power_form(state.template head<3>()), state);
}

/// @brief Inverse of to_double_integrator: the pose from (x1, x2, x3), ω = ẋ1, v = ẋ2 + ω z3.
template <typename Scalar>
DynamicState<Scalar> state_from_double_integrator(const DoubleIntegratorState<Scalar>& rho) {
  const Pose<Scalar> pose = pose_from_integrator<Scalar>(rho.template head<3>());
  const Scalar z3 = (rho[0] * rho[1] - rho[2]) / Scalar(2);
  const Scalar omega = rho[3];
  DynamicState<Scalar> state;
  state << pose, rho[4] + omega * z3, omega;
  return state;
}

/// @brief Dynamic input transform of (5): u1 = N / I, u2 = F / m − (N / I) z3 − ω² z2.
/// @param state (x, y, θ, v, ω) at which the input acts
/// @param wrench (F [N], N [N m])
/// @param model m and I
template <typename Scalar>
IntegratorInput<Scalar> wrench_to_integrator_input(const DynamicState<Scalar>& state,
                                                   const Wrench<Scalar>& wrench,
                                                   const DynamicModelParams<Scalar>& model) {
  const PowerForm<Scalar> z = to_power_form(state.template head<3>());
  const Scalar omega = state[state_index::kOmega];
  const Scalar u1 = wrench[input_index::kAngular] / model.inertia;
  return IntegratorInput<Scalar>(
      u1, wrench[input_index::kLinear] / model.mass - u1 * z[2] - omega * omega * z[1]);
}

/// @brief Inverse dynamic input transform: N = I u1, F = m (u2 + u1 z3 + ω² z2).
template <typename Scalar>
Wrench<Scalar> integrator_input_to_wrench(const DynamicState<Scalar>& state,
                                          const IntegratorInput<Scalar>& u,
                                          const DynamicModelParams<Scalar>& model) {
  return detail::wrench_from_integrator_input(to_power_form(state.template head<3>()), state, u,
                                              model);
}

}  // namespace unicycle_control
