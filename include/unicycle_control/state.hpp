/// @file
/// @brief State and input vector types, their layout and units.
///
/// All quantities are SI: metres, radians, seconds, kilograms, newtons. The pose (x, y) is the
/// centre of the wheel axle in the world frame, θ the heading from the world x-axis,
/// counter-clockwise positive. The transforms do not wrap θ: x1 = θ as given (equations.md,
/// note 6); wrap it before calling them when θ may have wound up.
#pragma once

#include <Eigen/Core>

namespace unicycle_control {

/// @brief Indices into Pose and DynamicState (the pose is the first three entries of both).
namespace state_index {
inline constexpr int kX = 0;      ///< x [m]
inline constexpr int kY = 1;      ///< y [m]
inline constexpr int kTheta = 2;  ///< θ [rad]
inline constexpr int kV = 3;      ///< forward speed v [m/s] (DynamicState only)
inline constexpr int kOmega = 4;  ///< turning rate ω [rad/s] (DynamicState only)
}  // namespace state_index

/// @brief Indices into the two-element robot inputs: (v, ω) for the kinematic model and (F, N)
/// for the dynamic model.
namespace input_index {
inline constexpr int kLinear = 0;   ///< v [m/s] or F [N]
inline constexpr int kAngular = 1;  ///< ω [rad/s] or N [N m]
}  // namespace input_index

/// @brief (x [m], y [m], θ [rad]): the kinematic model's state.
template <typename Scalar>
using Pose = Eigen::Matrix<Scalar, 3, 1>;

/// @brief (x [m], y [m], θ [rad], v [m/s], ω [rad/s]): the dynamic model's state.
template <typename Scalar>
using DynamicState = Eigen::Matrix<Scalar, 5, 1>;

/// @brief (v [m/s], ω [rad/s]): the kinematic model's input.
template <typename Scalar>
using Velocity = Eigen::Matrix<Scalar, 2, 1>;

/// @brief (F [N], N [N m]): the dynamic model's input, pushing force and steering torque.
template <typename Scalar>
using Wrench = Eigen::Matrix<Scalar, 2, 1>;

/// @brief (z1, z2, z3), the power-form coordinates of eq. (2).
template <typename Scalar>
using PowerForm = Eigen::Matrix<Scalar, 3, 1>;

/// @brief (x1, x2, x3), the nonholonomic-integrator coordinates of eqs. (3), (4).
template <typename Scalar>
using IntegratorState = Eigen::Matrix<Scalar, 3, 1>;

/// @brief ρ = (x1, x2, x3, ẋ1, ẋ2), the extended nonholonomic double integrator's state (5).
template <typename Scalar>
using DoubleIntegratorState = Eigen::Matrix<Scalar, 5, 1>;

/// @brief (u1, u2), the input of the nonholonomic integrator (4) or double integrator (5).
template <typename Scalar>
using IntegratorInput = Eigen::Matrix<Scalar, 2, 1>;

using Posed = Pose<double>;
using Posef = Pose<float>;
using DynamicStated = DynamicState<double>;
using DynamicStatef = DynamicState<float>;
using Velocityd = Velocity<double>;
using Velocityf = Velocity<float>;
using Wrenchd = Wrench<double>;
using Wrenchf = Wrench<float>;
using PowerFormd = PowerForm<double>;
using PowerFormf = PowerForm<float>;
using IntegratorStated = IntegratorState<double>;
using IntegratorStatef = IntegratorState<float>;
using DoubleIntegratorStated = DoubleIntegratorState<double>;
using DoubleIntegratorStatef = DoubleIntegratorState<float>;
using IntegratorInputd = IntegratorInput<double>;
using IntegratorInputf = IntegratorInput<float>;

/// @brief Which of the two control laws of a switched controller acts (Fig. 6's labels).
enum class Law : int {
  kSingularity = 0,  ///< laws (7) and (9), used while |η| ≥ η̄
  kInvariant = 1,    ///< laws (6) and (8), used while |η| < η̄
};

}  // namespace unicycle_control
