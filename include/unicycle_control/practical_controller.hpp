/// @file
/// @brief The practical mode of the switched controllers, for limited, sampled robots: the
/// invariant-manifold law (6) converges, the bounded escape law (practical_laws.hpp) replaces the
/// singularity law (7), and the command is scaled into the robot's limits along its direction,
/// which keeps the path of the continuous-time closed loop (docs/derivations.md, section 10).
/// On the dynamic robot the same (v, ω) is tracked with the model's m and I.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/inline.hpp"
#include "unicycle_control/detail/power_form_maps.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/error.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/practical_laws.hpp"
#include "unicycle_control/singularity_measure.hpp"
#include "unicycle_control/state.hpp"
#include "unicycle_control/switched_controller.hpp"
#include "unicycle_control/transforms.hpp"
#include "unicycle_control/velocity_tracking.hpp"

namespace unicycle_control {

/// @brief Parameters of the practical kinematic controller. Defaults: what
/// tune_practical_kinematic() returns for |v| ≤ 1 m/s, |ω| ≤ 2 rad/s at 100 Hz
/// (practical_tuning.hpp).
template <typename Scalar>
struct PracticalKinematicParams {
  /// Gains of law (6) and its noise floor; k2 > 2 k1 bounds the turning of (x1, x2) on the way
  /// in (section 10).
  FlooredInvariantGains<Scalar> invariant;
  EscapeGains<Scalar> singularity;    ///< the singularity phase: the escape law's gains
  Scalar eta_bar = Scalar(4);         ///< η̄ [-], > escape's eta_exit: where law (6) may act
  Scalar eta_hysteresis = Scalar(2);  ///< h [-], ≥ 0: law (6) is left at |η| ≥ η̄ + h
  Scalar max_speed = Scalar(1);       ///< |v| bound [m/s], > 0
  Scalar max_turn_rate = Scalar(2);   ///< |ω| bound [rad/s], > 0

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    invariant.validate();
    singularity.validate();
    detail::require_positive("PracticalKinematicParams::eta_bar", eta_bar);
    detail::require_non_negative("PracticalKinematicParams::eta_hysteresis", eta_hysteresis);
    if (!(singularity.eta_exit < eta_bar)) {
      detail::reject(
          "EscapeGains::eta_exit", detail::format_value(singularity.eta_exit).c_str(),
          detail::Text("must be < PracticalKinematicParams::eta_bar = ").value(eta_bar).c_str());
    }
    detail::require_positive("PracticalKinematicParams::max_speed", max_speed);
    detail::require_positive("PracticalKinematicParams::max_turn_rate", max_turn_rate);
  }
};

namespace detail {

// (v, ω) of the practical kinematic law at z, scaled by one factor into the bounds.
template <typename Scalar>
UNICYCLE_CONTROL_INLINE Velocity<Scalar> practical_velocity(const PowerForm<Scalar>& z,
                                                            const IntegratorInput<Scalar>& u,
                                                            const Scalar& max_speed,
                                                            const Scalar& max_turn_rate) noexcept {
  return limit_pair(Eigen::Matrix<Scalar, 2, 1>(velocity_from_integrator_input(z, u)), max_speed,
                    max_turn_rate, LimitMode::kPreserveDirection);
}

// θ itself (wrapped, as the loop passes it) when driving first or if it starts in the invariant
// region (|η| < η̄); else θ ∓ 2π (towards zero) if that starts in it and |θ ∓ 2π| ≤ 3π/2 (at most
// three quarters of a turn more); θ otherwise. x2 does not depend on the 2π, x1 = θ ∓ 2π and
// x3 = −2 z3 + x1 x2 do: a robot facing away from the goal's heading often starts inside the
// invariant region by turning the other way round. Driving first turns on the spot to the line
// through the goal instead, and θ ∓ 2π would make the final turn the long way round (section 10).
template <typename Scalar>
Scalar practical_start_heading(const Pose<Scalar>& pose, const Scalar& eta_bar,
                               bool drive_first) noexcept {
  using std::abs;
  const Scalar theta = pose[state_index::kTheta];
  if (drive_first || abs(singularity_measure(to_integrator(pose))) < eta_bar) return theta;
  const auto turn = Scalar(2 * EIGEN_PI);
  Pose<Scalar> other = pose;
  other[state_index::kTheta] = theta > Scalar(0) ? theta - turn : theta + turn;
  if (!(abs(other[state_index::kTheta]) <= Scalar(3 * EIGEN_PI / 2))) return theta;
  return abs(singularity_measure(to_integrator(other))) < eta_bar ? other[state_index::kTheta]
                                                                  : theta;
}

// What the two practical Specs share: the integrator coordinates (3) of the pose, the floored law
// (6) and the escape law, the floored η switch and the start heading. Spec::switched(params) is
// where each keeps its PracticalKinematicParams.
template <typename Spec, typename Scalar>
struct PracticalSpecCommon {
  using Coordinates = IntegratorState<Scalar>;
  using InvariantLaw = FlooredInvariantLaw<Scalar>;
  using SingularityLaw = EscapeLaw<Scalar>;

