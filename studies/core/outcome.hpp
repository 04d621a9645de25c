// What a study measures of one run: one definition of "reached" for the three studies, and the
// fuller outcome `compare` reports (excursion, turning, winding, switches, held, the command's
// share of its bounds, the cause of a miss).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <type_traits>

#include "core/starts.hpp"
#include "unicycle_control/goal_latch.hpp"
#include "unicycle_control/record.hpp"
#include "unicycle_control/state.hpp"

namespace studies {

namespace uc = unicycle_control;

/// Reached: the true pose within 1 cm and 1 degree of the goal from some time on to the end of
/// the run. observe() each sample in time order, then finish() with the final state.
class Reach {
 public:
  /// One sample: the true pose at time t [s].
  void observe(double t, const uc::Posed& pose) {
    const bool within = tolerance_.contains(pose);
    if (within && !inside_) time_ = t;
    inside_ = within;
  }

  /// Whether the run reached the goal, given its final pose (after the last sample's period).
  bool finish(const uc::Posed& end) {
    reached_ = inside_ && tolerance_.contains(end);
    if (!reached_) time_ = -1;
    return reached_;
  }

  bool reached() const { return reached_; }
  /// The start of the final stay within the tolerance [s]; -1 if not reached.
  double time() const { return time_; }

 private:
  uc::GoalTolerance<double> tolerance_;  // 1 cm and 1 degree (speeds are not asked)
  bool inside_ = false, reached_ = false;
  double time_ = -1;
};

constexpr double kHeldPosition = 0.03;  // held: within 3 cm and 3 degrees over the last 10 s
constexpr double kHeldHeading = 3 * kPi / 180;
constexpr double kHeldWindow = 10.0;  // [s]

/// The outcome of one `compare` run.
struct Outcome {
  bool reached = false;
  double reach_time = -1;
  double excursion = 0;  // max distance / max(start distance, 1 m)
  double turn_rate = 0;  // max |omega| [rad/s]
  double winding = 0;    // max |theta(t) - theta(0)| / 2 pi
  long switches = 0;
  double final_error = 0;
  bool held = false;
  double command_ratio = 0;  // max |command| / its bound over both channels (<= 1: within)
  std::string cause;         // empty when reached
  double wheel_slip = 0;     // an external plant's: its largest wheel slip speed [m/s]
  double saturated = 0;      // ... and the share of updates with a wheel at its torque limit
};

/// Builds an Outcome from a run's records (observe()), its commands (command()) and its end
/// (finish()).
class OutcomeRecorder {
 public:
  /// @param start the run's start pose
  /// @param duration the run's length [s]: held is judged over its last kHeldWindow
  /// @param bound_a, bound_b the command's bounds (|v|, |omega| or |F|, |N|)
  OutcomeRecorder(const uc::Posed& start, double duration, double bound_a, double bound_b)
      : start_(start),
        scale_(std::max(std::hypot(start[0], start[1]), 1.0)),
        duration_(duration),
        bound_a_(bound_a),
        bound_b_(bound_b) {}

  /// A command as the controller gave it, before any limit.
  template <typename Input>
  void command(const Input& c) {
    r_.command_ratio =
        std::max(r_.command_ratio, std::max(std::abs(c[0]) / bound_a_, std::abs(c[1]) / bound_b_));
    if (!c.allFinite()) r_.command_ratio = std::numeric_limits<double>::infinity();
  }

  /// One control update's record.
  template <typename State, typename Input>
  void observe(const uc::Record<State, Input>& record) {
    const State& s = record.state;
    const double distance = std::hypot(s[0], s[1]);
    r_.excursion = std::max(r_.excursion, distance / scale_);
    double w = 0;  // the true turning rate: the state's on the dynamic robot, the input's else
    if constexpr (std::is_same_v<State, uc::DynamicStated>) {
      w = s[uc::state_index::kOmega];
    } else {
      w = record.applied[uc::input_index::kAngular];
    }
    r_.turn_rate = std::max(r_.turn_rate, std::abs(w));
    r_.winding = std::max(r_.winding, std::abs(s[2] - start_[2]) / (2 * kPi));
    reach_.observe(record.t, uc::Posed(s.template head<3>()));
    if (!first_ && record.law != last_law_) ++r_.switches;
    first_ = false;
    last_law_ = record.law;
    if (record.t >= duration_ - kHeldWindow) {
      held_ = held_ && distance <= kHeldPosition && std::abs(uc::wrap_angle(s[2])) <= kHeldHeading;
    }
  }

  /// The outcome, given the state at the end of the run.
  template <typename State>
  Outcome finish(const State& end) {
    const bool finite = end.allFinite();
    r_.final_error = finite ? std::hypot(end[0], end[1]) : std::numeric_limits<double>::infinity();
    r_.reached = reach_.finish(uc::Posed(end.template head<3>())) && finite;
    r_.reach_time = r_.reached ? reach_.time() : -1;
    r_.held = finite && held_;
    if (!r_.reached) {
      r_.cause = !finite                 ? "non-finite"
                 : r_.excursion > 2      ? "excursion"
                 : r_.winding > 2        ? "winding"
                 : r_.switches > 10      ? "chatter"
                 : r_.final_error > 0.05 ? "not-converged"
                                         : "not-settled";
    }
    return r_;
  }

 private:
  uc::Posed start_;
  double scale_, duration_, bound_a_, bound_b_;
  Reach reach_;
  Outcome r_;
  bool first_ = true, held_ = true;
  uc::Law last_law_ = uc::Law::kSingularity;
};

}  // namespace studies
