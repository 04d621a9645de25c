/// @file
/// @brief The estimate of a pose that does not move (a dock, a charger, a parking bay) from
/// noisy measurements of it, each with its own standard deviation: what a control loop's goal
/// updates (ControlLoop::update_goal) should be fed when the perception is noisier far away.
#pragma once

#include "unicycle_control/detail/aliases.hpp"

#include <cmath>
#include <limits>

#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief When a StaticPoseFilter takes a measurement as the pose having moved.
template <typename Scalar>
struct StaticPoseFilterParams {
  /// A measurement further from the estimate than this many standard deviations of their
  /// difference (√(σ_measurement² + σ_estimate²)), in position or in heading, restarts the
  /// estimate from it [-], > 0 (+∞: never). 6σ: about 2e-9 of Gaussian measurements per channel.
  Scalar restart_sigmas = Scalar(6);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    detail::require_positive_bound("StaticPoseFilterParams::restart_sigmas", restart_sigmas);
  }
};

/// @brief The minimum-variance estimate of a static pose from independent measurements: the
/// inverse-variance weighted mean of the positions, σ² = 1 / Σ σᵢ⁻², and the same for the
/// heading, taken as the weighted mean of each measurement's difference from the estimate
/// wrapped into (−π, π] (exact for spreads well under π), so it never jumps by 2π.
///
/// Measurements better than the ones before (a dock seen from closer) dominate at once: with σ
/// falling as the robot approaches, the estimate at the dock is better than the last
/// measurement's σ. update() never allocates and never throws.
template <typename Scalar>
class StaticPoseFilter {
 public:
  /// @brief What update() did with a measurement.
  enum class Result {
    kStarted,    ///< the first measurement since construction or reset()
    kFused,      ///< averaged into the estimate
    kRestarted,  ///< beyond restart_sigmas: the estimate starts again from it
    kRejected,   ///< not finite, or a σ not finite and > 0: ignored
  };

  /// @throws InvalidParameter if @p params is invalid.
  explicit StaticPoseFilter(const StaticPoseFilterParams<Scalar>& params = {})
      : params_(detail::validated(params)) {}

  /// @brief Takes a measurement @p measured of the pose with standard deviations
  /// @p position_sigma [m] (of x and of y) and @p heading_sigma [rad], both > 0.
  Result update(const Pose<Scalar>& measured, const Scalar& position_sigma,
                const Scalar& heading_sigma) noexcept {
    using std::abs;
    using std::hypot;
    using std::sqrt;
    for (int i = 0; i < 3; ++i) {
      if (!detail::is_finite(measured[i])) return Result::kRejected;
    }
    if (!valid_sigma(position_sigma) || !valid_sigma(heading_sigma)) return Result::kRejected;
    const Scalar wp = Scalar(1) / (position_sigma * position_sigma);
    const Scalar wh = Scalar(1) / (heading_sigma * heading_sigma);
    if (!started_) {
      start(measured, wp, wh);
      return Result::kStarted;
    }
    const Scalar dx = measured[state_index::kX] - estimate_[state_index::kX];
    const Scalar dy = measured[state_index::kY] - estimate_[state_index::kY];
    const Scalar dh =
        wrap_angle(Scalar(measured[state_index::kTheta] - estimate_[state_index::kTheta]));
    // σ of the difference: the measurement's and the estimate's, independent
    const Scalar sp = sqrt(position_sigma * position_sigma + Scalar(1) / position_weight_);
    const Scalar sh = sqrt(heading_sigma * heading_sigma + Scalar(1) / heading_weight_);
    // per axis in position (dx and dy each have σ sp), as in heading
    if (abs(dx) > params_.restart_sigmas * sp || abs(dy) > params_.restart_sigmas * sp ||
        abs(dh) > params_.restart_sigmas * sh) {
      start(measured, wp, wh);
      return Result::kRestarted;
    }
    position_weight_ += wp;
    heading_weight_ += wh;
    estimate_[state_index::kX] += wp / position_weight_ * dx;
    estimate_[state_index::kY] += wp / position_weight_ * dy;
    estimate_[state_index::kTheta] =
        wrap_angle(Scalar(estimate_[state_index::kTheta] + wh / heading_weight_ * dh));
    return Result::kFused;
  }

  /// @brief Forgets every measurement.
  void reset() noexcept {
    started_ = false;
    position_weight_ = Scalar(0);
    heading_weight_ = Scalar(0);
    estimate_.setZero();
  }

  /// @brief Whether a measurement has been taken since construction or reset().
  bool has_estimate() const noexcept { return started_; }
  /// @brief The estimate (θ wrapped into (−π, π]); zero before the first measurement.
  const Pose<Scalar>& estimate() const noexcept { return estimate_; }
  /// @brief The estimate's standard deviation of x and of y [m]; +∞ before the first.
  Scalar position_sigma() const noexcept { return sigma(position_weight_); }
  /// @brief The estimate's standard deviation of θ [rad]; +∞ before the first.
  Scalar heading_sigma() const noexcept { return sigma(heading_weight_); }
  /// @brief The parameters, as validated by the constructor.
  const StaticPoseFilterParams<Scalar>& params() const noexcept { return params_; }

 private:
  // finite, > 0, and σ² neither 0 nor so small that its inverse overflows (no division by 0)
  static bool valid_sigma(const Scalar& s) noexcept {
    if (!detail::is_finite(s) || !(s > Scalar(0))) return false;
    const Scalar variance = s * s;
    return variance > Scalar(0) && detail::is_finite(Scalar(1) / variance);
  }
  static Scalar sigma(const Scalar& weight) noexcept {
    using std::sqrt;
    if (!(weight > Scalar(0))) return std::numeric_limits<Scalar>::infinity();
    return Scalar(1) / sqrt(weight);
  }
  void start(const Pose<Scalar>& measured, const Scalar& wp, const Scalar& wh) noexcept {
    estimate_ = measured;
    estimate_[state_index::kTheta] = wrap_angle(measured[state_index::kTheta]);
    position_weight_ = wp;
    heading_weight_ = wh;
    started_ = true;
  }

  StaticPoseFilterParams<Scalar> params_;
  Pose<Scalar> estimate_ = Pose<Scalar>::Zero();
  Scalar position_weight_ = Scalar(0);  // Σ σᵢ⁻² of the positions since the (re)start
  Scalar heading_weight_ = Scalar(0);
  bool started_ = false;
};

UNICYCLE_CONTROL_SCALAR_ALIASES(StaticPoseFilterParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(StaticPoseFilter);

}  // namespace unicycle_control
