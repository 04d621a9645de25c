// libFuzzer harness over the transforms, laws, controllers, limits and the control loop: any
// non-finite output for finite input inside the documented domain (|values| <= 1e6, headings
// within +-100 pi) traps. Built with clang -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt); the
// corpus in tests/fuzz/corpus is replayed by a ctest test built with the ordinary compiler.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../controller_list.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

// Reads the input as a stream of doubles; a short input is padded with zeros.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  // The next double, folded into the domain: finite, |x| <= limit (NaN/Inf inputs become 0,
  // larger values are scaled down by a power of two, which keeps tiny and subnormal values).
  double next(double limit = 1e6) {
    double v = 0;
    if (offset_ + sizeof v <= size_) {
      std::memcpy(&v, data_ + offset_, sizeof v);
      offset_ += sizeof v;
    } else {
      offset_ = size_;
    }
    if (!std::isfinite(v)) return 0.0;
    while (std::abs(v) > limit) v = std::ldexp(v, -64);
    return v;
  }

  std::uint8_t byte() { return offset_ < size_ ? data_[offset_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

template <typename V>
void require_finite(const V& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const double theta_limit = 100 * EIGEN_PI;
  uc::DynamicStated state;
  state << in.next(), in.next(), in.next(theta_limit), in.next(), in.next();
  const uc::Posed pose = state.head<3>();

  // Transforms and their inverses.
  const uc::IntegratorStated x = uc::to_integrator(pose);
  require_finite(x);
  require_finite(uc::pose_from_integrator(x));
  const uc::DoubleIntegratorStated rho = uc::to_double_integrator(state);
  require_finite(rho);
  require_finite(uc::state_from_double_integrator(rho));
  if (std::isnan(uc::singularity_measure(rho))) __builtin_trap();

  // Laws on arbitrary transformed states, in double and float.
  uc::DoubleIntegratorStated raw;
  raw << in.next(), in.next(), in.next(), in.next(), in.next();
  require_finite(uc::KinematicInvariantLawd{}(raw.head<3>()));
  require_finite(uc::KinematicSingularityLawd{}(raw.head<3>()));
  require_finite(uc::DynamicInvariantLawd{}(raw));
  require_finite(uc::DynamicSingularityLawd{}(raw));
  const uc::DoubleIntegratorStatef rawf = raw.cast<float>();
  require_finite(uc::KinematicInvariantLawf{}(rawf.head<3>()));
  require_finite(uc::DynamicInvariantLawf{}(rawf));

  // Robot-level controllers with a fuzzed eta_bar.
  uc::DynamicControllerParamsd dyn;
  dyn.eta_bar = 1e-3 + std::abs(in.next(100));
  const uc::DynamicControllerd dynamic(dyn);
  require_finite(dynamic(state));
  uc::VelocityTrackingParamsd trk;
  trk.controller.eta_bar = dyn.eta_bar;
  if (in.byte() % 2) trk.limits = uc::WrenchLimitsd{};
  const uc::TrackedKinematicControllerd tracked(trk);
  require_finite(tracked(state));
  require_finite(uc::KinematicControllerd(trk.controller)(pose));

  // Limits on any command, and the wheel maps.
  const uc::Wrenchd command(in.next(), in.next());
  const auto mode = in.byte() % 2 ? uc::LimitMode::kClamp : uc::LimitMode::kPreserveDirection;
  require_finite(uc::limit(command, uc::WrenchLimitsd{1 + std::abs(in.next(100)), 2, mode}));
  const uc::DifferentialDrived drive;
  require_finite(drive.achievable_wrench(command));
  require_finite(drive.achievable_velocity(uc::Velocityd(command.raw())));

  // Every controller of the contract list (tests/controller_list.hpp): compute, stop and a
  // control loop with the safety guard, on the fuzzed state.
  uc::DynamicStated other;
  for (int i = 0; i < 5; ++i) other[i] = raw[i];
  contract::for_each_controller<double>([&](auto entry) {
    using C = typename decltype(entry)::Controller;
    const C controller;
    const auto s = contract::state_for<C>(state);
    require_finite(controller(s));
    require_finite(controller.stop(s));
    uc::ControlLoopParamsd lp;
    lp.safety = uc::SafetyGuardd{};
    uc::ControlLoop<C> any(typename C::Params{}, lp);
    require_finite(any.update(0.0, s).command);
    require_finite(any.update(0.01, contract::state_for<C>(other)).command);
  });

  // The control loop over a few fuzzed measurements, towards a fuzzed goal.
  uc::ControlLoop<uc::DynamicControllerd> loop(dyn);
  loop.set_goal(uc::Posed(in.next(), in.next(), in.next(theta_limit)));
  for (int k = 0; k < 4; ++k) {
    uc::DynamicStated m;
    m << in.next(), in.next(), in.next(theta_limit), in.next(), in.next();
    require_finite(loop.update(0.01 * k, m).command);
  }
  return 0;
}
