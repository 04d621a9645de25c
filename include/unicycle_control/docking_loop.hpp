/// @file
/// @brief Docking: a control loop whose goal is a dock's pose as perception reports it (noisy,
/// late, better as the robot gets closer), arriving forwards or backwards.
///
/// The dock's pose is the robot's pose when docked forwards: its heading points into the dock.
/// Backwards, the robot arrives with its rear first, its heading the dock's plus π. Each
/// measurement of the dock goes into a StaticPoseFilter (the dock does not move; a measurement
/// from closer counts for more) and its estimate into ControlLoop::update_goal(), so noise moves
/// the goal by the estimate's error, not the measurement's, and never restarts the manoeuvre.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/static_pose_filter.hpp"

namespace unicycle_control {

/// @brief Which end of the robot enters the dock.
enum class DockDirection {
  kForward,   ///< the front: the robot's heading is the dock's when docked
  kBackward,  ///< the rear: the robot's heading is the dock's plus π
};

/// @brief The robot's pose when docked at @p dock in @p direction: the dock's pose forwards,
/// with the heading turned by π (wrapped into (−π, π]) backwards.
template <typename Scalar>
Pose<Scalar> docked_pose(const Pose<Scalar>& dock, DockDirection direction) noexcept {
  Pose<Scalar> goal = dock;
  if (direction == DockDirection::kBackward) {
    goal[state_index::kTheta] = wrap_angle(Scalar(dock[state_index::kTheta] + Scalar(EIGEN_PI)));
  }
  return goal;
}

/// @brief What a DockingLoop adds to its ControlLoop's parameters.
template <typename Scalar>
struct DockingParams {
  DockDirection direction = DockDirection::kForward;  ///< which end enters the dock
  StaticPoseFilterParams<Scalar> filter;              ///< when the dock counts as moved
  /// The approach pose: on the dock's axis this far in front of the docked pose [m], > 0. A
  /// robot off the axis is brought onto it here first, so the last stretch is straight in. A
  /// robot that starts less than this plus its distance y from the axis in front of the dock
  /// has the pose placed at its own distance + |y| instead (when larger): behind it, so that the
  /// first leg leads away from the dock rather than swinging towards it.
  Scalar approach_distance = Scalar(0.6);
  /// On the axis: within this distance of it [m], > 0, ...
  Scalar axis_lateral = Scalar(0.005);
  /// ... and this close to the docked heading [rad], > 0 (1°), in front of the dock; from there
  /// the goal is the docked pose.
  Scalar axis_heading = Scalar(EIGEN_PI / 180);

  /// In the last stretch of the second leg, this close to the docked pose along the axis [m],
  /// >= 0, the goal takes no more updates: a dock that seems to move sideways there could only
  /// be reached by a manoeuvre through it (the estimate is then within a few of its σ anyway).
  Scalar freeze_distance = Scalar(0.1);
  /// The speed at which the second leg's goal comes in to the dock [m/s], > 0 (+∞: the goal is
  /// the docked pose from the start of the leg). The goal is a lead point on the axis that starts
  /// at the robot and moves in at max(contact_speed, insertion_rate · its distance): a robot
  /// that would approach faster follows it, and meets the dock at about this speed, a little
  /// more where it lags (0.03: 60 % of the 0.05 m/s a dock is commonly met at).
  Scalar contact_speed = Scalar(0.03);
  /// The lead point's rate of approach, its speed over its distance from the dock [1/s], > 0.
  Scalar insertion_rate = Scalar(2);
  /// The lead point waits at freeze_distance until the dock estimate's position σ is at most
  /// this fraction of the latest measurement's σ there [1], > 0 (+∞: no wait). The goal is held
  /// from there, so the robot rests off the dock's axis by about the estimate's error then.
  Scalar freeze_sigma_ratio = Scalar(0.15);
  /// The longest that wait [s], >= 0: after it the robot goes in with the estimate it has
  /// (perception that stopped, or too noisy to average down in time).
  Scalar max_freeze_wait = Scalar(5);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    filter.validate();
    detail::require_positive("DockingParams::approach_distance", approach_distance);
    detail::require_non_negative("DockingParams::freeze_distance", freeze_distance);
    detail::require_positive_bound("DockingParams::contact_speed", contact_speed);
    detail::require_positive("DockingParams::insertion_rate", insertion_rate);
    detail::require_positive_bound("DockingParams::freeze_sigma_ratio", freeze_sigma_ratio);
    detail::require_non_negative("DockingParams::max_freeze_wait", max_freeze_wait);
    detail::require_positive("DockingParams::axis_lateral", axis_lateral);
    detail::require_positive("DockingParams::axis_heading", axis_heading);
  }
};

