// Finite in, finite out: a seeded sweep of well over 10^6 states per law and per controller (every
// controller of tests/controller_list.hpp, and its control loop), a
// third of them on or near x1 = x2 = 0 (exact zeros, -0.0, subnormals, 1e-300), magnitudes up to
// 1e6 and headings up to +-100 pi, in float and double. Every output must be finite and no
// FE_INVALID, FE_DIVBYZERO or FE_OVERFLOW may be raised. Its own executable: it reads the
// floating-point environment, which nothing else in the process may disturb.
#include <catch2/catch.hpp>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "controller_list.hpp"
#include "unicycle_control/unicycle_control.hpp"

using namespace unicycle_control;

namespace {

constexpr std::uint64_t kSeed = 20071029;  // the paper's conference date
constexpr long kStatesPerCase = 1'000'000;
constexpr int kTraps = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// Values of a coordinate drawn on or near zero, or anywhere up to 1e6 in magnitude.
template <typename S>
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : gen_(seed) {}

  S near_zero() {
    const S tiny = std::numeric_limits<S>::denorm_min();
    const S min_normal = std::numeric_limits<S>::min();
    const S very_small = std::is_same_v<S, float> ? S(1e-40) : S(1e-300);  // subnormal / 1e-300
    const S choices[] = {S(0),        S(-0.0),    tiny,        -tiny,    min_normal,
                         -min_normal, very_small, -very_small, S(1e-20), S(-1e-12)};
    const S pick = choices[pick_(gen_) % 10];
    return pick;
  }

  S anywhere() {
    const S magnitude = S(std::pow(10.0, exponent_(gen_)));  // 1e-6 .. 1e6
    return sign_(gen_) ? magnitude : -magnitude;
  }

  S heading() { return S(angle_(gen_)); }

  // A coordinate that is near zero with probability 1/3.
  S coordinate(bool near) { return near ? near_zero() : anywhere(); }
  bool one_in_three() { return pick_(gen_) % 3 == 0; }

 private:
  std::mt19937_64 gen_;
  std::uniform_int_distribution<int> pick_{0, 1 << 20};
  std::uniform_real_distribution<double> exponent_{-6.0, 6.0};
  std::bernoulli_distribution sign_{0.5};
  std::uniform_real_distribution<double> angle_{static_cast<double>(-100 * EIGEN_PI),
                                                static_cast<double>(100 * EIGEN_PI)};
};

struct Tally {
  long evaluated = 0;
  long near_singular = 0;
  long non_finite = 0;
  int exceptions = 0;
};

template <typename S>
const char* type_name() {
  return std::is_same_v<S, float> ? "float" : "double";
}

template <typename F>
Tally sweep(const std::string& name, F&& one_state) {
  Tally tally;
  std::feclearexcept(FE_ALL_EXCEPT);
  for (long i = 0; i < kStatesPerCase; ++i) one_state(tally);
  tally.exceptions = std::fetestexcept(kTraps);
  std::cout << name << ": " << tally.evaluated << " states (" << tally.near_singular
            << " on or near x1 = x2 = 0), " << tally.non_finite << " non-finite outputs, "
            << "FE flags 0x" << std::hex << tally.exceptions << std::dec << ", seed " << kSeed
            << "\n";
  return tally;
}

void require_clean(const Tally& t) {
  CHECK(t.near_singular * 4 >= t.evaluated);  // at least a quarter
  CHECK(t.non_finite == 0);
  CHECK((t.exceptions & FE_INVALID) == 0);
  CHECK((t.exceptions & FE_DIVBYZERO) == 0);
  CHECK((t.exceptions & FE_OVERFLOW) == 0);
}

