/// @file
/// @brief A controller for a robot's control loop: called once per period with the measured
/// state, it returns the command to hold until the next call (zero-order hold).
///
/// It drives the robot to a goal pose (goal_frame.hpp), keeps the active law, the switch count
/// and recent switch times (the previous law is what the controller's hysteresis needs), and
/// tells when the goal is reached. update() never allocates and never throws; a non-finite
/// measurement gives a zero command and LoopStatus::kInvalidMeasurement, never a NaN command.
/// The goal may be re-estimated during a run (update_goal(): a dock's pose from perception)
/// without restarting the manoeuvre.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "unicycle_control/control_output.hpp"
#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/goal_latch.hpp"
#include "unicycle_control/heading_unwrapper.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/record.hpp"
#include "unicycle_control/safety_guard.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switch_log.hpp"

namespace unicycle_control {

namespace detail {

// The disturbance estimate a ControlLoop keeps: the controller's Disturbance where it has one
// (PracticalDynamicController), else nothing.
template <typename Controller, typename = void>
struct LoopDisturbance {
  static constexpr bool kHas = false;
  struct type {};
};
template <typename Controller>
struct LoopDisturbance<Controller, std::void_t<typename Controller::Disturbance>> {
  static constexpr bool kHas = true;
  using type = typename Controller::Disturbance;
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
  /// The goal counts as reached at the first update where the latest measurement and the mean of
  /// the last settle_updates ones are within tolerance (GoalLatch), 1..kMaxSettleUpdates, each
  /// taken where the controller's stop() would bring the robot to rest (stopping_state(): the
  /// measurement itself but for the practical dynamic controller, which brakes). 1
  /// (default): the latest alone. More keeps measurement noise from latching stop_at_goal while
  /// the true pose is still outside the tolerance (noise σ is σ / √N in the mean).
  int settle_updates = 1;
  /// Off (default) or the bounds of the safety guard; once tripped, the loop commands the
  /// controller's stop() until reset() or set_goal().
  std::optional<SafetyGuard<Scalar>> safety;
  /// A goal update (update_goal()) that moves the goal's position by more than this [m], > 0,
  /// restarts the manoeuvre as set_goal() does and is reported as GoalUpdate::kRestarted;
  /// +∞ (default): never.
  Scalar goal_jump_distance = std::numeric_limits<Scalar>::infinity();
  /// The same for the goal's heading, the change wrapped into (−π, π] [rad], > 0; +∞ (default):
  /// never.
  Scalar goal_jump_heading = std::numeric_limits<Scalar>::infinity();

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    tolerance.validate();
    GoalLatch<Pose<Scalar>>::validate_settle_updates(settle_updates);
    if (safety) safety->validate();
    detail::require_positive_bound("ControlLoopParams::goal_jump_distance", goal_jump_distance);
    detail::require_positive_bound("ControlLoopParams::goal_jump_heading", goal_jump_heading);
  }
};

/// @brief What ControlLoop::update_goal() did with a new estimate of the goal.
enum class GoalUpdate {
  kUpdated,    ///< taken, within the jump bounds: the manoeuvre goes on
  kRestarted,  ///< taken, beyond a jump bound: the loop was reset as by set_goal()
  kStale,      ///< stamped before the last estimate taken: ignored
  kRejected,   ///< not finite (goal or stamp): ignored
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
  using State = typename Controller::State;  ///< the controller's: a pose or the dynamic state
  using Input = typename Controller::Input;  ///< the controller's: (v, ω) or (F, N)
  using Scalar = typename State::Scalar;     ///< float or double
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = typename Controller::Limits;
  /// @brief The disturbance estimate the loop keeps: the controller's Disturbance for
  /// PracticalDynamicController, an empty type for the others.
  using Disturbance = typename detail::LoopDisturbance<Controller>::type;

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
      : controller_(controller),
        params_(detail::validated(params)),
        limits_(limits),
        latch_(params_.tolerance, params_.settle_updates),
        safety_(params_.safety) {
    if (limits_) limits_->validate();
  }

  /// @brief Sets a new goal (x_g, y_g, θ_g) and resets the loop (and forgets the last goal
  /// update's stamp).
  /// @return false, leaving the goal unchanged, if @p goal is not finite.
  bool set_goal(const Pose<Scalar>& goal) noexcept {
    if (!all_finite(goal)) return false;
    goal_ = GoalFrame<Scalar>(goal);
    reset();
    has_goal_stamp_ = false;
    return true;
  }

