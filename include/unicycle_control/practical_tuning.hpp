/// @file
/// @brief Gains and η̄ of the practical mode from what a user knows about the robot: its limits,
/// mass and inertia, and the control period (docs/derivations.md, section 10, "Tuning").
#pragma once

#include <algorithm>
#include <cmath>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/practical_controller.hpp"

namespace unicycle_control {

/// @brief The practical mode's slowest rate k1 [1/s] is at least this by default (section 10,
/// "Tuning"; KinematicRobot::min_rate).
inline constexpr double kMinRate = 1;

/// @brief A kinematic robot: velocity bounds, the control period and the measurement noise.
template <typename Scalar>
struct KinematicRobot {
  Scalar max_speed = Scalar(1);          ///< |v| bound [m/s], > 0
  Scalar max_turn_rate = Scalar(2);      ///< |ω| bound [rad/s], > 0
  Scalar control_period = Scalar(0.01);  ///< T [s], > 0
  /// σ of the measured x and y [m], ≥ 0 (0: noise-free). The noise floor r_f is raised with it
  /// so that the loop stays mean-square stable about the goal (section 10, "Noise and the
  /// period").
  Scalar position_noise = Scalar(0);
  /// The slowest rate k1 at least [1/s], > 0 (+∞: the sampling bound's): the rate of the
  /// unsaturated tail to the goal, which moves at about k1 times its distance and brakes at
  /// k1 times its speed. Docking ends in that tail: at 2 /s (docs/docking.md).
  Scalar min_rate = Scalar(kMinRate);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("KinematicRobot::max_speed", max_speed);
    detail::require_positive("KinematicRobot::max_turn_rate", max_turn_rate);
    detail::require_positive("KinematicRobot::control_period", control_period);
    detail::require_non_negative("KinematicRobot::position_noise", position_noise);
    detail::require_positive_bound("KinematicRobot::min_rate", min_rate);
  }
};

/// @brief A dynamic robot: m, I, force and torque bounds, the speeds it should keep to, and the
/// control period. Defaults: Table 1's m and I, |F|, |N| ≤ 20.
template <typename Scalar>
struct DynamicRobot {
  DynamicModelParams<Scalar> model;      ///< m [kg], I [kg m²]
  Scalar max_force = Scalar(20);         ///< |F| bound [N], > 0
  Scalar max_torque = Scalar(20);        ///< |N| bound [N m], > 0
  Scalar max_speed = Scalar(1);          ///< |v| to keep to [m/s], > 0
  Scalar max_turn_rate = Scalar(2);      ///< |ω| to keep to [rad/s], > 0
  Scalar control_period = Scalar(0.01);  ///< T [s], > 0
  Scalar position_noise = Scalar(0);   ///< σ of the measured x and y [m], ≥ 0: KinematicRobot's
  Scalar min_rate = Scalar(kMinRate);  ///< the reference's k1 at least [1/s], > 0: KinematicRobot's

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    model.validate();
    detail::require_positive("DynamicRobot::max_force", max_force);
    detail::require_positive("DynamicRobot::max_torque", max_torque);
    detail::require_positive("DynamicRobot::max_speed", max_speed);
    detail::require_positive("DynamicRobot::max_turn_rate", max_turn_rate);
    detail::require_positive("DynamicRobot::control_period", control_period);
    detail::require_non_negative("DynamicRobot::position_noise", position_noise);
    detail::require_positive_bound("DynamicRobot::min_rate", min_rate);
  }
};

/// @brief The range of robots tune_practical() supports, where the practical mode's targets were
/// measured (docs/comparison-grid.md): |v| 0.15–3 m/s, |ω| 0.3–6 rad/s, F/m and N/I 0.2–10 (m/s²,
/// rad/s²), control periods 1–100 ms, position noise σ up to 5 cm. Outside it the tuner throws
/// InvalidParameter.
struct TunerRange {
  static constexpr double kMinSpeed = 0.15;          ///< smallest |v| bound [m/s]
  static constexpr double kMaxSpeed = 3;             ///< largest |v| bound [m/s]
  static constexpr double kMinTurnRate = 0.3;        ///< smallest |ω| bound [rad/s]
  static constexpr double kMaxTurnRate = 6;          ///< largest |ω| bound [rad/s]
  static constexpr double kMinAcceleration = 0.2;    ///< smallest F/m [m/s²] and N/I [rad/s²]
  static constexpr double kMaxAcceleration = 10;     ///< largest F/m [m/s²] and N/I [rad/s²]
  static constexpr double kMinPeriod = 0.001;        ///< shortest control period T [s]
  static constexpr double kMaxPeriod = 0.1;          ///< longest control period T [s]
  static constexpr double kMaxPositionNoise = 0.05;  ///< largest σ of measured x, y [m]
};

