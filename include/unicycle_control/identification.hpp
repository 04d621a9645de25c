/// @file
/// @brief The dynamic model's m, I and friction (viscous and Coulomb) from a recorded
/// excitation, by least squares: what a user runs on a robot before tune_practical() asks for m
/// and I.
///
/// Each channel is the dynamic unicycle (1b) with viscous and Coulomb friction,
/// m v̇ = F − d_v v − c_v sgn(v) and I ω̇ = N − d_ω ω − c_ω sgn(ω), the command held between
/// samples (as a control loop holds it). Integrated over one sample interval [t_k, t_k+1] it is
/// linear in (1/m, d_v/m, c_v/m):
///   v_k+1 − v_k = (1/m) F_k Δt − (d_v/m) v̄ Δt − (c_v/m) sgn(v̄) Δt,  v̄ = ½ (v_k + v_k+1),
/// the integral of v by the trapezoid (exact to O((d_v/m Δt)²) relative; no derivative of a
/// noisy measurement is taken, and the intervals need not be equal). The Coulomb term is what a
/// caster, a gearbox or wheel scrub adds; left out, it is read partly as inertia. Only the
/// intervals where the speed reverses or sticks break the model. The residual is what the fit
/// leaves of v_k+1 − v_k: about √2 times the speed measurement's noise when the model fits.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "unicycle_control/detail/aliases.hpp"
#include "unicycle_control/detail/numeric.hpp"
#include "unicycle_control/detail/validation.hpp"
#include "unicycle_control/dynamic_model_params.hpp"
#include "unicycle_control/error.hpp"

namespace unicycle_control {

/// @brief A recorded excitation: at each sample time, the command applied from then until the
/// next sample and the measured body-frame speeds. All five of the same length (at least 4: three
/// intervals for each channel's three parameters), the times strictly increasing.
template <typename Scalar>
struct ExcitationRecord {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;  ///< one value per sample
  Vector time;                                              ///< t_k [s]
  Vector force;                                             ///< F_k [N], held over [t_k, t_k+1)
  Vector torque;                                            ///< N_k [N m], held over [t_k, t_k+1)
  Vector speed;                                             ///< measured v_k [m/s]
  Vector turn_rate;                                         ///< measured ω_k [rad/s]

