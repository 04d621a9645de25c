/// @file
/// @brief The paper's Table 1: model parameters and control gains of the Section IV simulation.
///
/// The parameter structs default to these values; they are also reachable by name here. Table 1
/// gives no switching threshold η̄, no force or torque limits, and does not say whether the
/// velocity-tracking gain is scaled by m and I (docs/derivations.md, notes 1 and 4).
#pragma once

namespace unicycle_control::table1 {

inline constexpr double kMass = 10.0;     ///< m [kg]
inline constexpr double kInertia = 15.0;  ///< I [kg m²]

// Kinematic controller, laws (6) and (7).
inline constexpr double kKinematicK1 = 0.6;  ///< k1 [1/s]
inline constexpr double kKinematicK2 = 0.9;  ///< k2 [1/s]
inline constexpr double kKinematicKs = 2.0;  ///< ks [1/s]
inline constexpr double kKinematicKp = 0.9;  ///< kp [1/s in x-units]

// Dynamic controller, laws (8) and (9).
inline constexpr double kDynamicK1 = 0.25;  ///< k1 [1/s²]
inline constexpr double kDynamicK2 = 0.75;  ///< k2 [1/s]
inline constexpr double kDynamicK3 = 0.25;  ///< k3 [1/s²]
inline constexpr double kDynamicKs1 = 0.3;  ///< ks1 [1/s²]
inline constexpr double kDynamicKs2 = 0.4;  ///< ks2 [1/s]
inline constexpr double kDynamicKd = 0.5;   ///< kd [1/s² in x-units]

/// "feedback gain = 200": the proportional gain tracking the kinematic controller's (v, ω).
inline constexpr double kVelocityFeedbackGain = 200.0;

}  // namespace unicycle_control::table1
