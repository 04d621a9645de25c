/// @file
/// @brief The practical mode's laws on the nonholonomic integrator (4) (docs/derivations.md,
/// section 10): law (6) with a noise floor, and the bounded escape law that replaces the
/// singularity law (7).
#pragma once

#include <cmath>
#include <limits>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/kinematic_laws.hpp"
#include "unicycle_control/law_base.hpp"
#include "unicycle_control/state.hpp"

namespace unicycle_control {

/// @brief The heading change Δ that turns the robot on the spot to a heading along the line
/// through the goal (facing it or facing away) with |η| < @p eta_limit there, the smaller of the
/// two; 0 when neither qualifies or the robot is at the goal's position (docs/derivations.md,
/// section 10, "Turning first").
/// @param x the state (3), θ = x1 as the law sees it
/// @param eta_limit the bound on |η| at the new heading: there z3 = 0, x2 = ±d, x3 = x1 x2, so
/// |η| = |x1| d / √(x1² + d²), d the distance to the goal
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Scalar turn_to_goal_line(const IntegratorState<Scalar>& x,
                                                 const Scalar& eta_limit) noexcept {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::hypot;
  using std::sin;
  using std::sqrt;
  // The pose of x: z3 = (x1 x2 − x3) / 2, (x, y) from (z2, z3).
  const Scalar theta = x[0];
  const Scalar z3 = (x[0] * x[1] - x[2]) / Scalar(2);
  const Scalar c = cos(theta), s = sin(theta);
  const Scalar px = x[1] * c + z3 * s, py = x[1] * s - z3 * c;
  const Scalar d = sqrt(px * px + py * py);
  if (!(d > Scalar(0)) || !(d < std::numeric_limits<Scalar>::infinity())) return Scalar(0);
  const Scalar toward = atan2(-py, -px);
  Scalar best = Scalar(0);
  for (const Scalar line : {toward, toward + Scalar(EIGEN_PI)}) {
    const Scalar delta = wrap_angle(Scalar(line - theta));
    const Scalar x1 = theta + delta;
    const Scalar eta = abs(x1) * (d / hypot(x1, d));  // hypot > 0: d > 0, no underflow
    if (eta < eta_limit && (best == Scalar(0) || abs(delta) < abs(best))) best = delta;
  }
  return best;
}

/// @brief Gains of law (6) with a noise floor.
template <typename Scalar>
struct FlooredInvariantGains {
  Scalar k1 = Scalar(2);  ///< k1 [1/s], > 0: decay rate of r = √(x1² + x2²)
  Scalar k2 = Scalar(6);  ///< k2 [1/s], > 0: decay rate of x3 (where r ≫ r_f)
  /// r_f [-], ≥ 0: the singular term is x3 / (r² + r_f²), and the η switch compares |x3| with
  /// η̄ √(r² + r_f²). Measurement noise of that size in (x1, x2) then moves the command little
  /// and no longer looks like D∞. 0 is law (6) and the paper's switch.
  Scalar noise_floor = Scalar(0.1);
  /// η_f [-], > 0: inside the floor (r ≲ r_f) r is pushed out towards |x3| / η_f, so that x3
  /// keeps decaying and D∞ is left from every state: the goal is the only rest point
  /// (docs/derivations.md, section 10). No effect where r_f = 0.
  Scalar floor_eta = Scalar(1);
  /// Drive first: where the rest of the way is mostly driving, k1 (x1² + r_f²) < (k2 − k1) x2²,
  /// x3 decays at k1 (r² + r_f²) / x2² ∈ [k1, k2) instead of k2. On the line through the goal
  /// (x3 = x1 x2) that holds the heading, u1 = 0, while the robot drives; off it, it steers
  /// towards the line, and (6) makes the final turn near the goal. ṙ is (6)'s and |η| still
  /// never grows (section 10, "Driving first"). false: k2 everywhere.
  bool drive_first = true;
  /// δ [rad], > 0: driving first with a heading more than δ from the nearer line through the
  /// goal, the robot turns on the spot to it first (ω = k2 Δ, v = 0), if |η| < η_l there.
  Scalar turn_threshold = Scalar(0.25);
  /// η_l [-], > 0: the bound on |η| at the heading turned to (the default: the escape's η_e).
  Scalar line_eta = Scalar(2);

