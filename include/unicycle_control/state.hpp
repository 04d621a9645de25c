/// @file
/// @brief State and input vector types, their layout and units.
///
/// All quantities are SI: metres, radians, seconds, kilograms, newtons. The pose (x, y) is the
/// centre of the wheel axle in the world frame, θ the heading from the world x-axis,
/// counter-clockwise positive. The transforms do not wrap θ: x1 = θ as given (docs/derivations.md,
/// note 6); wrap it before calling them when θ may have wound up.
#pragma once

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/tagged_vector.hpp"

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

/// @brief The tags that make each vector quantity a distinct type (see tagged_vector.hpp).
namespace quantity {
struct Pose;
struct DynamicState;
struct Velocity;
struct Wrench;
struct PowerForm;
struct IntegratorState;
struct DoubleIntegratorState;
struct IntegratorInput;
}  // namespace quantity

/// @brief (x [m], y [m], θ [rad]): the kinematic model's state.
template <typename Scalar>
using Pose = TaggedVector<quantity::Pose, Scalar, 3>;

/// @brief (x [m], y [m], θ [rad], v [m/s], ω [rad/s]): the dynamic model's state.
template <typename Scalar>
using DynamicState = TaggedVector<quantity::DynamicState, Scalar, 5>;

/// @brief (v [m/s], ω [rad/s]): the kinematic model's input.
template <typename Scalar>
using Velocity = TaggedVector<quantity::Velocity, Scalar, 2>;

/// @brief (F [N], N [N m]): the dynamic model's input, pushing force and steering torque.
template <typename Scalar>
using Wrench = TaggedVector<quantity::Wrench, Scalar, 2>;

/// @brief (z1, z2, z3), the power-form coordinates of eq. (2).
template <typename Scalar>
using PowerForm = TaggedVector<quantity::PowerForm, Scalar, 3>;

/// @brief (x1, x2, x3), the nonholonomic-integrator coordinates of eqs. (3), (4).
template <typename Scalar>
using IntegratorState = TaggedVector<quantity::IntegratorState, Scalar, 3>;

/// @brief ρ = (x1, x2, x3, ẋ1, ẋ2), the extended nonholonomic double integrator's state (5).
template <typename Scalar>
using DoubleIntegratorState = TaggedVector<quantity::DoubleIntegratorState, Scalar, 5>;

/// @brief (u1, u2), the input of the nonholonomic integrator (4) or double integrator (5).
template <typename Scalar>
using IntegratorInput = TaggedVector<quantity::IntegratorInput, Scalar, 2>;

UNICYCLE_CONTROL_SCALAR_ALIASES(Pose);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicState);
UNICYCLE_CONTROL_SCALAR_ALIASES(Velocity);
UNICYCLE_CONTROL_SCALAR_ALIASES(Wrench);
UNICYCLE_CONTROL_SCALAR_ALIASES(PowerForm);
UNICYCLE_CONTROL_SCALAR_ALIASES(IntegratorState);
UNICYCLE_CONTROL_SCALAR_ALIASES(DoubleIntegratorState);
UNICYCLE_CONTROL_SCALAR_ALIASES(IntegratorInput);

/// @brief Which of the two control laws of a switched controller acts (Fig. 6's labels).
enum class Law : int {
  kSingularity = 0,  ///< laws (7) and (9), used while |η| ≥ η̄
  kInvariant = 1,    ///< laws (6) and (8), used while |η| < η̄
};

}  // namespace unicycle_control
