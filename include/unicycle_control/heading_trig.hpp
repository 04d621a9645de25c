/// @file
/// @brief sin θ and cos θ of a heading, computed once and shared by the transform (2), the
/// controller's input map and the model's ẋ = v cos θ, ẏ = v sin θ at one state.
#pragma once

#include <cmath>
#include "unicycle_control/detail/aliases.hpp"

#include "unicycle_control/detail/inline.hpp"

namespace unicycle_control {

/// @brief A heading θ with its sine and cosine.
///
/// An RK4 step evaluates the closed loop at four headings that differ from the step's first by
/// δ = c h θ̇ (c = ½, ½, 1), a few milliradians at kilohertz rates. near() gets their sine and
/// cosine from the first one's by angle addition with short series for sin δ and cos δ − 1:
/// a dozen multiplies and adds instead of a library call, within 1.1e-16 (half an ulp of 1) of
/// the long-double sine and cosine in tests/test_heading_trig.cpp, where std::sin and std::cos
/// themselves are within 5.6e-17.
template <typename Scalar>
struct HeadingTrig {
  Scalar theta;      ///< θ [rad]
  Scalar sin_theta;  ///< sin θ
  Scalar cos_theta;  ///< cos θ

  /// @brief Largest |δ| [rad] near() bridges by series (at 1 kHz: |θ̇| ≤ 31 rad/s).
  static constexpr double kMaxSeriesStep = 1.0 / 32.0;
  /// @brief Largest |δ| [rad] of the shorter series (at 1 kHz: |θ̇| ≤ 3.9 rad/s).
  static constexpr double kMaxShortSeriesStep = 1.0 / 256.0;

  /// @brief θ with std::sin θ and std::cos θ.
  UNICYCLE_CONTROL_INLINE static HeadingTrig of(const Scalar& theta) {
    using std::cos;
    using std::sin;
    return {theta, sin(theta), cos(theta)};
  }

  /// @brief The heading @p other, its sine and cosine from this heading's when |other − θ| ≤
  /// kMaxSeriesStep, else from std::sin and std::cos (also when either is not finite).
  UNICYCLE_CONTROL_INLINE HeadingTrig near(const Scalar& other) const {
    using std::abs;
    const Scalar d = other - theta;
    const Scalar d2 = d * d;
    // Taylor series of sin δ and cos δ − 1, cut where the first neglected term is far below
    // half an ulp of sin δ and of 1: |δ|⁷/7! ≤ 7e-19 |δ| and δ⁶/6! ≤ 5e-18 for |δ| ≤ 1/256;
    // |δ|⁹/9! ≤ 3e-18 |δ| and δ¹⁰/10! ≤ 3e-22 for |δ| ≤ 1/32. The short one is the common case
    // at kilohertz rates and is worth its branch: the series are most of a step's arithmetic.
    Scalar sin_d;
    Scalar cos_d_minus_1;
    if (abs(d) <= Scalar(kMaxShortSeriesStep)) {
      sin_d = d + d * d2 * (Scalar(-1) / Scalar(6) + d2 * (Scalar(1) / Scalar(120)));
      cos_d_minus_1 = d2 * (Scalar(-1) / Scalar(2) + d2 * (Scalar(1) / Scalar(24)));
    } else if (abs(d) <= Scalar(kMaxSeriesStep)) {
      sin_d = d + d * d2 *
                      (Scalar(-1) / Scalar(6) +
                       d2 * (Scalar(1) / Scalar(120) + d2 * (Scalar(-1) / Scalar(5040))));
      cos_d_minus_1 =
          d2 * (Scalar(-1) / Scalar(2) +
                d2 * (Scalar(1) / Scalar(24) +
                      d2 * (Scalar(-1) / Scalar(720) + d2 * (Scalar(1) / Scalar(40320)))));
    } else {
      return of(other);
    }
    // sin(θ + δ) = sin θ + (sin θ (cos δ − 1) + cos θ sin δ), the correction added last.
    return {other, sin_theta + (sin_theta * cos_d_minus_1 + cos_theta * sin_d),
            cos_theta + (cos_theta * cos_d_minus_1 - sin_theta * sin_d)};
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(HeadingTrig);

}  // namespace unicycle_control
