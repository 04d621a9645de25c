// Compiled with -ffast-math, where std::isnan and std::isfinite may be folded to constants.
// The library's own checks read the bits, so validation, the control loop's measurement guard
// and the limits keep rejecting NaN and Inf; the laws stay finite on the singular set.
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>

#include "unicycle_control/unicycle_control.hpp"

#if !defined(__FAST_MATH__) || !defined(__FINITE_MATH_ONLY__)
#error "this test must be compiled with -ffast-math"
#endif

using namespace unicycle_control;

namespace {

// NaN and Inf built from bits: under -ffinite-math-only the compiler may assume the
// numeric_limits values never occur and fold them.
double nan_bits() {
  const std::uint64_t bits = 0x7ff8000000000000ULL;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
double inf_bits() {
  const std::uint64_t bits = 0x7ff0000000000000ULL;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

bool bits_finite(const Eigen::Vector2d& v) {
  return detail::is_finite(v[0]) && detail::is_finite(v[1]);
}

}  // namespace

TEST_CASE("fast math still rejects NaN and Inf parameters", "[fast_math]") {
  for (double bad : {nan_bits(), inf_bits(), -inf_bits()}) {
    DynamicControllerParamsd p;
    p.invariant.k1 = bad;
    CHECK_THROWS_AS(DynamicControllerd(p), InvalidParameter);
    DynamicModelParamsd m;
    m.mass = bad;
    CHECK_THROWS_AS(DynamicModeld(m), InvalidParameter);
    KinematicControllerParamsd k;
    k.eta_bar = bad;
    CHECK_THROWS_AS(KinematicControllerd(k), InvalidParameter);
  }
}

TEST_CASE("fast math control loop turns NaN measurements into a zero command", "[fast_math]") {
  ControlLoop<DynamicControllerd> loop;
  DynamicStated s;
  s << 0.0, 2.0, 0.0, 0.0, 0.0;
  REQUIRE(loop.update(0.0, s).status == LoopStatus::kRunning);
  for (double bad : {nan_bits(), inf_bits()}) {
    DynamicStated m = s;
    m[2] = bad;
    const auto out = loop.update(0.01, m);
    CHECK(out.status == LoopStatus::kInvalidMeasurement);
    CHECK(out.command == Wrenchd::Zero());
  }
}

TEST_CASE("fast math limits and laws stay finite", "[fast_math]") {
  const WrenchLimitsd limits;
  CHECK(bits_finite(limit(Wrenchd(nan_bits(), 1.0), limits)));
  CHECK(bits_finite(limit(Wrenchd(inf_bits(), -inf_bits()), limits)));
  const DynamicControllerd dynamic;
  const KinematicControllerd kinematic;
  DynamicStated singular;
  singular << 0.0, 2.0, 0.0, 0.0, 0.0;  // x1 = x2 = 0, x3 = 4
  CHECK(bits_finite(dynamic(singular)));
  CHECK(bits_finite(dynamic(DynamicStated::Zero())));
  CHECK(bits_finite(kinematic(Posed(0.0, 2.0, 0.0))));
  CHECK(bits_finite(kinematic(Posed::Zero())));
  const DynamicInvariantLawd law;
  DoubleIntegratorStated rho;
  rho << 5e-324, 0.0, 1e6, 0.0, 0.0;
  CHECK(bits_finite(law(rho)));
}