  /// @brief Takes a new estimate of the goal during a run (a dock's pose from perception)
  /// without restarting the manoeuvre, unless it moved by more than the jump bounds
  /// (ControlLoopParams::goal_jump_distance, goal_jump_heading).
  ///
  /// Recomputed: the goal's frame, so the next update() sees the state relative to @p goal.
  /// Kept: the active law (the hysteresis), the switch count and log, the goal-reached and
  /// safety latches, and the heading representation: the continuous heading relative to the
  /// goal moves by the goal heading's change wrapped into (−π, π], never by 2π. An estimate
  /// equal to the current goal changes nothing. The goal latch's settle window and the safety
  /// guard's start keep what they saw relative to the earlier estimates.
  GoalUpdate update_goal(const Pose<Scalar>& goal) noexcept {
    if (!all_finite(goal)) return GoalUpdate::kRejected;
    const Scalar turned =
        wrap_angle(Scalar(goal[state_index::kTheta] - goal_.goal()[state_index::kTheta]));
    if (is_jump(goal)) {
      goal_ = GoalFrame<Scalar>(goal);
      reset();
      return GoalUpdate::kRestarted;
    }
    goal_ = GoalFrame<Scalar>(goal);
    heading_.shift(-turned);  // before the first update: overwritten by its start()
    return GoalUpdate::kUpdated;
  }

  /// @brief Whether update_goal(@p goal) would restart the manoeuvre: @p goal's position more
  /// than goal_jump_distance from the goal's, or its heading more than goal_jump_heading (the
  /// change wrapped into (−π, π]).
  bool is_jump(const Pose<Scalar>& goal) const noexcept {
    using std::abs;
    using std::hypot;
    const Pose<Scalar>& now = goal_.goal();
    const Scalar moved = hypot(Scalar(goal[state_index::kX] - now[state_index::kX]),
                               Scalar(goal[state_index::kY] - now[state_index::kY]));
    const Scalar turned = wrap_angle(Scalar(goal[state_index::kTheta] - now[state_index::kTheta]));
    return moved > params_.goal_jump_distance || abs(turned) > params_.goal_jump_heading;
  }

  /// @brief update_goal() for an estimate made at time @p stamp [s] (its measurement's time,
  /// not its arrival's): one older than the last stamped estimate taken is ignored, so
  /// estimates that arrive out of order never move the goal back.
  GoalUpdate update_goal(const Pose<Scalar>& goal, const Scalar& stamp) noexcept {
    if (!detail::is_finite(stamp) || !all_finite(goal)) return GoalUpdate::kRejected;
    if (has_goal_stamp_ && stamp < goal_stamp_) return GoalUpdate::kStale;
    const GoalUpdate result = update_goal(goal);
    goal_stamp_ = stamp;
    has_goal_stamp_ = true;
    return result;
  }

  /// @brief Forgets the active law, switches, heading history, goal-reached and safety latches
  /// and the command.
  void reset() noexcept {
    started_ = false;
    has_law_ = false;
    latch_.reset();
    safety_.reset();
    law_ = Law::kSingularity;
    status_ = LoopStatus::kRunning;
    command_.setZero();
    log_.clear();
    brake_.reset();
    disturbance_ = Disturbance{};
  }

  /// @brief One control period: the command for the measured state at time @p t [s].
  ///
  /// The pipeline: the state relative to the goal with its heading followed continuously
  /// (HeadingUnwrapper); the safety guard (SafetyMonitor, then SafetyBrake on the controller's
  /// stop()); the goal latch (GoalLatch, then stop() if stop_at_goal); else the controller, with
  /// the law it chose last time for its hysteresis, and the limits.
  Output update(const Scalar& t, const State& measured) noexcept {
    if (!detail::is_finite(t) || !all_finite(measured)) {
      command_.setZero();
      return finish(LoopStatus::kInvalidMeasurement);
    }
    State relative = goal_.relative(measured);  // goal heading's sin/cos computed at set_goal
    const Scalar theta = measured[state_index::kTheta];
    const Scalar x = relative[state_index::kX], y = relative[state_index::kY];
    bool tripped = false;
    if (started_) {
      relative[state_index::kTheta] = heading_.update(theta);
      tripped = safety_.check(x, y, heading_.heading());
    } else {
      // θ wrapped by to_goal_frame, or + 2πk where the controller starts better there
      relative[state_index::kTheta] = heading_.start(controller_.start_heading(relative), theta);
      tripped = safety_.start(x, y, heading_.heading());
      started_ = true;
    }
    if (tripped) {
      command_ = brake_.apply(relative, controller_.stop(relative));
      return finish(LoopStatus::kSafetyStop);
    }
    // Judged where stop() would leave the robot, and where it is: a braking robot latched at
    // the edge of the tolerance would otherwise come to rest outside it. Braking ends between
    // the two (straight, no further than stopping_state(): friction or a stronger brake than the
    // model's stop it shorter), and the tolerance is convex, so the rest is within it too.
    if (latch_.update(stopping_state(relative), params_.tolerance.contains(relative)) &&
        params_.stop_at_goal) {
      command_ = controller_.stop(relative);
      return finish(LoopStatus::kGoalReached);
    }
    const ControlOutput<Input> out = compute(t, relative);
    if (has_law_ && out.law != law_) log_.record(t);
    has_law_ = true;
    law_ = out.law;
    command_ = limits_ ? limit(out.input, *limits_) : out.input;
    remember_command();
    return finish(latch_.within() ? LoopStatus::kGoalReached : LoopStatus::kRunning);
  }

