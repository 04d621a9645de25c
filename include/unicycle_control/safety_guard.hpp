/// @file
/// @brief A control loop's safety stop: bounds on the run that trip it, and the brake that
/// stops the robot afterwards without adding energy.
#pragma once

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief Bounds on a run beyond which ControlLoop stops the robot and reports
/// LoopStatus::kSafetyStop, whatever the controller: a wrong model, a reversed actuator or a
/// controller driven outside what it was tuned for then ends in a stop, not a drive to infinity.
/// On a robot with (v, ω) in its state the stop brakes with the controller's stop() and checks
/// each channel's response (SafetyBrake), so the robot ends at rest or coasting.
template <typename Scalar>
struct SafetyGuard {
  /// Distance to the goal, over max(distance at the start, 1 m) [-], >= 1 (below 1 a start
  /// farther than the ratio in metres would be out of bounds before it moved).
  Scalar max_distance_ratio = Scalar(3);
  /// |θ − θ at the start| [rad], > 0, counted continuously (turns add up): 2 turns.
  Scalar max_heading_change = Scalar(4 * EIGEN_PI);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("SafetyGuard::max_distance_ratio", max_distance_ratio);
    if (!(max_distance_ratio >= Scalar(1))) {
      detail::reject("SafetyGuard::max_distance_ratio",
                     detail::format_value(max_distance_ratio).c_str(),
                     "must be >= 1: below it the start itself can be out of bounds");
    }
    detail::require_positive("SafetyGuard::max_heading_change", max_heading_change);
  }
};

/// @brief Trips, and stays tripped until reset(), once a run leaves the SafetyGuard's bounds:
/// the distance to the goal measured in the goal's frame, the heading continuously.
template <typename Scalar>
class SafetyMonitor {
 public:
  /// @param guard the bounds, or none (never trips)
  /// @throws InvalidParameter if @p guard is invalid.
  explicit SafetyMonitor(const std::optional<SafetyGuard<Scalar>>& guard = std::nullopt)
      : guard_(guard.value_or(SafetyGuard<Scalar>{})), enabled_(guard.has_value()) {
    if (enabled_) guard_.validate();
  }

  /// @brief Starts a run at (@p x, @p y) [m] from the goal with continuous heading @p heading
  /// [rad], and checks it.
  /// @return whether the monitor is tripped
  bool start(const Scalar& x, const Scalar& y, const Scalar& heading) noexcept {
    using std::hypot;
    using std::max;
    tripped_ = false;
    start_heading_ = heading;
    start_scale_ = max(Scalar(1), Scalar(hypot(x, y)));
    return check(x, y, heading);
  }

  /// @brief Checks one state of the run: (@p x, @p y) [m] from the goal, continuous heading
  /// @p heading [rad].
  /// @return whether the monitor is tripped (now or before)
  bool check(const Scalar& x, const Scalar& y, const Scalar& heading) noexcept {
    using std::abs;
    using std::hypot;
    if (enabled_ && !tripped_) {
      tripped_ = !(hypot(x, y) <= guard_.max_distance_ratio * start_scale_) ||
                 !(abs(heading - start_heading_) <= guard_.max_heading_change);
    }
    return tripped_;
  }

  /// @brief Forgets the trip.
  void reset() noexcept { tripped_ = false; }
  /// @brief Whether the monitor has tripped since the last start() or reset().
  bool tripped() const noexcept { return tripped_; }

 private:
  // The bounds and whether there are any (an optional here draws GCC 12's -Wmaybe-uninitialized
  // at -O2 where the monitor has none).
  SafetyGuard<Scalar> guard_;
  bool enabled_;
  Scalar start_heading_ = Scalar(0);
  Scalar start_scale_ = Scalar(1);  // max(start distance, 1 m)
  bool tripped_ = false;
};

/// @brief The safety stop's brake on a robot whose state has (v, ω): the controller's stop()
/// command, each channel scaled by a gain that the measured response sets.
///
/// A channel whose |v| (or |ω|) grew since the last braking update while braked is wrong: if
/// the speed kept its sign the channel pushes the wrong way (reversed wiring, a sign error) and
/// is released (gain 0, the robot coasts on it); if the sign flipped the brake overshot (a model
/// or gain too large) and its gain is halved; a growth from rest, either way, is halved too
/// (and released the next period if it keeps its sign). So after a trip no channel adds energy for
/// more than one control period. On a pose-only state it passes the command through.
template <typename Scalar>
class SafetyBrake {
 public:
  /// @brief Full gain on both channels, no response seen yet.
  void reset() noexcept {
    gain_.setOnes();
    braking_ = false;
  }

  /// @brief The braking command for @p measured, from the controller's stop() @p command.
  template <typename State, typename Input>
  Input apply(const State& measured, Input command) noexcept {
    if constexpr (State::RowsAtCompileTime == 5) {
      using std::abs;
      const Eigen::Matrix<Scalar, 2, 1> speed(measured[state_index::kV],
                                              measured[state_index::kOmega]);
      for (int i = 0; i < 2; ++i) {
        if (braking_ && last_command_[i] != Scalar(0) && abs(speed[i]) > abs(last_speed_[i])) {
          // From rest (last speed exactly 0) neither case is known, whichever way it grew: halve
          // it, and the next period, with a signed last speed, tells which it is.
          const bool same_sign = speed[i] * last_speed_[i] > Scalar(0);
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

UNICYCLE_CONTROL_SCALAR_ALIASES(SafetyGuard);
UNICYCLE_CONTROL_SCALAR_ALIASES(SafetyMonitor);
UNICYCLE_CONTROL_SCALAR_ALIASES(SafetyBrake);

}  // namespace unicycle_control