  template <typename State>
  UNICYCLE_CONTROL_INLINE static Coordinates coordinates(const PowerForm<Scalar>& z,
                                                         const State& /*state*/) noexcept {
    return integrator_from_power_form(z);
  }

  template <typename Params>
  UNICYCLE_CONTROL_INLINE static Law select_law(const Coordinates& x, const Scalar& threshold,
                                                const Params& params) noexcept {
    return select_law_floored(x, threshold, Spec::switched(params).invariant.noise_floor);
  }

  template <typename State, typename Params>
  static Scalar start_heading(const State& state, const Params& params) noexcept {
    return practical_start_heading(Pose<Scalar>(state.template head<3>()),
                                   Spec::switched(params).eta_bar,
                                   Spec::switched(params).invariant.drive_first);
  }
};

}  // namespace detail

/// @brief The kinematic unicycle (1a) under the practical mode: x from (3), laws (6) and the
/// escape law, (v, ω) from the inverse input transform of (4), scaled into the bounds.
template <typename ScalarType>
struct PracticalKinematicControllerSpec
    : detail::PracticalSpecCommon<PracticalKinematicControllerSpec<ScalarType>, ScalarType> {
  using Scalar = ScalarType;       ///< float or double
  using State = Pose<Scalar>;      ///< (x, y, θ)
  using Input = Velocity<Scalar>;  ///< (v, ω)
  using Params =
      PracticalKinematicParams<Scalar>;  ///< the floored (6), the escape, η̄ and the bounds
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = VelocityLimits<Scalar>;
  // Coordinates, InvariantLaw, SingularityLaw, coordinates(), select_law() (the η switch with
  // the noise floor) and start_heading() (θ, or θ ∓ 2π where that starts in the invariant
  // region and θ does not) come from the common base.

  /// @brief Where the gains, η̄ and hysteresis are: the parameters themselves.
  static const Params& switched(const Params& params) noexcept { return params; }
  /// @brief As switched(const Params&), to set them.
  static Params& switched(Params& params) noexcept { return params; }

  /// @brief The robot input for the laws' output @p u at @p z.

  UNICYCLE_CONTROL_INLINE static Input input(const PowerForm<Scalar>& z, const State& /*pose*/,
                                             const IntegratorInput<Scalar>& u,
                                             const Params& params) noexcept {
    return detail::practical_velocity(z, u, params.max_speed, params.max_turn_rate);
  }

  /// @brief Standing still.
  static Input stop(const State& /*pose*/, const Params& /*params*/) noexcept {
    return Input::Zero();
  }

  /// @brief The pose itself: a kinematic robot stops where it is.
  static State stopping_state(const State& pose, const Params& /*params*/) noexcept { return pose; }
};

/// @brief Practical kinematic controller: bounded manoeuvres within |v|, |ω| bounds.
template <typename Scalar>
class PracticalKinematicController
    : public SwitchedController<PracticalKinematicControllerSpec<Scalar>> {
 public:
  using SwitchedController<PracticalKinematicControllerSpec<Scalar>>::SwitchedController;
};

