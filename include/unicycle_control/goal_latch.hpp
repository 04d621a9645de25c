/// @file
/// @brief When a control loop's goal counts as reached: a tolerance, and a latch that decides
/// from noisy measurements (the mean of the last few, docs/derivations.md section 11).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief When the goal counts as reached: all bounds hold at once (each inclusive, ≤).
template <typename Scalar>
struct GoalTolerance {
  Scalar position = Scalar(0.01);           ///< distance to the goal [m], > 0
  Scalar heading = Scalar(EIGEN_PI / 180);  ///< |θ − θg| wrapped [rad], > 0 (1°)
  Scalar speed = Scalar(0.01);              ///< |v| [m/s], > 0 (dynamic state only)
  Scalar turn_rate = Scalar(0.01);          ///< |ω| [rad/s], > 0 (dynamic state only)
  /// |y| in the goal's frame: sideways from the line through the goal along its heading [m],
  /// > 0; +∞ (default): the position bound alone. A dock asks for less sideways than along.
  Scalar lateral = std::numeric_limits<Scalar>::infinity();

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive("GoalTolerance::position", position);
    detail::require_positive("GoalTolerance::heading", heading);
    detail::require_positive("GoalTolerance::speed", speed);
    detail::require_positive("GoalTolerance::turn_rate", turn_rate);
    detail::require_positive_bound("GoalTolerance::lateral", lateral);
  }

  /// @brief Whether a pose seen from the goal's frame (GoalFrame::relative) is within the
  /// position, lateral and heading bounds; θ is wrapped first.
  bool contains(const Pose<Scalar>& relative) const noexcept {
    using std::abs;
    const Scalar x = relative[state_index::kX];
    const Scalar y = relative[state_index::kY];
    return x * x + y * y <= position * position && abs(y) <= lateral &&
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

/// @brief The most updates GoalLatch averages over (its window lives in the object: no heap).
inline constexpr int kMaxSettleUpdates = 64;

/// @brief Latches "goal reached" at the first update where the latest measured state and the
/// mean of the last `settle_updates` measured states (fewer in the first updates after reset():
/// all there are; all relative to the goal, heading followed continuously) are within the
/// tolerance; stays latched until reset().
///
/// A start within the tolerance latches at the first update, before the controller has moved
/// the robot: waiting for a full window there let the controller's first moves carry a robot
/// that started 9.9 mm from the goal out to 10.2 mm before the stop.
///
/// With 1 update this is "the latest measurement is within tolerance". With N, measurement noise
/// of σ per coordinate is σ / √N in the mean, so a robot truly at the goal is recognised within
/// a few updates while one still outside is not: requiring N consecutive measurements within the
/// tolerance instead makes the wait grow like p^-N (p ≈ 0.27 per update at the goal under 1 cm /
/// 1° noise with a 1 cm / 1° tolerance) while the loop keeps reacting to the noise.
/// @tparam State Pose or DynamicState
template <typename State>
class GoalLatch {
 public:
  using Scalar = typename State::Scalar;  ///< float or double

  /// @param tolerance the bounds the latest state and the window's mean must both be within
  /// @param settle_updates the window, 1..kMaxSettleUpdates
  /// @throws InvalidParameter if @p tolerance is invalid ("GoalTolerance::...") or
  /// @p settle_updates is outside 1..kMaxSettleUpdates ("ControlLoopParams::settle_updates").
  explicit GoalLatch(const GoalTolerance<Scalar>& tolerance = {}, int settle_updates = 1)
      : tolerance_(tolerance), settle_updates_(settle_updates) {
    tolerance_.validate();
    validate_settle_updates(settle_updates_);
  }

  /// @throws InvalidParameter naming ControlLoopParams::settle_updates if @p n is outside
  /// 1..kMaxSettleUpdates.
  static void validate_settle_updates(int n) {
    if (n < 1 || n > kMaxSettleUpdates) {
      detail::reject("ControlLoopParams::settle_updates", detail::format_value(n).c_str(),
                     "must be in 1..64");
    }
  }

  /// @brief Adds one measured state relative to the goal (heading unwrapped: θ may exceed π).
  /// @return whether the goal is reached (latched).
  bool update(const State& relative) noexcept { return update(relative, true); }

  /// @brief As update(relative), with @p also required as well for the state to count as
  /// within (and to latch): ControlLoop's "the measurement itself within the tolerance", beside
  /// where braking would bring it.
  bool update(const State& relative, bool also) noexcept {
    window_[static_cast<std::size_t>(next_)] = relative;
    next_ = (next_ + 1) % settle_updates_;
    if (count_ < settle_updates_) ++count_;
    within_ = also && tolerance_.contains(relative);
    if (!latched_ && within_) {
      State mean = State::Zero();
      for (int i = 0; i < count_; ++i) mean += window_[static_cast<std::size_t>(i)];
      mean /= Scalar(count_);
      latched_ = tolerance_.contains(mean);
    }
    return latched_;
  }

  /// @brief Forgets the window, the latch and the latest state (within() is false until the
  /// next update).
  void reset() noexcept {
    count_ = 0;
    next_ = 0;
    latched_ = false;
    within_ = false;
  }

  /// @brief Whether the goal has been reached since the last reset().
  bool latched() const noexcept { return latched_; }
  /// @brief Whether the latest state was within the tolerance.
  bool within() const noexcept { return within_; }

 private:
  GoalTolerance<Scalar> tolerance_;
  int settle_updates_;
  std::array<State, kMaxSettleUpdates> window_{};
  int next_ = 0;   // where the next state goes
  int count_ = 0;  // states in the window: since reset(), up to settle_updates_
  bool latched_ = false;
  bool within_ = false;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(GoalTolerance);

}  // namespace unicycle_control