/// @brief Where a DockingLoop is in its manoeuvre.
enum class DockingPhase {
  kWaiting,    ///< the dock not yet measured: command zero
  kApproach,   ///< to the approach pose on the dock's axis
  kInsertion,  ///< along the axis to the docked pose
};

/// @brief A ControlLoop driving to a dock whose pose is measured during the run, in two legs:
/// to the approach pose on the dock's axis (DockingParams::approach_distance in front of it),
/// then, once on the axis (within axis_lateral and axis_heading, in front of the dock), along
/// it to the docked pose. A pose-stabilising law from a sideways offset manoeuvres as in
/// parallel parking, past its goal and back; the first leg keeps that in front of the dock, and
/// from the axis the practical mode drives straight in (driving first holds the heading on the
/// line through the goal).
///
/// perceive() takes each measurement of the dock with its standard deviations (the sensor's, at
/// the distance it was taken from) and the time it was taken; update() is the loop's update()
/// towards the current leg's goal. Before the first measurement update() commands zero
/// (LoopStatus::kRunning, DockingPhase::kWaiting). A measurement the filter takes as the dock
/// having moved (StaticPoseFilterParams::restart_sigmas) restarts the estimate from it; the
/// loop restarts too where that moves its goal beyond ControlLoopParams::goal_jump_distance or
/// goal_jump_heading, in the last stretch too, and then judges again which leg it is on.
template <typename Controller>
class DockingLoop {
 public:
  using Loop = ControlLoop<Controller>;  ///< the control loop it drives
  using State = typename Loop::State;    ///< the controller's: a pose or the dynamic state
  using Input = typename Loop::Input;    ///< the controller's: (v, ω) or (F, N)
  using Scalar = typename Loop::Scalar;  ///< float or double
  using Output = typename Loop::Output;  ///< the result of one update()
  using Limits = typename Loop::Limits;  ///< the input bounds the loop may apply

  /// @throws InvalidParameter if any parameter is invalid.
  explicit DockingLoop(const typename Controller::Params& controller = {},
                       const ControlLoopParams<Scalar>& params = {},
                       const DockingParams<Scalar>& docking = {},
                       const std::optional<Limits>& limits = std::nullopt)
      : loop_(controller, params, limits),
        docking_(detail::validated(docking)),
        filter_(docking_.filter) {}

  /// @brief Takes a measurement @p dock of the dock's pose, made at time @p stamp [s], with
  /// standard deviations @p position_sigma [m] (of x and of y) and @p heading_sigma [rad].
  /// @return what the loop did with the new estimate: kRestarted for the first (the loop
  /// starts) and for a jump; kRejected for a measurement the filter refused (not finite, or a σ
  /// not finite and > 0); kStale for one older than the last taken
  GoalUpdate perceive(const Pose<Scalar>& dock, const Scalar& position_sigma,
                      const Scalar& heading_sigma, const Scalar& stamp) noexcept {
    if (!detail::is_finite(stamp)) return GoalUpdate::kRejected;
    if (has_dock() && stamp < stamp_) return GoalUpdate::kStale;
    const auto result = filter_.update(dock, position_sigma, heading_sigma);
    if (result == StaticPoseFilter<Scalar>::Result::kRejected) return GoalUpdate::kRejected;
    stamp_ = stamp;
    last_sigma_ = position_sigma;
    if (result == StaticPoseFilter<Scalar>::Result::kStarted) {
      restart();
      return GoalUpdate::kRestarted;
    }
    if (frozen_) {
      // Taken by the filter, not by the goal, unless the dock moved beyond the loop's jump
      // bounds: the hold is against the estimate's noise, not against a dock that moved.
      if (!loop_.is_jump(leg_goal(filter_.estimate()))) return GoalUpdate::kUpdated;
      restart();
      return GoalUpdate::kRestarted;
    }
    const GoalUpdate update = loop_.update_goal(leg_goal(), stamp);
    if (update == GoalUpdate::kRestarted) restart();
    return update;
  }