  /// @throws InvalidParameter naming the first field of the wrong length, with a non-finite
  /// value, or (time) not strictly increasing.
  void validate() const {
    const Eigen::Index n = time.size();
    if (n < 4) {
      detail::reject("ExcitationRecord::time",
                     detail::Text("(").value(n).append(" samples)").c_str(),
                     "needs at least 4 samples: 3 intervals for the 3 parameters of a channel");
    }
    const auto check = [n](const char* field, const Vector& values) {
      if (values.size() != n) {
        detail::reject(
            field, detail::Text("(").value(values.size()).append(" samples)").c_str(),
            detail::Text("must have as many samples as time (").value(n).append(")").c_str());
      }
      for (Eigen::Index k = 0; k < n; ++k) {
        if (!detail::is_finite(values[k])) {
          detail::reject(field, detail::format_value(values[k]).c_str(),
                         detail::Text("must be finite (sample ").value(k).append(")").c_str());
        }
      }
    };
    check("ExcitationRecord::time", time);
    check("ExcitationRecord::force", force);
    check("ExcitationRecord::torque", torque);
    check("ExcitationRecord::speed", speed);
    check("ExcitationRecord::turn_rate", turn_rate);
    for (Eigen::Index k = 1; k < n; ++k) {
      if (!(time[k] > time[k - 1])) {
        detail::reject("ExcitationRecord::time", detail::format_value(time[k]).c_str(),
                       detail::Text("must be > the sample before it, ")
                           .value(time[k - 1])
                           .append(" (sample ")
                           .value(k)
                           .append(")")
                           .c_str());
      }
    }
  }
};

/// @brief One channel's fit: m v̇ = F − d v − c sgn(v) (or I ω̇ = N − d ω − c sgn(ω)).
template <typename Scalar>
struct ChannelFit {
  Scalar inertia = Scalar(0);   ///< m [kg] or I [kg m²]
  Scalar drag = Scalar(0);      ///< d [N s/m] or [N m s/rad]: may come out < 0 (a poor record)
  Scalar coulomb = Scalar(0);   ///< c [N] or [N m]: friction c sign(v)
  Scalar residual = Scalar(0);  ///< RMS of the fit's error in the speed's step [m/s or rad/s]
};

/// @brief The result of identify_dynamics(): both channels, and m and I as the model's.
template <typename Scalar>
struct DynamicsFit {
  ChannelFit<Scalar> linear;   ///< m, d_v, c_v and the residual in v
  ChannelFit<Scalar> angular;  ///< I, d_ω, c_ω and the residual in ω
  /// @brief m and I as DynamicModelParams, for tune_practical() or a controller.
  DynamicModelParams<Scalar> model() const {
    DynamicModelParams<Scalar> params;
    params.mass = linear.inertia;
    params.inertia = angular.inertia;
    return params;
  }
};

namespace detail {

// Least squares of Δv = a F Δt − b v̄ Δt − e sgn(v̄) Δt over the record's intervals; m = 1 / a,
// d = b / a, c = e / a. Columns scaled to unit norm: F Δt and v Δt differ by orders of magnitude.
template <typename Scalar>
ChannelFit<Scalar> fit_channel(const typename ExcitationRecord<Scalar>::Vector& time,
                               const typename ExcitationRecord<Scalar>::Vector& input,
                               const typename ExcitationRecord<Scalar>::Vector& speed,
                               const char* input_field) {
  using std::sqrt;
  const Eigen::Index intervals = time.size() - 1;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 3> regressors(intervals, 3);
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> steps(intervals);
  for (Eigen::Index k = 0; k < intervals; ++k) {
    const Scalar dt = time[k + 1] - time[k];
    const Scalar mean = (speed[k] + speed[k + 1]) / Scalar(2);
    regressors(k, 0) = input[k] * dt;
    regressors(k, 1) = -mean * dt;
    regressors(k, 2) = -(mean > Scalar(0) ? dt : mean < Scalar(0) ? -dt : Scalar(0));
    steps[k] = speed[k + 1] - speed[k];
  }
  Eigen::Matrix<Scalar, 3, 1> scale;
  for (int j = 0; j < 3; ++j) {
    const Scalar norm = regressors.col(j).norm();
    scale[j] = norm > Scalar(0) ? Scalar(1) / norm : Scalar(1);
  }
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 3> scaled = regressors * scale.asDiagonal();
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<Scalar, Eigen::Dynamic, 3>> qr(scaled);
  if (qr.rank() < 3) {
    detail::reject(input_field, "(the record)",
                   "does not excite the channel: the command and the speed it "
                   "produces must vary independently");
  }
  const Eigen::Matrix<Scalar, 3, 1> theta = scale.cwiseProduct(qr.solve(steps));
  if (!(theta[0] > Scalar(0))) {
    detail::reject(input_field, "(the record)",
                   detail::Text("gives a non-positive inertia (1 / inertia = ")
                       .value(theta[0])
                       .append("): the speed does not follow it")
                       .c_str());
  }
  ChannelFit<Scalar> fit;
  fit.inertia = Scalar(1) / theta[0];
  fit.drag = theta[1] / theta[0];
  fit.coulomb = theta[2] / theta[0];
  fit.residual = sqrt((steps - regressors * theta).squaredNorm() / Scalar(intervals));
  return fit;
}

}  // namespace detail

/// @brief m, I and the friction (viscous and Coulomb) of a robot from @p record, by least squares
/// per channel (the file's comment: the model, the integral form, the residual).
/// @param record the excitation: commands that vary (steps, a chirp) and the measured speeds
/// @throws InvalidParameter if the record is invalid (ExcitationRecord::validate()), a channel
/// is not excited (its command constant, say, or zero throughout), or a fit gives m or I ≤ 0.
template <typename Scalar>
DynamicsFit<Scalar> identify_dynamics(const ExcitationRecord<Scalar>& record) {
  record.validate();
  DynamicsFit<Scalar> fit;
  fit.linear = detail::fit_channel<Scalar>(record.time, record.force, record.speed,
                                           "ExcitationRecord::force");
  fit.angular = detail::fit_channel<Scalar>(record.time, record.torque, record.turn_rate,
                                            "ExcitationRecord::torque");
  return fit;
}

UNICYCLE_CONTROL_SCALAR_ALIASES(ExcitationRecord);
UNICYCLE_CONTROL_SCALAR_ALIASES(ChannelFit);
UNICYCLE_CONTROL_SCALAR_ALIASES(DynamicsFit);

}  // namespace unicycle_control