  /// @throws InvalidParameter if k1, k2, η_f, δ or η_l is non-finite or not positive, or r_f
  /// negative.
  void validate() const {
    detail::require_positive("FlooredInvariantGains::k1", k1);
    detail::require_positive("FlooredInvariantGains::k2", k2);
    detail::require_non_negative("FlooredInvariantGains::noise_floor", noise_floor);
    detail::require_positive("FlooredInvariantGains::floor_eta", floor_eta);
    detail::require_positive("FlooredInvariantGains::turn_threshold", turn_threshold);
    detail::require_positive("FlooredInvariantGains::line_eta", line_eta);
  }
};

/// @brief Law (6) with the singular term x3 / r² replaced by x3 / (r² + r_f²), and a radial push
/// inside the floor: u = −k1 x + k2 q (x2, −x1) + k1 w (|x3| / η_f) x̂, with q = x3 / (r² + r_f²),
/// w = r_f² / (r² + r_f²), x̂ = (x1, x2) / r (on D∞: (1, sgn x3) / √2).
///
/// Closed loop with (4): ṙ = −k1 r + k1 w |x3| / η_f, ẋ3 = −k2 x3 (1 − w). Where r ≫ r_f, w → 0
/// and this is (6): ṙ = −k1 r, ẋ3 = −k2 x3. |x3| never grows, and strictly falls off D∞; on D∞
/// with x3 ≠ 0, ṙ = k1 |x3| / η_f > 0: the origin is the only rest point. Without the push the
/// floor would leave a rest set, r = 0 with |x3| below η̄ r_f: a robot beside the goal at the
/// goal's heading would never move. The floored η = |x3| / √(r² + r_f²) never grows (section 10).
/// Driving first (FlooredInvariantGains::drive_first) lowers k2 where the rest of the way is
/// mostly driving, and turns on the spot to the line through the goal first where the heading is
/// far from it; with it off and r_f = 0 this is law (6) exactly.
template <typename Scalar>
class FlooredInvariantLaw : public LawBase<FlooredInvariantLaw<Scalar>, IntegratorState<Scalar>,
                                           IntegratorInput<Scalar>, FlooredInvariantGains<Scalar>> {
 public:
  using State = IntegratorState<Scalar>;        ///< (x1, x2, x3)
  using Input = IntegratorInput<Scalar>;        ///< (u1, u2)
  using Gains = FlooredInvariantGains<Scalar>;  ///< k1, k2, r_f, η_f

  /// @throws InvalidParameter if @p gains is invalid.
  using FlooredInvariantLaw::LawBase::LawBase;

  /// @brief The law with @p gains that the caller has validated.
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& x) noexcept {
    using std::abs;
    using std::sqrt;
    const Scalar floor2 = gains.noise_floor * gains.noise_floor;
    Scalar k2 = gains.k2;
    if (gains.drive_first &&
        gains.k1 * (x[0] * x[0] + floor2) < (gains.k2 - gains.k1) * (x[1] * x[1])) {
      const Scalar delta = turn_to_goal_line(x, gains.line_eta);
      if (abs(delta) > gains.turn_threshold && abs(delta) <= Scalar(EIGEN_PI / 2)) {
        // Only to the nearer line (|Δ| ≤ π/2): the other one is behind a turn through it.
        // ω = k2 Δ with v = u2 + z3 u1 = 0: u = ω (1, −z3).
        const Scalar z3 = (x[0] * x[1] - x[2]) / Scalar(2);
        const Scalar omega = gains.k2 * delta;
        return Input(omega, -z3 * omega);
      }
      // k1 (r² + r_f²) / x2², < k2 by the test; in ratios, so that nothing overflows.
      const Scalar a = x[0] / x[1], b = gains.noise_floor / x[1];
      k2 = gains.k1 * (Scalar(1) + a * a + b * b);
    }
    if (!(floor2 >= std::numeric_limits<Scalar>::min())) {
      return KinematicInvariantLaw<Scalar>::evaluate({gains.k1, k2}, x);
    }
    const Scalar r2 = x[0] * x[0] + x[1] * x[1];
    const Scalar denominator = r2 + floor2;
    const Scalar t1 = x[2] * (x[0] / denominator);  // |x_i| / (r² + r_f²) ≤ 1 / (2 r_f)
    const Scalar t2 = x[2] * (x[1] / denominator);
    Input u(-gains.k1 * x[0] + k2 * t2, -gains.k1 * x[1] - k2 * t1);
    // The push k1 w |x3| / η_f along x̂; w ≤ 1, so it is at most k1 |x3| / η_f.
    const Scalar push = gains.k1 * (floor2 / denominator) * (abs(x[2]) / gains.floor_eta);
    if (r2 >= std::numeric_limits<Scalar>::min()) {
      const Scalar r = sqrt(r2);
      u[0] += push * (x[0] / r);
      u[1] += push * (x[1] / r);
    } else {
      const Scalar diagonal = push / sqrt(Scalar(2));  // on D∞: x1 x2 takes the sign of x3
      u[0] += diagonal;
      u[1] += x[2] < Scalar(0) ? -diagonal : diagonal;
    }
    return u;
  }
};