  /// @brief One control period: the loop's update() towards the current leg's goal, or zero
  /// before the dock is seen. The status is LoopStatus::kGoalReached only once docked(): where
  /// the loop has reached the approach pose, or a lead point not yet in, it is kRunning.
  Output update(const Scalar& t, const State& measured) noexcept {
    if (phase_ == DockingPhase::kWaiting) {
      return {Input::Zero(), Law::kSingularity, LoopStatus::kRunning};
    }
    using std::max;
    if (phase_ == DockingPhase::kApproach && !placed_) {
      // From a start in front of the approach pose, the pose is moved out so that it is at least
      // as far behind the robot as the robot is off the axis: the line to it then leads away
      // from the dock, where one nearer would have the manoeuvre swing towards it.
      using std::abs;
      const Pose<Scalar> in_dock =
          to_goal_frame(Pose<Scalar>(measured.template head<3>()), filter_.estimate());
      const Scalar along = -in_dock[state_index::kX], off = abs(in_dock[state_index::kY]);
      approach_ = along < docking_.approach_distance + off
                      ? max(docking_.approach_distance, Scalar(along + off))
                      : docking_.approach_distance;
      placed_ = true;
      loop_.set_goal(leg_goal());
    }
    if (phase_ == DockingPhase::kApproach && (on_axis(measured) || loop_.goal_reached())) {
      phase_ = DockingPhase::kInsertion;
      // the lead point starts at the robot (at the dock with no contact speed of its own)
      const bool has_lead = docking_.contact_speed < std::numeric_limits<Scalar>::infinity();
      lead_ = has_lead ? max(Scalar(0), along_distance(measured)) : Scalar(0);
      confident_ = !has_lead;  // no lead point to wait with
      last_t_ = t;
      loop_.set_goal(leg_goal());
    }
    if (phase_ == DockingPhase::kInsertion) {
      using std::min;
      const Scalar dt = max(Scalar(0), Scalar(t - last_t_));
      if (!confident_ && !(lead_ > docking_.freeze_distance)) {
        // judged at the freeze distance, against a measurement's σ there (larger further out);
        // the wait counted from when the lead point first stands there
        waited_ += dt;
        confident_ = !(filter_.position_sigma() > docking_.freeze_sigma_ratio * last_sigma_) ||
                     waited_ >= docking_.max_freeze_wait;
      }
      if (!frozen_ && confident_ && along_distance(measured) <= docking_.freeze_distance) {
        frozen_ = true;
        held_ = filter_.estimate();
      }
      if (lead_ > Scalar(0)) {
        const Scalar speed = max(docking_.contact_speed, Scalar(docking_.insertion_rate * lead_));
        Scalar next = max(Scalar(0), Scalar(lead_ - speed * dt));
        if (!confident_) next = max(next, min(lead_, docking_.freeze_distance));
        const bool moved = next != lead_;
        lead_ = next;
        // A loop that reached the lead point before it is in would stop short: start it again
        // once the lead point moves on (not while it waits: the robot waits with it).
        if (moved && loop_.goal_reached()) {
          loop_.set_goal(leg_goal());
        } else if (moved) {
          loop_.update_goal(leg_goal());
        }
      }
      last_t_ = t;
    }
    Output out = loop_.update(t, measured);
    // The loop reaches goals of its own on the way, the approach pose and a lead point that
    // waits: only the docked pose is the docking loop's.
    if (out.status == LoopStatus::kGoalReached && !docked()) out.status = LoopStatus::kRunning;
    return out;
  }

  /// @brief Forgets the dock's estimate and resets the loop.
  void reset() noexcept {
    filter_.reset();
    loop_.reset();
    phase_ = DockingPhase::kWaiting;
    lead_ = Scalar(0);  // lead() is 0 off the second leg; the rest is restart()'s, at the next
                        // measurement (the first again), before anything reads it
  }