/// @brief Parameters of the practical dynamic controller: the practical kinematic law's (v, ω)
/// as the reference, tracked with the controller's estimate of m and I. Defaults: what
/// tune_practical_dynamic() returns for Table 1's m, I, |F|, |N| ≤ 20, at 100 Hz.
template <typename Scalar>
struct PracticalDynamicParams {
  /// The reference: its gains, η̄ and the bounds on the reference (v, ω).
  PracticalKinematicParams<Scalar> kinematic;
  DynamicModelParams<Scalar> model;     ///< the controller's m [kg] and I [kg m²]
  Scalar speed_bandwidth = Scalar(10);  ///< b_v [1/s], > 0: F = m b_v (v_ref − v)
  Scalar turn_bandwidth = Scalar(10);   ///< b_ω [1/s], > 0: N = I b_ω (ω_ref − ω)
  Scalar max_force = Scalar(20);        ///< |F| bound [N], > 0 (clamped)
  Scalar max_torque = Scalar(20);       ///< |N| bound [N m], > 0 (clamped)
  /// β [-], in (0, 1]: the reference speed and turn rate are kept low enough to stop at the goal
  /// with β |F|/m and β |N|/I.
  Scalar braking_fraction = Scalar(0.5);
  /// ε [-], in (0, 1]: moving away from the goal, the reference speed is kept low enough to stop
  /// within ε max(d, 1 m) with β |F|/m, d the distance to the goal: the share of the excursion
  /// left to braking (the tracking lag takes the rest).
  Scalar outward_fraction = Scalar(0.05);
  /// b_d [1/s], ≥ 0: the bandwidth of the disturbance observer, which estimates the force and
  /// torque the robot loses to what the model leaves out (friction, drag, a slope, motor
  /// losses), d̂ = F − m v̇ low-passed at b_d, and adds it to the tracking, so the robot tracks
  /// as the model it was derived on does and the practical mode's guarantees carry over
  /// (docs/mujoco.md). The estimate is run state: ControlLoop keeps it
  /// (PracticalDynamicController::observe()). 0 (default): off, proportional tracking alone.
  Scalar disturbance_bandwidth = Scalar(0);

  /// @throws InvalidParameter naming the first invalid field.
  void validate() const {
    kinematic.validate();
    model.validate();
    detail::require_positive("PracticalDynamicParams::speed_bandwidth", speed_bandwidth);
    detail::require_positive("PracticalDynamicParams::turn_bandwidth", turn_bandwidth);
    detail::require_positive("PracticalDynamicParams::max_force", max_force);
    detail::require_positive("PracticalDynamicParams::max_torque", max_torque);
    detail::require_positive("PracticalDynamicParams::braking_fraction", braking_fraction);
    if (!(braking_fraction <= Scalar(1))) {
      detail::reject("PracticalDynamicParams::braking_fraction",
                     detail::format_value(braking_fraction).c_str(), "must be <= 1");
    }
    detail::require_positive("PracticalDynamicParams::outward_fraction", outward_fraction);
    if (!(outward_fraction <= Scalar(1))) {
      detail::reject("PracticalDynamicParams::outward_fraction",
                     detail::format_value(outward_fraction).c_str(), "must be <= 1");
    }
    detail::require_non_negative("PracticalDynamicParams::disturbance_bandwidth",
                                 disturbance_bandwidth);
  }
};