/// @brief The η switch with a noise floor: the escape law on |x3| ≥ threshold √(r² + r_f²),
/// x3 ≠ 0; law (6) elsewhere (with r_f = 0, select_law() of singularity_measure.hpp).
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Law select_law_floored(const IntegratorState<Scalar>& x,
                                               const Scalar& threshold,
                                               const Scalar& noise_floor) noexcept {
  using std::abs;
  using std::sqrt;
  const Scalar x3 = x[2];
  const Scalar r = sqrt(x[0] * x[0] + x[1] * x[1] + noise_floor * noise_floor);
  return (x3 != Scalar(0) && abs(x3) >= threshold * r) ? Law::kSingularity : Law::kInvariant;
}

/// @brief Gains of the escape law.
template <typename Scalar>
struct EscapeGains {
  Scalar rate = Scalar(6);  ///< k_e [1/s], > 0: rate of approach to the exit point
  /// η_e [-], > 0: |η| at the exit point; the controller checks η_e < η̄, so the invariant law
  /// takes over before the exit point is reached.
  Scalar eta_exit = Scalar(2);
  /// a_max [rad], > 0: the most the exit point turns the robot (|x1| there); the rest of the
  /// distance from D∞ is put in x2, so far-away lateral starts do not wind.
  Scalar max_heading_change = Scalar(EIGEN_PI / 2);
  /// L [m], ≥ 0: turn on the spot first where that is cheaper. If a heading along the line
  /// through the goal (facing it or facing away) is in the invariant region (|η| < η_e there)
  /// and turning to it takes less than reaching the exit point (with a metre costing 1/L
  /// radians), the robot turns to it with v = 0 (section 10, "Turning first"). The tuner takes
  /// L = v_max / ω_max. 0: never.
  Scalar turn_length = Scalar(0.5);

  /// @throws InvalidParameter if a field is non-finite or not positive (turn_length: negative).
  void validate() const {
    detail::require_positive("EscapeGains::rate", rate);
    detail::require_positive("EscapeGains::eta_exit", eta_exit);
    detail::require_positive("EscapeGains::max_heading_change", max_heading_change);
    detail::require_non_negative("EscapeGains::turn_length", turn_length);
  }
};