  /// @brief The leg the loop is on.
  DockingPhase phase() const noexcept { return phase_; }
  /// @brief Whether the dock has been measured since construction or reset().
  bool has_dock() const noexcept { return filter_.has_estimate(); }
  /// @brief The dock's estimated pose (valid once has_dock()).
  const Pose<Scalar>& dock() const noexcept { return filter_.estimate(); }
  /// @brief The dock pose's estimate and its σ.
  const StaticPoseFilter<Scalar>& filter() const noexcept { return filter_; }
  /// @brief The control loop (its goal is the current leg's).
  const Loop& loop() const noexcept { return loop_; }
  /// @brief Whether the loop has reached the docked pose of the estimate.
  bool docked() const noexcept {
    return phase_ == DockingPhase::kInsertion && !(lead_ > Scalar(0)) && loop_.goal_reached();
  }
  /// @brief The second leg's lead point: its distance in front of the docked pose [m] (0 on
  /// the first leg and once it is in).
  const Scalar& lead() const noexcept { return lead_; }
  /// @brief The docking parameters, as validated by the constructor.
  const DockingParams<Scalar>& docking() const noexcept { return docking_; }

 private:
  // A new estimate of the dock far from the last (or the first): the first leg again.
  void restart() noexcept {
    phase_ = DockingPhase::kApproach;
    placed_ = false;
    approach_ = docking_.approach_distance;
    frozen_ = false;
    lead_ = Scalar(0);
    waited_ = Scalar(0);  // confident_ is set where the second leg starts, before it is read
    loop_.set_goal(leg_goal());
  }
  // The approach pose approach_distance in front of the docked pose of the estimate, or the
  // lead point lead_ in front of it (the estimate held once frozen).
  Pose<Scalar> leg_goal() const noexcept { return leg_goal(frozen_ ? held_ : filter_.estimate()); }
  // The same for the dock at @p dock.
  Pose<Scalar> leg_goal(const Pose<Scalar>& dock) const noexcept {
    using std::cos;
    using std::sin;
    Pose<Scalar> goal = docked_pose(dock, docking_.direction);
    const Scalar ahead = phase_ == DockingPhase::kApproach ? approach_ : lead_;
    const Scalar psi = dock[state_index::kTheta];
    goal[state_index::kX] -= ahead * cos(psi);
    goal[state_index::kY] -= ahead * sin(psi);
    return goal;
  }
  // The robot's distance in front of the dock along its axis [m] (negative past it).
  Scalar along_distance(const State& measured) const noexcept {
    const Pose<Scalar> pose = measured.template head<3>();
    return -to_goal_frame(pose, filter_.estimate())[state_index::kX];
  }
  // In front of the dock, within axis_lateral of its axis and axis_heading of the docked heading.
  bool on_axis(const State& measured) const noexcept {
    using std::abs;
    Pose<Scalar> pose = measured.template head<3>();
    const Pose<Scalar> in_dock = to_goal_frame(pose, filter_.estimate());
    const Pose<Scalar> docked = docked_pose(filter_.estimate(), docking_.direction);
    const Scalar heading =
        wrap_angle(Scalar(pose[state_index::kTheta] - docked[state_index::kTheta]));
    return in_dock[state_index::kX] <= Scalar(0) &&
           abs(in_dock[state_index::kY]) <= docking_.axis_lateral &&
           abs(heading) <= docking_.axis_heading;
  }

  Loop loop_;
  DockingParams<Scalar> docking_;
  StaticPoseFilter<Scalar> filter_;
  DockingPhase phase_ = DockingPhase::kWaiting;
  bool placed_ = false;          // the approach pose placed for the robot's start (update())
  Scalar approach_ = Scalar(0);  // its distance in front of the docked pose [m]
  bool frozen_ = false;          // the goal takes no more updates (freeze_distance)
  Pose<Scalar> held_ = Pose<Scalar>::Zero();  // the estimate when frozen
  Scalar lead_ = Scalar(0);    // the lead point's distance in front of the docked pose [m]
  Scalar last_t_ = Scalar(0);  // the last update's time [s]
  Scalar stamp_ = Scalar(0);
  Scalar last_sigma_ = Scalar(0);  // the latest measurement's position σ [m]
  bool confident_ = false;         // the estimate good enough to hold (freeze_sigma_ratio)
  Scalar waited_ = Scalar(0);      // how long the lead point has waited for that [s]
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DockingParams);

}  // namespace unicycle_control