/// @brief The dynamic unicycle (1b) under the practical mode: the practical kinematic command
/// on the pose, tracked by F = m b_v (v_ref − v), N = I b_ω (ω_ref − ω), clamped.
template <typename ScalarType>
struct PracticalDynamicControllerSpec
    : detail::PracticalSpecCommon<PracticalDynamicControllerSpec<ScalarType>, ScalarType> {
  using Scalar = ScalarType;           ///< float or double
  using State = DynamicState<Scalar>;  ///< (x, y, θ, v, ω)
  using Input = Wrench<Scalar>;        ///< (F, N)
  using Params =
      PracticalDynamicParams<Scalar>;  ///< the kinematic reference's, m, I, bandwidths, bounds
  /// @brief The input bounds a ControlLoop may apply.
  using Limits = WrenchLimits<Scalar>;
  // Coordinates, the laws, coordinates(), select_law() and start_heading() (on the pose): as
  // the kinematic spec's, from the common base.

  /// @brief Where the gains, η̄ and hysteresis are: the reference's parameters.
  static const PracticalKinematicParams<Scalar>& switched(const Params& params) noexcept {
    return params.kinematic;
  }
  /// @brief As switched(const Params&), to set them.
  static PracticalKinematicParams<Scalar>& switched(Params& params) noexcept {
    return params.kinematic;
  }

  /// @brief The robot input for the laws' output @p u at @p z: reference(), tracked with no
  /// disturbance estimate.
  UNICYCLE_CONTROL_INLINE static Input input(const PowerForm<Scalar>& z, const State& state,
                                             const IntegratorInput<Scalar>& u,
                                             const Params& params) noexcept {
    return track(state, reference(z, state, u, params), Input::Zero(), params);
  }

  /// @brief The (v_ref, ω_ref) input() tracks: the laws' (v, ω) for @p u at @p z, scaled along
  /// its direction into bounds that can still be braked.
  UNICYCLE_CONTROL_INLINE static Velocity<Scalar> reference(const PowerForm<Scalar>& z,
                                                            const State& /*state*/,
                                                            const IntegratorInput<Scalar>& u,
                                                            const Params& params) noexcept {
    using std::abs;
    using std::min;
    using std::sqrt;
    // Bounds that can still be braked to zero at the goal with a fraction of |F|/m, |N|/I:
    // |v| ≤ √(2 a d) while v closes the distance d (v z2 < 0), √(2 a ε max(d, 1 m)) while it
    // opens it; |ω| ≤ √(2 α |θ|) while ω turns towards the goal's heading (ω θ < 0), the cap
    // otherwise. Neither is 0 where the robot must leave the goal's heading or position (from
    // D∞, say, where θ = 0). The scaling keeps the path (section 10).
    const Velocity<Scalar> wanted = detail::velocity_from_integrator_input(z, u);
    const Scalar distance = sqrt(z[1] * z[1] + z[2] * z[2]);
    const Scalar a = params.braking_fraction * params.max_force / params.model.mass;
    const Scalar alpha = params.braking_fraction * params.max_torque / params.model.inertia;
    const bool closing = wanted[input_index::kLinear] * z[1] < Scalar(0);
    const bool turning_back = wanted[input_index::kAngular] * z[0] < Scalar(0);
    // Moving away, low enough to stop within ε max(d, 1 m): the excursion's braking share.
    const Scalar room =
        closing ? distance
                : params.outward_fraction * (distance > Scalar(1) ? distance : Scalar(1));
    const Scalar speed = min(params.kinematic.max_speed, sqrt(Scalar(2) * a * room));
    const Scalar turn =
        turning_back ? min(params.kinematic.max_turn_rate, sqrt(Scalar(2) * alpha * abs(z[0])))
                     : params.kinematic.max_turn_rate;
    const auto positive = [](const Scalar& bound) {
      return bound > Scalar(0) ? bound : std::numeric_limits<Scalar>::min();
    };
    return detail::limit_pair(Eigen::Matrix<Scalar, 2, 1>(wanted), positive(speed), positive(turn),
                              LimitMode::kPreserveDirection);
  }

  /// @brief The tracking of @p reference with the disturbance estimate @p disturbance (F_d,
  /// N_d) fed forward: F = m b_v (v_ref − v) + F_d, N = I b_ω (ω_ref − ω) + N_d, clamped to
  /// |F|, |N|.
  UNICYCLE_CONTROL_INLINE static Input track(const State& state, const Velocity<Scalar>& reference,
                                             const Input& disturbance,
                                             const Params& params) noexcept {
    return detail::limit_pair(
        Eigen::Matrix<Scalar, 2, 1>(proportional(state, reference, params) + disturbance),
        params.max_force, params.max_torque, LimitMode::kClamp);
  }

  /// @brief Braking to rest: the tracking of (v, ω) = 0.
  static Input stop(const State& state, const Params& params) noexcept {
    return track(state, Velocity<Scalar>::Zero(), Input::Zero(), params);
  }

  /// @brief Where stop() brings the robot to rest, by the controller's model: the braking
  /// distance along the heading and the braking turn added to the pose, (v, ω) kept (straight
  /// braking: the path's bend while it turns is left out, small at the goal latch's speeds,
  /// |Δθ| ≤ 0.002 rad there even at N/I = 0.2 rad/s²). Braking is
  /// a = min(b |v|, |F|/m) (clamped, then exponential): |v| / b if b |v| ≤ |F|/m, else
  /// (v² − (A/b)²) / (2A) + A / b² with A = |F|/m; the same in ω with b_ω and |N|/I.
  static State stopping_state(const State& state, const Params& params) noexcept {
    using std::cos;
    using std::sin;
    const Scalar s = braking_distance(state[state_index::kV], params.speed_bandwidth,
                                      params.max_force / params.model.mass);
    const Scalar turn = braking_distance(state[state_index::kOmega], params.turn_bandwidth,
                                         params.max_torque / params.model.inertia);
    State rest = state;
    const Scalar theta = state[state_index::kTheta];
    rest[state_index::kX] += s * cos(theta);
    rest[state_index::kY] += s * sin(theta);
    rest[state_index::kTheta] += turn;
    return rest;
  }

  /// @brief The signed distance a speed @p speed covers while tracked to 0 at bandwidth @p b
  /// with the deceleration clamped at @p a_max (stopping_state()'s, per channel).
  static Scalar braking_distance(const Scalar& speed, const Scalar& b,
                                 const Scalar& a_max) noexcept {
    using std::abs;
    const Scalar magnitude = abs(speed), knee = a_max / b;  // below knee: exponential decay
    const Scalar distance =
        magnitude <= knee
            ? magnitude / b
            : (magnitude - knee) * (magnitude + knee) / (Scalar(2) * a_max) + knee / b;
    return speed < Scalar(0) ? -distance : distance;
  }

 private:
  // F = m b_v (v_ref − v), N = I b_ω (ω_ref − ω), unclamped.
  UNICYCLE_CONTROL_INLINE static Input proportional(const State& state,
                                                    const Velocity<Scalar>& reference,
                                                    const Params& params) noexcept {
    VelocityFeedbackGains<Scalar> gains;
    gains.force_gain = params.model.mass * params.speed_bandwidth;
    gains.torque_gain = params.model.inertia * params.turn_bandwidth;
    return track_velocity(state, reference, gains);
  }
};