  /// @brief The command of the last update(), zero before the first.
  const Input& command() const noexcept { return command_; }
  /// @brief The active law (kSingularity before the first update).
  Law law() const noexcept { return law_; }
  /// @brief The status of the last update().
  LoopStatus status() const noexcept { return status_; }
  /// @brief Whether the goal latch has latched since the last reset (GoalLatch).
  bool goal_reached() const noexcept { return latch_.latched(); }
  /// @brief Whether the safety guard has stopped the run since the last reset.
  bool safety_stopped() const noexcept { return safety_.tripped(); }
  /// @brief Law switches since the last reset (the first law chosen is not a switch).
  long switch_count() const noexcept { return log_.count(); }
  /// @brief Times of the most recent switches.
  const SwitchLog<Scalar>& switch_log() const noexcept { return log_; }
  /// @brief The disturbance estimate of a controller with an observer
  /// (PracticalDynamicParams::disturbance_bandwidth > 0): d̂ is zero until the second update
  /// and after reset(), kept across goal updates, frozen while the loop stops at the goal or
  /// for safety. It moves at updates later than the last it took: a second measurement at the
  /// same time is not taken (the speed it keeps is the first's). Without the observer (b_d = 0)
  /// it stays unprimed, d̂ zero, and only its command follows the loop's.
  const Disturbance& disturbance() const noexcept { return disturbance_; }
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

  // The controller's command, with the law it chose last time for its hysteresis; with a
  // disturbance observer, the estimate updated by this measurement and fed forward.
  ControlOutput<Input> compute(const Scalar& t, const State& relative) noexcept {
    if constexpr (detail::LoopDisturbance<Controller>::kHas) {
      if (controller_.params().disturbance_bandwidth > Scalar(0)) {
        const auto reference =
            has_law_ ? controller_.reference(relative, law_) : controller_.reference(relative);
        if (!disturbance_.primed || t > disturbance_time_) {
          disturbance_ = controller_.observe(disturbance_, relative, Scalar(t - disturbance_time_));
          disturbance_time_ = t;
        }
        return {controller_.track(relative, reference.input, disturbance_.wrench), reference.law};
      }
    }
    return has_law_ ? controller_.compute(relative, law_) : controller_.compute(relative);
  }

  // The observer measures the disturbance from the command held until the next update.
  void remember_command() noexcept {
    if constexpr (detail::LoopDisturbance<Controller>::kHas) disturbance_.command = command_;
  }

  // Where the goal latch judges the robot: the controller's stopping_state(), braking against
  // the friction the disturbance estimate holds where the controller has one.
  State stopping_state(const State& relative) const noexcept {
    if constexpr (detail::LoopDisturbance<Controller>::kHas) {
      return controller_.stopping_state(relative, disturbance_.wrench);
    } else {
      return controller_.stopping_state(relative);
    }
  }

  Output finish(LoopStatus status) noexcept {
    status_ = status;
    return {command_, law_, status_};
  }

  Controller controller_;
  ControlLoopParams<Scalar> params_;
  std::optional<Limits> limits_;
  GoalFrame<Scalar> goal_;
  GoalLatch<State> latch_;
  SafetyMonitor<Scalar> safety_;
  SafetyBrake<Scalar> brake_;  // the safety stop's brake, checked against the response
  HeadingUnwrapper<Scalar> heading_;
  bool started_ = false;         // the heading and the safety monitor have their start
  bool has_law_ = false;         // the controller has chosen a law (its hysteresis needs it)
  bool has_goal_stamp_ = false;  // a stamped goal update was taken since set_goal()
  Scalar goal_stamp_ = Scalar(0);
  Law law_ = Law::kSingularity;
  LoopStatus status_ = LoopStatus::kRunning;
  Input command_ = Input::Zero();
  SwitchLog<Scalar> log_;
  Disturbance disturbance_{};
  Scalar disturbance_time_ = Scalar(0);  // the last update the observer took
};

UNICYCLE_CONTROL_SCALAR_ALIASES(ControlLoopParams);

}  // namespace unicycle_control