/// @brief Escape law: r = |(x1, x2)| grows to ρ = |x3| / η_e while |x3| never grows.
///
/// Law (7) pushes r up exponentially and, through its constant term, moves x3 as well; on a
/// limited, sampled robot that overshoots by turns and metres. Here, with x̂ = (x1, x2)/r and
/// x̂⊥ = (−x2, x1)/r: u = k_e (ρ − r) x̂ + β x̂⊥, so ṙ = k_e (ρ − r) > 0 and ẋ3 = r β, where β
/// turns x̂ towards the exit point p = σ (a, sgn(x3) b) (a = min(ρ/√2, a_max), b = √(ρ² − a²)),
/// σ = ±1 the side reached by turning the way that shrinks |x3|. So |η| falls
/// strictly and crosses η̄ > η_e at r ≤ |x3(0)| / η̄: bounded, unlike (7). At p, x1 x2 has the
/// sign of x3, so the lateral offset z3 = (x1 x2 − x3)/2 is smaller than at the start. On D∞,
/// u = k_e p. Finite for every finite input, and nonzero on D∞.
template <typename Scalar>
class EscapeLaw : public LawBase<EscapeLaw<Scalar>, IntegratorState<Scalar>,
                                 IntegratorInput<Scalar>, EscapeGains<Scalar>> {
 public:
  using State = IntegratorState<Scalar>;  ///< (x1, x2, x3) of (3)
  using Input = IntegratorInput<Scalar>;  ///< (u1, u2)
  using Gains = EscapeGains<Scalar>;      ///< k_e, η_e, a_max, L

  /// @throws InvalidParameter if @p gains is invalid.
  using EscapeLaw::LawBase::LawBase;

  /// @brief The exit point p for @p x (both coordinates finite).
  UNICYCLE_CONTROL_INLINE static Eigen::Matrix<Scalar, 2, 1> exit_point(const Gains& gains,
                                                                        const State& x) noexcept {
    using std::abs;
    using std::min;
    using std::sqrt;
    // ρ capped where it would overflow; |x| is then far beyond anything a robot reaches.
    const Scalar big = sqrt(std::numeric_limits<Scalar>::max()) / Scalar(4);
    const Scalar rho = min(abs(x[2]) / gains.eta_exit, big);
    const Scalar a = min(rho / sqrt(Scalar(2)), gains.max_heading_change);
    const Scalar b = sqrt((rho - a) * (rho + a));
    const Scalar p2 = x[2] < Scalar(0) ? -b : b;
    // σ: the side reached by turning x̂ the way that shrinks |x3| (ẋ3 = x1 u2 − x2 u1); when x̂
    // points along ±p already, the nearer side.
    const Scalar turn = (x[0] * p2 - x[1] * a) * x[2];
    const Scalar sigma = turn > Scalar(0) ? Scalar(-1)
                         : turn < Scalar(0)
                             ? Scalar(1)
                             : (x[0] * a + x[1] * p2 < Scalar(0) ? Scalar(-1) : Scalar(1));
    return {sigma * a, sigma * p2};
  }

  /// @brief turn_to_goal_line() with η_e: the turn on the spot to the line through the goal.
  UNICYCLE_CONTROL_INLINE static Scalar turn_to_line(const Gains& gains, const State& x) noexcept {
    return turn_to_goal_line(x, gains.eta_exit);
  }

  /// @brief How far the robot's position is from the exit point's pose (θ = p1, x2 = p2, x3 as
  /// now) [m]: the driving that the plain escape needs at least.
  UNICYCLE_CONTROL_INLINE static Scalar exit_distance(const Gains& gains, const State& x) noexcept {
    using std::cos;
    using std::hypot;
    using std::sin;
    const Eigen::Matrix<Scalar, 2, 1> p = exit_point(gains, x);
    const Scalar z3 = (x[0] * x[1] - x[2]) / Scalar(2);
    const Scalar z3_exit = (p[0] * p[1] - x[2]) / Scalar(2);
    const Scalar dx =
        (p[1] * cos(p[0]) + z3_exit * sin(p[0])) - (x[1] * cos(x[0]) + z3 * sin(x[0]));
    const Scalar dy =
        (p[1] * sin(p[0]) - z3_exit * cos(p[0])) - (x[1] * sin(x[0]) - z3 * cos(x[0]));
    return hypot(dx, dy);
  }

  /// @brief The law with @p gains that the caller has validated.
  UNICYCLE_CONTROL_INLINE static Input evaluate(const Gains& gains, const State& x) noexcept {
    using std::abs;
    using std::sqrt;
    const Eigen::Matrix<Scalar, 2, 1> p = exit_point(gains, x);
    if (gains.turn_length > Scalar(0)) {
      const Scalar delta = turn_to_line(gains, x);
      if (delta != Scalar(0)) {
        if (abs(delta) * gains.turn_length <
            exit_distance(gains, x) + gains.turn_length * abs(p[0] - x[0])) {
          // ω = k_e Δ with v = u2 + z3 u1 = 0: u = ω (1, −z3).
          const Scalar z3 = (x[0] * x[1] - x[2]) / Scalar(2);
          const Scalar omega = gains.rate * delta;
          return Input(omega, -z3 * omega);
        }
      }
    }
    const Scalar r2 = x[0] * x[0] + x[1] * x[1];
    if (!(r2 >= std::numeric_limits<Scalar>::min())) {
      return Input(gains.rate * p[0], gains.rate * p[1]);  // on D∞: straight to p
    }
    const Scalar r = sqrt(r2);
    const Scalar rho = sqrt(p[0] * p[0] + p[1] * p[1]);
    // Radial: r grows to ρ. Across: towards p; σ makes x1 p2 − x2 p1 of the sign opposite to x3
    // (or 0), so ẋ3 = r β never grows |x3|.
    const Scalar alpha = gains.rate * (rho - r);
    const Scalar beta = gains.rate * (x[0] * p[1] - x[1] * p[0]) / r;
    return Input((alpha * x[0] - beta * x[1]) / r, (alpha * x[1] + beta * x[0]) / r);
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(FlooredInvariantGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(FlooredInvariantLaw);
UNICYCLE_CONTROL_SCALAR_ALIASES(EscapeGains);
UNICYCLE_CONTROL_SCALAR_ALIASES(EscapeLaw);

}  // namespace unicycle_control