/// @brief What the practical dynamic controller's disturbance observer keeps between updates
/// (PracticalDynamicController::observe()).
template <typename Scalar>
struct DisturbanceEstimate {
  /// d̂ = (F_d, N_d) [N, N m]: what the robot's force and torque lose to what the model leaves
  /// out, m v̇ = F − F_d, I ω̇ = N − N_d (friction and drag oppose the motion: F_d v > 0).
  Wrench<Scalar> wrench = Wrench<Scalar>::Zero();
  Velocity<Scalar> speed = Velocity<Scalar>::Zero();  ///< (v, ω) at the last update
  Wrench<Scalar> command = Wrench<Scalar>::Zero();    ///< the (F, N) held since; the caller's
  bool primed = false;  ///< whether speed and command are a last update's
};

/// @brief Practical dynamic controller: the practical kinematic command, tracked in force and
/// torque within |F|, |N| bounds.
///
/// Its compute() is stateless and proportional. With disturbance_bandwidth > 0, ControlLoop
/// runs it in steps each period, which a loop of one's own can call too: reference() (the law
/// and (v_ref, ω_ref)), observe() (the disturbance estimate, run state the caller keeps),
/// track() with the estimate, then the command stored in the estimate.
template <typename Scalar>
class PracticalDynamicController
    : public SwitchedController<PracticalDynamicControllerSpec<Scalar>> {
  using Base = SwitchedController<PracticalDynamicControllerSpec<Scalar>>;
  using Spec = PracticalDynamicControllerSpec<Scalar>;

 public:
  using Base::Base;
  using typename Base::Input;
  using typename Base::State;
  /// @brief The run state of the disturbance observer.
  using Disturbance = DisturbanceEstimate<Scalar>;

  /// @brief The law the memoryless rule selects at @p state and the (v_ref, ω_ref) compute()
  /// tracks.
  UNICYCLE_CONTROL_INLINE ControlOutput<Velocity<Scalar>> reference(
      const State& state) const noexcept {
    return this->compute_mapped(state, nullptr, reference_map());
  }
  /// @brief As reference(state), with the hysteresis after the law @p previous.
  UNICYCLE_CONTROL_INLINE ControlOutput<Velocity<Scalar>> reference(const State& state,
                                                                    Law previous) const noexcept {
    return this->compute_mapped(state, &previous, reference_map());
  }
  /// @brief (F, N) tracking @p reference from @p state with the disturbance @p disturbance
  /// (F_d, N_d) fed forward, clamped to |F|, |N| (compute()'s input when it is zero).
  UNICYCLE_CONTROL_INLINE Input track(const State& state, const Velocity<Scalar>& reference,
                                      const Wrench<Scalar>& disturbance) const noexcept {
    return Spec::track(state, reference, disturbance, this->params());
  }
  /// @brief The estimate @p estimate after the update at @p state, @p dt [s] after the last:
  /// each channel's d̂ moves towards what the held command and the speed change measure,
  /// F − m Δv / dt (N − I Δω / dt), by 1 − e^(−b_d dt), within |F| (|N|); the speed is
  /// recorded. Unprimed (the first update), or with dt ≤ 0 or b_d = 0, d̂ is kept.
  Disturbance observe(const Disturbance& estimate, const State& state,
                      const Scalar& dt) const noexcept {
    using std::expm1;
    using std::max;
    using std::min;
    const auto& p = this->params();
    Disturbance next = estimate;
    const Velocity<Scalar> speed(state[state_index::kV], state[state_index::kOmega]);
    if (estimate.primed && dt > Scalar(0) && p.disturbance_bandwidth > Scalar(0)) {
      const Scalar gain = -expm1(-p.disturbance_bandwidth * dt);  // 1 − e^(−b_d dt)
      const Scalar inertia[2] = {p.model.mass, p.model.inertia};
      const Scalar bound[2] = {p.max_force, p.max_torque};
      for (int i = 0; i < 2; ++i) {
        const Scalar measured =
            estimate.command[i] - inertia[i] * (speed[i] - estimate.speed[i]) / dt;
        const Scalar moved = estimate.wrench[i] + gain * (measured - estimate.wrench[i]);
        next.wrench[i] = min(bound[i], max(-bound[i], moved));
      }
    }
    next.speed = speed;
    next.primed = true;
    return next;
  }
  /// @brief stopping_state() with the friction @p disturbance says the robot brakes against:
  /// a channel whose d̂ opposes its speed brakes by m v̇ = −m b v − f sign v, f = |d̂|, and stops
  /// in (|v| − c ln(1 + |v| / c)) / b, c = f / (m b), not |v| / b (where b |v| ≤ |F|/m, as at
  /// the goal latch; beyond, the frictionless distance, longer). So the goal latch's stop ends
  /// where it judged, not short of it.
  State stopping_state(const State& state, const Wrench<Scalar>& disturbance) const noexcept {
    using std::cos;
    using std::sin;
    const auto& p = this->params();
    const Scalar s = braking_distance(state[state_index::kV], disturbance[input_index::kLinear],
                                      p.model.mass, p.speed_bandwidth, p.max_force / p.model.mass);
    const Scalar turn =
        braking_distance(state[state_index::kOmega], disturbance[input_index::kAngular],
                         p.model.inertia, p.turn_bandwidth, p.max_torque / p.model.inertia);
    State rest = state;
    const Scalar theta = state[state_index::kTheta];
    rest[state_index::kX] += s * cos(theta);
    rest[state_index::kY] += s * sin(theta);
    rest[state_index::kTheta] += turn;
    return rest;
  }
  using Base::stopping_state;

 private:
  // The signed distance @p speed brakes over at bandwidth @p b, deceleration bound @p a_max,
  // against the friction @p disturbance estimates on a body of inertia @p mass: Coulomb where
  // b |v| ≤ a_max, Spec's frictionless distance elsewhere and without friction.
  static Scalar braking_distance(const Scalar& speed, const Scalar& disturbance, const Scalar& mass,
                                 const Scalar& b, const Scalar& a_max) noexcept {
    using std::abs;
    using std::log1p;
    const Scalar magnitude = abs(speed);
    const Scalar friction = disturbance * speed > Scalar(0) ? abs(disturbance) : Scalar(0);
    if (!(friction > Scalar(0)) || b * magnitude > a_max) {
      return Spec::braking_distance(speed, b, a_max);
    }
    const Scalar c = friction / (mass * b);  // the speed error that balances it [m/s]
    const Scalar distance = (magnitude - c * log1p(magnitude / c)) / b;
    return speed < Scalar(0) ? -distance : distance;
  }

  UNICYCLE_CONTROL_INLINE auto reference_map() const noexcept {
    return
        [this](const PowerForm<Scalar>& z, const State& state, const IntegratorInput<Scalar>& u) {
          return Spec::reference(z, state, u, this->params());
        };
  }
};

UNICYCLE_CONTROL_SCALAR_ALIASES(DisturbanceEstimate);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalKinematicParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalKinematicControllerSpec);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalKinematicController);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalDynamicParams);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalDynamicControllerSpec);
UNICYCLE_CONTROL_SCALAR_ALIASES(PracticalDynamicController);

}  // namespace unicycle_control
