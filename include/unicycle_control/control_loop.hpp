/// @file
/// @brief A controller for a robot's control loop: called once per period with the measured
/// state, it returns the command to hold until the next call (zero-order hold).
///
/// It drives the robot to a goal pose (goal_frame.hpp), keeps the active law, the switch count
/// and recent switch times (the previous law is what the controller's hysteresis needs), and
/// tells when the goal is reached. update() never allocates and never throws; a non-finite
/// measurement gives a zero command and LoopStatus::kInvalidMeasurement, never a NaN command.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/record.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switch_log.hpp"

namespace unicycle_control {

/// @brief When the goal counts as reached: all bounds hold at once (each inclusive, ≤).
template <typename Scalar>
struct GoalTolerance {
  Scalar position = Scalar(0.01);           ///< distance to the goal [m], > 0
  Scalar heading = Scalar(EIGEN_PI / 180);  ///< |θ − θg| wrapped [rad], > 0 (1°)
  Scalar speed = Scalar(0.01);              ///< |v| [m/s], > 0 (dynamic state only)
  Scalar turn_rate = Scalar(0.01);          ///< |ω| [rad/s], > 0 (dynamic state only)

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("GoalTolerance::position", position);
    detail::require_positive("GoalTolerance::heading", heading);
    detail::require_positive("GoalTolerance::speed", speed);
    detail::require_positive("GoalTolerance::turn_rate", turn_rate);
  }

  /// @brief Whether a pose seen from the goal's frame (GoalFrame::relative) is within the
  /// position and heading bounds; θ is wrapped first.
  bool contains(const Pose<Scalar>& relative) const noexcept {
    using std::abs;
    const Scalar x = relative[state_index::kX];
    const Scalar y = relative[state_index::kY];
    return x * x + y * y <= position * position &&
           abs(wrap_angle(relative[state_index::kTheta])) <= heading;
  }

  /// @brief As contains(pose), and |v| ≤ speed, |ω| ≤ turn_rate.
  bool contains(const DynamicState<Scalar>& relative) const noexcept {
    using std::abs;
    return contains(Pose<Scalar>(relative.template head<3>())) &&
           abs(relative[state_index::kV]) <= speed &&
           abs(relative[state_index::kOmega]) <= turn_rate;
  }
};

/// @brief Bounds on a run beyond which ControlLoop stops the robot and reports
/// LoopStatus::kSafetyStop, whatever the controller: a wrong model, a reversed actuator or a
/// controller driven outside what it was tuned for then ends in a stop, not a drive to infinity.
/// On a robot with (v, ω) in its state the stop brakes with the controller's stop() and checks
/// each channel's response: a channel whose speed grows while braked is released (it pushes the
/// wrong way) or its braking halved (it overshot), so after the trip no channel adds energy for
/// more than one control period: the robot ends at rest or coasting.
template <typename Scalar>
struct SafetyGuard {
  /// Distance to the goal, over max(distance at the start, 1 m) [-], > 0.
  Scalar max_distance_ratio = Scalar(3);
  /// |θ − θ at the start| [rad], > 0, counted continuously (turns add up): 2 turns.
  Scalar max_heading_change = Scalar(4 * EIGEN_PI);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("SafetyGuard::max_distance_ratio", max_distance_ratio);
    detail::require_positive("SafetyGuard::max_heading_change", max_heading_change);
  }
};

namespace detail {

// The safety stop's brake on a robot whose state has (v, ω): the controller's stop() command,
// each channel scaled by a gain that the measured response sets. A channel whose |v| (or |ω|)
// grew since the last braking update while braked is wrong: if the speed kept its sign the
// channel pushes the wrong way (reversed wiring, a sign error) and is released (gain 0, the robot
// coasts on it); if the sign flipped the brake overshot (a model or gain too large) and its gain
// is halved. So after a trip no channel adds energy for more than one control period.
template <typename Scalar>
class SafetyBrake {
 public:
  void reset() noexcept {
    gain_.setOnes();
    braking_ = false;
  }

  template <typename State, typename Input>
  Input apply(const State& measured, Input command) noexcept {
    if constexpr (State::RowsAtCompileTime == 5) {
      using std::abs;
      const Eigen::Matrix<Scalar, 2, 1> speed(measured[state_index::kV],
                                              measured[state_index::kOmega]);
      for (int i = 0; i < 2; ++i) {
        if (braking_ && last_command_[i] != Scalar(0) && abs(speed[i]) > abs(last_speed_[i])) {
          const bool same_sign = (speed[i] > Scalar(0)) == (last_speed_[i] > Scalar(0));
          gain_[i] = same_sign ? Scalar(0) : gain_[i] / Scalar(2);
        }
        command[i] *= gain_[i];
        last_command_[i] = command[i];
      }
      last_speed_ = speed;
      braking_ = true;
    }
    return command;
  }

