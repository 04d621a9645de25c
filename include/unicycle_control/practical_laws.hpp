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

  /// @throws InvalidParameter if k1, k2 or η_f is non-finite or not positive, or r_f negative.
  void validate() const {
    detail::require_positive("FlooredInvariantGains::k1", k1);
    detail::require_positive("FlooredInvariantGains::k2", k2);
    detail::require_non_negative("FlooredInvariantGains::noise_floor", noise_floor);
    detail::require_positive("FlooredInvariantGains::floor_eta", floor_eta);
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
    if (!(floor2 >= std::numeric_limits<Scalar>::min())) {
      return KinematicInvariantLaw<Scalar>::evaluate({gains.k1, gains.k2}, x);
    }
    const Scalar r2 = x[0] * x[0] + x[1] * x[1];
    const Scalar denominator = r2 + floor2;
    const Scalar t1 = x[2] * (x[0] / denominator);  // |x_i| / (r² + r_f²) ≤ 1 / (2 r_f)
    const Scalar t2 = x[2] * (x[1] / denominator);
    Input u(-gains.k1 * x[0] + gains.k2 * t2, -gains.k1 * x[1] - gains.k2 * t1);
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

  /// @brief The heading change Δ that turns the robot on the spot to a heading along the line
  /// through the goal with |η| < η_e there, the smaller of the two (facing the goal or facing
  /// away); 0 when neither qualifies or the robot is at the goal's position.
  UNICYCLE_CONTROL_INLINE static Scalar turn_to_line(const Gains& gains, const State& x) noexcept {
    using std::abs;
    using std::atan2;
    using std::cos;
    using std::hypot;
    using std::sin;
    using std::sqrt;
    // The pose of x (θ as the law sees it): z3 = (x1 x2 − x3) / 2, (x, y) from (z2, z3).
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
      const Scalar x1 = theta + delta;  // there z3 = 0, x2 = ±d, x3 = x1 x2: |η| = |x1| d / r
      const Scalar eta = abs(x1) * (d / hypot(x1, d));  // hypot > 0: d > 0, no underflow
      if (eta < gains.eta_exit && (best == Scalar(0) || abs(delta) < abs(best))) best = delta;
    }
    return best;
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