namespace detail {

template <typename Scalar>
void require_tunable_speeds(const char* speed_field, const Scalar& speed, const char* turn_field,
                            const Scalar& turn, const char* period_field, const Scalar& period) {
  require_within(speed_field, speed, Scalar(TunerRange::kMinSpeed), Scalar(TunerRange::kMaxSpeed),
                 "is outside the tuner's range 0.15..3 m/s");
  require_within(turn_field, turn, Scalar(TunerRange::kMinTurnRate),
                 Scalar(TunerRange::kMaxTurnRate), "is outside the tuner's range 0.3..6 rad/s");
  require_within(period_field, period, Scalar(TunerRange::kMinPeriod),
                 Scalar(TunerRange::kMaxPeriod), "is outside the tuner's range 0.001..0.1 s");
}

template <typename Scalar>
void require_tunable_noise(const char* field, const Scalar& noise) {
  require_within(field, noise, Scalar(0), Scalar(TunerRange::kMaxPositionNoise),
                 "is outside the tuner's range 0..0.05 m");
}

}  // namespace detail

/// @brief The sampling bound on the gains: k T ≤ kMaxGainPeriod for every rate k of the loop
/// (k2 of law (6), the escape rate, the tracking bandwidths), so one period changes the state
/// by at most half its error, with a one-period delay as well.
inline constexpr double kMaxGainPeriod = 0.5;

/// @brief The smallest noise floor r_f with which law (6)'s floored term keeps the sampled loop
/// mean-square stable about the goal, with margin, under position noise @p sigma [m] at period
/// @p period [s]: √(2 k2 σ3 √(T / (2 k1))), σ3 = 2 σ (section 10, "Noise and the period").
/// @param gains k1 and k2 of the floored law (6)
/// @param sigma σ of the measured x and y [m]
/// @param period the control period T [s]
template <typename Scalar>
Scalar noise_floor_for(const FlooredInvariantGains<Scalar>& gains, const Scalar& sigma,
                       const Scalar& period) {
  using std::sqrt;
  const Scalar sigma3 = Scalar(2) * sigma;
  return sqrt(Scalar(2) * gains.k2 * sigma3 * sqrt(period / (Scalar(2) * gains.k1)));
}

/// @brief The practical kinematic controller's parameters for @p robot.
///
/// k1 = min(max(ω_max, v_max / 1 m, min_rate), kMaxGainPeriod / (3 T)): a heading error of 1 rad
/// asks for the full turn rate and a position error of 1 m for the full speed; k2 = 3 k1 (> 2 k1:
/// bounded turning, > k1: Prop. 3.2's invariance); escape rate k2; η̄ = 4, η_e = 2, h = 2 (η̄ trades
/// the escape's detour against the time law (6) needs to bring |η| down; section 10, "Tuning");
/// noise floor r_f = max(0.1, √(2 k2 σ3 √(T / (2 k1)))) with σ3 = 2 σ the noise in x3 (section 10,
/// "Noise and the period": the loop about the goal is then mean-square stable with margin),
/// floor push η_f = 1; turning first with L = v_max / ω_max; driving first with δ = 0.25 rad and
/// η_l = η_e = 2 (section 10, "Driving first"); the bounds are the robot's.
/// @throws InvalidParameter naming the first invalid field of @p robot, or the first outside
/// TunerRange.
template <typename Scalar>
PracticalKinematicParams<Scalar> tune_practical(const KinematicRobot<Scalar>& robot) {
  using std::max;
  using std::min;
  robot.validate();
  detail::require_tunable_speeds("KinematicRobot::max_speed", robot.max_speed,
                                 "KinematicRobot::max_turn_rate", robot.max_turn_rate,
                                 "KinematicRobot::control_period", robot.control_period);
  detail::require_tunable_noise("KinematicRobot::position_noise", robot.position_noise);
  PracticalKinematicParams<Scalar> p;  // η̄, η_e, h, a_max and r_f: the defaults
  // A heading error of 1 rad asks for at least the full turn rate and a position error of 1 m
  // for at least the full speed (x1 is in rad, x2 in m): neither bound is left idle. At least
  // min_rate: below it the unsaturated tail to the goal (ln(100) / k1 from 1 m to 1 cm) is what
  // a slow robot's time is made of.
  const Scalar k1 = min(max(max(robot.max_turn_rate, robot.max_speed / Scalar(1)), robot.min_rate),
                        Scalar(kMaxGainPeriod) / (Scalar(3) * robot.control_period));
  p.invariant.k1 = k1;
  p.invariant.k2 = Scalar(3) * k1;
  p.invariant.noise_floor =
      max(p.invariant.noise_floor,
          noise_floor_for(p.invariant, robot.position_noise, robot.control_period));
  p.singularity.rate = Scalar(3) * k1;
  p.singularity.turn_length = robot.max_speed / robot.max_turn_rate;
  p.max_speed = robot.max_speed;
  p.max_turn_rate = robot.max_turn_rate;
  p.validate();
  return p;
}