template <typename V>
bool finite(const V& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (!detail::is_finite(v[i])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the floating-point flag check sees a division by zero and an overflow", "[finite]") {
  // Positive control: the same fetestexcept() reading catches what the sweeps must not do.
  // log(0) and exp(1000) raise the flags through libm, not through a division UBSan would stop.
  std::feclearexcept(FE_ALL_EXCEPT);
  volatile double zero = 0.0, thousand = 1000.0;
  volatile double q = std::log(zero);
  volatile double p = std::exp(thousand);
  CHECK(std::fetestexcept(FE_DIVBYZERO) != 0);
  CHECK(std::fetestexcept(FE_OVERFLOW) != 0);
  CHECK(!finite(Eigen::Vector2d(q, p)));
}

TEMPLATE_TEST_CASE("singularity measure is infinite without an overflow where x3 over r overflows",
                   "[finite]", float, double) {
  // Beyond the sweep's magnitudes: r² still normal but |x3| / r past the largest finite value.
  // The quotient would be ±inf too, but raising FE_OVERFLOW; the measure tests before dividing.
  using S = TestType;
  const S max = std::numeric_limits<S>::max();
  volatile S tiny_v = std::is_same_v<S, float> ? S(1e-15) : S(1e-150);  // r² normal
  volatile S huge_v = max / S(4);
  const S tiny = tiny_v, huge = huge_v;  // read at run time: nothing folded at compile time
  std::feclearexcept(FE_ALL_EXCEPT);
  const S up = singularity_measure(Eigen::Matrix<S, 3, 1>(tiny, S(0), huge));
  const S down = singularity_measure(Eigen::Matrix<S, 3, 1>(S(0), -tiny, -huge));
  const int raised = std::fetestexcept(kTraps);
  CHECK(up == std::numeric_limits<S>::infinity());
  CHECK(down == -std::numeric_limits<S>::infinity());
  CHECK((raised & FE_OVERFLOW) == 0);
  CHECK(raised == 0);
}

TEST_CASE("static pose filter refuses a vanishing sigma and reports none without dividing by 0",
          "[finite]") {
  // sigma = 1e-200 squares to 0: refused before 1 / sigma² is formed; before any measurement the
  // estimate's sigma is +inf, returned, not computed as 1 / sqrt(0).
  volatile double vanishing_v = 1e-200;
  const double vanishing = vanishing_v;
  std::feclearexcept(FE_ALL_EXCEPT);
  StaticPoseFilterd filter;
  const double none = filter.position_sigma() + filter.heading_sigma();
  const auto result = filter.update(Posed(0, 0, 0), vanishing, 0.01);
  const int raised = std::fetestexcept(kTraps);
  CHECK(none == std::numeric_limits<double>::infinity());
  CHECK(result == StaticPoseFilterd::Result::kRejected);
  CHECK((raised & FE_DIVBYZERO) == 0);
  CHECK(raised == 0);
}

TEMPLATE_TEST_CASE("laws are finite for a million states each", "[finite]", float, double) {
  using S = TestType;
  const KinematicInvariantLaw<S> kin_inv;
  const KinematicSingularityLaw<S> kin_sing;
  const DynamicInvariantLaw<S> dyn_inv;
  const DynamicSingularityLaw<S> dyn_sing;
  Sampler<S> s(kSeed);
  const auto x_state = [&](Tally& t) {
    const bool near = s.one_in_three();
    t.near_singular += near ? 1 : 0;
    ++t.evaluated;
    // x3 is near zero too one time in three: the origin and its neighbourhood are covered.
    return IntegratorState<S>(s.coordinate(near), s.coordinate(near),
                              s.coordinate(s.one_in_three()));
  };
  const auto rho_state = [&](Tally& t) {
    DoubleIntegratorState<S> rho;
    rho << x_state(t), s.anywhere(), s.anywhere();
    return rho;
  };
  const std::string type = std::string(" [") + type_name<S>() + "]";
  require_clean(
      sweep("law (6)" + type, [&](Tally& t) { t.non_finite += !finite(kin_inv(x_state(t))); }));
  require_clean(
      sweep("law (7)" + type, [&](Tally& t) { t.non_finite += !finite(kin_sing(x_state(t))); }));
  require_clean(
      sweep("law (8)", [&](Tally& t) { t.non_finite += !finite(dyn_inv(rho_state(t))); }));
  require_clean(
      sweep("law (9)", [&](Tally& t) { t.non_finite += !finite(dyn_sing(rho_state(t))); }));
  require_clean(sweep("eta" + type, [&](Tally& t) {
    const S eta = singularity_measure(x_state(t));
    t.non_finite += eta == eta ? 0 : 1;  // eta may be +-inf on D-infinity, never NaN
  }));
}

TEMPLATE_TEST_CASE("every controller and its loop are finite for a million states each", "[finite]",
                   float, double) {
  // Every controller of the contract list (tests/controller_list.hpp), as compute() and as a
  // ControlLoop's update().
  using S = TestType;
  Sampler<S> s(kSeed + 1);
  // Poses on the singular set: theta ~ 0 and z2 = x cos(theta) + y sin(theta) ~ 0, i.e. x ~ 0.
  const auto pose = [&](Tally& t) {
    const bool near = s.one_in_three();
    t.near_singular += near ? 1 : 0;
    ++t.evaluated;
    return Pose<S>(s.coordinate(near), s.coordinate(false), near ? s.near_zero() : s.heading());
  };
  const auto state = [&](Tally& t) {
    DynamicState<S> x;
    x << pose(t), s.coordinate(s.one_in_three()), s.coordinate(s.one_in_three());
    return x;
  };
  const std::string type = std::string(" [") + type_name<S>() + "]";
  int covered = 0;
  contract::for_each_controller<S>([&](auto entry) {
    using C = typename decltype(entry)::Controller;
    const C controller;
    require_clean(sweep(std::string(entry.name) + " controller" + type, [&](Tally& t) {
      t.non_finite += !finite(controller(contract::state_for<C>(state(t))));
    }));
    ControlLoop<C> loop;
    long k = 0;
    require_clean(sweep(std::string(entry.name) + " control loop" + type, [&](Tally& t) {
      if (k % 100 == 0) loop.reset();  // exercise both the first-call and the running path
      t.non_finite +=
          !finite(loop.update(S(k++) * S(0.01), contract::state_for<C>(state(t))).command);
    }));
    ++covered;
  });
  CHECK(covered == contract::kControllerCount);
}