 private:
  Eigen::Matrix<Scalar, 2, 1> gain_ = Eigen::Matrix<Scalar, 2, 1>::Ones();
  Eigen::Matrix<Scalar, 2, 1> last_speed_ = Eigen::Matrix<Scalar, 2, 1>::Zero();
  Eigen::Matrix<Scalar, 2, 1> last_command_ = Eigen::Matrix<Scalar, 2, 1>::Zero();
  bool braking_ = false;
};

}  // namespace detail

/// @brief Behaviour of a ControlLoop beyond the controller's own parameters (the η switch's
/// hysteresis is the controller's: `eta_hysteresis` in its Params).
template <typename Scalar>
struct ControlLoopParams {
  GoalTolerance<Scalar> tolerance;  ///< when the goal counts as reached
  /// Once the goal is reached, command the controller's stop() until reset() or set_goal(): zero
  /// for the paper's controllers, braking for the practical dynamic one. Off by default: the
  /// paper's law's command is already small there, and a zero wrench lets a dynamic robot coast
  /// (the model has no friction).
  bool stop_at_goal = false;
  /// Consecutive updates within tolerance before the goal counts as reached, ≥ 1. 1 (default):
  /// the first. More keeps measurement noise from latching stop_at_goal while the true pose is
  /// still outside the tolerance.
  int settle_updates = 1;
  /// Off (default) or the bounds of the safety guard; once tripped, the loop commands the
  /// controller's stop() until reset() or set_goal().
  std::optional<SafetyGuard<Scalar>> safety;

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    tolerance.validate();
    if (settle_updates < 1) {
      throw InvalidParameter("ControlLoopParams::settle_updates",
                             detail::format_value(settle_updates), "must be >= 1");
    }
    if (safety) safety->validate();
  }
};

/// @brief A switched controller (KinematicController, DynamicController or
/// TrackedKinematicController) run as a sampled-data control loop towards a goal pose.
///
/// Heading: the robot's heading relative to the goal is wrapped into (−π, π] when the loop
/// starts (first update after construction, reset() or set_goal()) and then followed
/// continuously, each measured change wrapped into (−π, π], so x1 = θ never jumps by 2π when
/// the robot crosses ±π, and θ and θ + 2πk measurements give the same command.
template <typename Controller>
class ControlLoop {
 public:
  /// @brief The state type.
  using State = typename Controller::State;
  /// @brief The input (command) type.
  using Input = typename Controller::Input;
  /// @brief The scalar type (float, double or a custom one).
  using Scalar = typename State::Scalar;
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = typename Controller::Limits;

  /// @brief The result of one update().
  struct Output {
    Input command;      ///< hold until the next update()
    Law law;            ///< the active law
    LoopStatus status;  ///< what this update did
  };

  /// @param controller the controller's parameters (gains, η̄, model)
  /// @param params tolerances, stopping
  /// @param limits optional bounds applied to every command
  /// @throws InvalidParameter if any parameter is invalid.
  explicit ControlLoop(const typename Controller::Params& controller = {},
                       const ControlLoopParams<Scalar>& params = {},
                       const std::optional<Limits>& limits = std::nullopt)
      : controller_(controller), params_(detail::validated(params)), limits_(limits) {
    if (limits_) limits_->validate();
  }

  /// @brief Sets a new goal (x_g, y_g, θ_g) and resets the loop.
  /// @return false, leaving the goal unchanged, if @p goal is not finite.
  bool set_goal(const Pose<Scalar>& goal) noexcept {
    if (!all_finite(goal)) return false;
    goal_ = GoalFrame<Scalar>(goal);
    reset();
    return true;
  }

  /// @brief Forgets the active law, switches, heading history, goal-reached and safety latches
  /// and the command.
  void reset() noexcept {
    started_ = false;
    reached_ = false;
    tripped_ = false;
    within_count_ = 0;
    law_ = Law::kSingularity;
    status_ = LoopStatus::kRunning;
    command_.setZero();
    log_.clear();
    brake_.reset();
  }