/// @brief The practical dynamic controller's parameters for @p robot.
///
/// The reference is tune_practical() of the kinematic robot with the same period and the speeds
/// min(ω_max, √(π N_max/I)) and min(v_max, √(π F_max/m)) (what a rest-to-rest turn of π rad and a
/// run of π m reach), its bounds the robot's speeds;
/// the tracking bandwidths are b = min(5 k1, kMaxGainPeriod / T), five times the reference's
/// slowest rate; braking at half of |F|/m and |N|/I; the model and bounds are the robot's.
/// @throws InvalidParameter naming the first invalid field of @p robot, or the first outside
/// TunerRange (F/m and N/I are reported as DynamicRobot::max_force and max_torque).
template <typename Scalar>
PracticalDynamicParams<Scalar> tune_practical(const DynamicRobot<Scalar>& robot) {
  using std::min;
  using std::sqrt;
  robot.validate();
  detail::require_tunable_speeds("DynamicRobot::max_speed", robot.max_speed,
                                 "DynamicRobot::max_turn_rate", robot.max_turn_rate,
                                 "DynamicRobot::control_period", robot.control_period);
  detail::require_tunable_noise("DynamicRobot::position_noise", robot.position_noise);
  const auto lo = Scalar(TunerRange::kMinAcceleration), hi = Scalar(TunerRange::kMaxAcceleration);
  if (!(robot.max_force >= lo * robot.model.mass && robot.max_force <= hi * robot.model.mass)) {
    detail::reject("DynamicRobot::max_force", detail::format_value(robot.max_force).c_str(),
                   detail::Text("gives F/m outside the tuner's range 0.2..10 m/s^2 (m = ")
                       .value(robot.model.mass)
                       .append(")")
                       .c_str());
  }
  if (!(robot.max_torque >= lo * robot.model.inertia &&
        robot.max_torque <= hi * robot.model.inertia)) {
    detail::reject("DynamicRobot::max_torque", detail::format_value(robot.max_torque).c_str(),
                   detail::Text("gives N/I outside the tuner's range 0.2..10 rad/s^2 (I = ")
                       .value(robot.model.inertia)
                       .append(")")
                       .c_str());
  }
  PracticalDynamicParams<Scalar> p;  // β: the default
  // The reference's gains for the speeds the robot reaches at its accelerations in a
  // rest-to-rest turn of π rad and run of π m, √(π N/I) and √(π F/m), where those are below the
  // speeds it keeps to: a reference tuned to a turn rate the torque cannot reach in a manoeuvre
  // is tracked with a lag that oscillates about the goal (section 10, "Tuning").
  KinematicRobot<Scalar> reachable;
  reachable.control_period = robot.control_period;
  reachable.position_noise = robot.position_noise;
  reachable.min_rate = robot.min_rate;
  reachable.max_turn_rate =
      min(robot.max_turn_rate, sqrt(Scalar(EIGEN_PI) * robot.max_torque / robot.model.inertia));
  reachable.max_speed =
      min(robot.max_speed, sqrt(Scalar(EIGEN_PI) * robot.max_force / robot.model.mass));
  p.kinematic = tune_practical(reachable);
  p.kinematic.max_speed = robot.max_speed;  // the bounds stay the robot's
  p.kinematic.max_turn_rate = robot.max_turn_rate;
  p.model = robot.model;
  const Scalar bandwidth =
      min(Scalar(5) * p.kinematic.invariant.k1, Scalar(kMaxGainPeriod) / robot.control_period);
  p.speed_bandwidth = bandwidth;
  p.turn_bandwidth = bandwidth;
  p.max_force = robot.max_force;
  p.max_torque = robot.max_torque;
  p.validate();
  return p;
}

/// @brief The ControlLoop parameters the practical mode is run with: stop at the goal (braking
/// on a dynamic robot) once the latest measurement and the mean of the last 3 are within 1 cm and
/// 1°, and, on a dynamic robot, |v| ≤ 0.03 m/s and |ω| ≤ 0.03 rad/s.
///
/// The speed bounds are what measurement noise leaves: noise in the pose is noise in the
/// reference, and 0.01 m/s is below what 1 cm / 1° noise makes the tracked speed jitter by at
/// 20 Hz, so the stop would wait for luck while the robot wanders. Braking from 0.03 m/s at half
/// the smallest F/m the tuner accepts (0.2 m/s²) takes 4.5 mm (from 0.03 rad/s: 0.26°).
template <typename Scalar>
ControlLoopParams<Scalar> practical_loop_params() {
  ControlLoopParams<Scalar> p;
  p.stop_at_goal = true;
  p.settle_updates = 3;
  p.tolerance.speed = Scalar(0.03);
  p.tolerance.turn_rate = Scalar(0.03);
  return p;
}

UNICYCLE_CONTROL_SCALAR_ALIASES(KinematicRobot);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicRobot);

}  // namespace unicycle_control
