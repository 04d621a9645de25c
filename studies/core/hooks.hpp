// The scenarios' imperfections as run_sampled() hooks: Gaussian noise on the measured pose, and
// commands applied some control periods late. Model error is the study's choice of the plant's
// or the controller's m and I; saturation is uc::limit() in the actuator hook.
#pragma once

#include <cstddef>
#include <deque>
#include <random>

#include "core/starts.hpp"

namespace studies {

/// The measurement hook: the state with Gaussian noise of sigma_xy [m] on x and y and
/// sigma_theta [rad] on theta (drawn in that order from the generator given), the rest exact.
/// Draws nothing when both are 0, so a noise-free run leaves the generator as it was.
class PoseNoise {
 public:
  PoseNoise(std::mt19937_64& gen, double sigma_xy, double sigma_theta)
      : gen_(gen), sigma_xy_(sigma_xy), sigma_theta_(sigma_theta) {}

  template <typename State>
  State operator()(double /*t*/, const State& state) {
    State measured = state;
    if (sigma_xy_ > 0 || sigma_theta_ > 0) {
      measured[0] += sigma_xy_ * gauss_(gen_);
      measured[1] += sigma_xy_ * gauss_(gen_);
      measured[2] += sigma_theta_ * gauss_(gen_);
    }
    return measured;
  }

 private:
  std::mt19937_64& gen_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double sigma_xy_, sigma_theta_;
};

/// The actuator's delay: each command reaches the model @p periods control periods after it was
/// given (zero before the first arrives); 0 periods passes it straight on.
template <typename Input>
class Delay {
 public:
  explicit Delay(long periods) : pending_(static_cast<std::size_t>(periods), Input::Zero()) {}

  Input operator()(const Input& command) {
    pending_.push_back(command);
    const Input out = pending_.front();
    pending_.pop_front();
    return out;
  }

 private:
  std::deque<Input> pending_;
};

}  // namespace studies