  /// @brief One control period: the command for the measured state at time @p t [s].
  Output update(const Scalar& t, const State& measured) noexcept {
    if (!detail::is_finite(t) || !all_finite(measured)) {
      command_.setZero();
      status_ = LoopStatus::kInvalidMeasurement;
      return {command_, law_, status_};
    }
    State relative = goal_.relative(measured);  // goal heading's sin/cos computed at set_goal
    const Scalar theta = measured[state_index::kTheta];
    if (!started_) {
      heading_ = controller_.start_heading(relative);  // θ wrapped by to_goal_frame, or + 2πk
    } else {
      heading_ += wrap_angle(Scalar(theta - last_theta_));
    }
    last_theta_ = theta;
    relative[state_index::kTheta] = heading_;
    if (!started_) {
      using std::hypot;
      using std::max;
      start_heading_ = heading_;
      start_scale_ =
          max(Scalar(1), Scalar(hypot(relative[state_index::kX], relative[state_index::kY])));
    }
    if (params_.safety && !tripped_) {
      using std::abs;
      using std::hypot;
      const Scalar distance = hypot(relative[state_index::kX], relative[state_index::kY]);
      tripped_ = !(distance <= params_.safety->max_distance_ratio * start_scale_) ||
                 !(abs(heading_ - start_heading_) <= params_.safety->max_heading_change);
    }
    if (tripped_) {
      started_ = true;
      command_ = brake_.apply(relative, controller_.stop(relative));
      status_ = LoopStatus::kSafetyStop;
      return {command_, law_, status_};
    }

    const bool within = params_.tolerance.contains(relative);
    within_count_ = within ? std::min(within_count_ + 1, params_.settle_updates) : 0;
    reached_ = reached_ || within_count_ >= params_.settle_updates;
    if (reached_ && params_.stop_at_goal) {
      started_ = true;
      command_ = controller_.stop(relative);
      status_ = LoopStatus::kGoalReached;
      return {command_, law_, status_};
    }

    const ControlOutput<Input> out =
        started_ ? controller_.compute(relative, law_) : controller_.compute(relative);
    if (started_ && out.law != law_) log_.record(t);
    started_ = true;
    law_ = out.law;
    command_ = limits_ ? limit(out.input, *limits_) : out.input;
    status_ = within ? LoopStatus::kGoalReached : LoopStatus::kRunning;
    return {command_, law_, status_};
  }

  /// @brief The command of the last update(), zero before the first.
  const Input& command() const noexcept { return command_; }
  /// @brief The active law (kSingularity before the first update).
  Law law() const noexcept { return law_; }
  /// @brief The status of the last update().
  LoopStatus status() const noexcept { return status_; }
  /// @brief Whether the goal has been within tolerance at some update since the last reset.
  bool goal_reached() const noexcept { return reached_; }
  /// @brief Whether the safety guard has stopped the run since the last reset.
  bool safety_stopped() const noexcept { return tripped_; }
  /// @brief Law switches since the last reset (the first law chosen is not a switch).
  long switch_count() const noexcept { return log_.count(); }
  /// @brief Times of the most recent switches.
  const SwitchLog<Scalar>& switch_log() const noexcept { return log_; }
  /// @brief The goal pose.
  const Pose<Scalar>& goal() const noexcept { return goal_.goal(); }
  /// @brief The controller.
  const Controller& controller() const noexcept { return controller_; }
  /// @brief The parameters, as validated by the constructor.
  const ControlLoopParams<Scalar>& params() const noexcept { return params_; }

 private:
  template <typename Vector>
  static bool all_finite(const Vector& v) noexcept {
    for (int i = 0; i < v.size(); ++i) {
      if (!detail::is_finite(v[i])) return false;
    }
    return true;
  }

  Controller controller_;
  ControlLoopParams<Scalar> params_;
  std::optional<Limits> limits_;
  GoalFrame<Scalar> goal_;
  bool started_ = false;
  bool reached_ = false;
  bool tripped_ = false;  // the safety guard stopped the run
  int within_count_ = 0;  // consecutive updates within tolerance, up to settle_updates
  Law law_ = Law::kSingularity;
  LoopStatus status_ = LoopStatus::kRunning;
  Input command_ = Input::Zero();
  Scalar heading_ = Scalar(0);
  Scalar last_theta_ = Scalar(0);
  Scalar start_heading_ = Scalar(0);  // for the safety guard
  Scalar start_scale_ = Scalar(1);    // max(start distance, 1 m)
  SwitchLog<Scalar> log_;
  detail::SafetyBrake<Scalar> brake_;  // the safety stop's brake, checked against the response
};

UNICYCLE_CONTROL_SCALAR_ALIASES(GoalTolerance);
UNICYCLE_CONTROL_SCALAR_ALIASES(SafetyGuard);
UNICYCLE_CONTROL_SCALAR_ALIASES(ControlLoopParams);

}  // namespace unicycle_control
