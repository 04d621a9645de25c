// input_limits.hpp: clamping and direction-keeping limits, NaN and infinite inputs.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "unicycle_control/control_loop.hpp"
#include "unicycle_control/differential_drive.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/goal_frame.hpp"
#include "unicycle_control/input_limits.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/sampled_simulation.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

TEST_CASE("input limits clamp or keep direction and never pass NaN", "[limits]") {
  WrenchLimitsd clamp{10, 2, LimitMode::kClamp};
  WrenchLimitsd keep{10, 2, LimitMode::kPreserveDirection};
  CHECK(limit(Wrenchd(20, 1), clamp) == Wrenchd(10, 1));
  CHECK((limit(Wrenchd(20, 1), keep) - Wrenchd(10, 0.5)).norm() < 1e-15);
  CHECK((limit(Wrenchd(5, -4), keep) - Wrenchd(2.5, -2)).norm() < 1e-15);
  CHECK(limit(Wrenchd(3, 1), keep) == Wrenchd(3, 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& limits : {clamp, keep}) {
    CHECK(limit(Wrenchd(nan, 1), limits).allFinite());
    CHECK(limit(Wrenchd(inf, -inf), limits).allFinite());
    CHECK(limit(Wrenchd(inf, 1), limits)[0] == 10);
  }
  const VelocityLimitsd vlim{0.5, 1.0, LimitMode::kPreserveDirection};
  CHECK((limit(Velocityd(1.0, 1.0), vlim) - Velocityd(0.5, 0.5)).norm() < 1e-15);
}

TEMPLATE_TEST_CASE("limits turn a NaN input into zero and keep infinities at the bound", "[limits]",
                   float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  for (const LimitMode mode : {LimitMode::kClamp, LimitMode::kPreserveDirection}) {
    const VelocityLimits<S> limits{S(2), S(3), mode};
    CHECK(limit(Velocity<S>(nan, S(1)), limits) == Velocity<S>(S(0), S(1)));
    CHECK(limit(Velocity<S>(S(1), nan), limits) == Velocity<S>(S(1), S(0)));
    CHECK(limit(Wrench<S>(nan, nan), WrenchLimits<S>{S(5), S(5), mode}) == Wrench<S>::Zero());
    const Velocity<S> big = limit(Velocity<S>(inf, -inf), limits);
    CHECK(big[0] == S(2));
    CHECK(big[1] == S(-3));
  }
  // Direction kept: (4, 1) against |v| <= 2, |w| <= 3 scales both by 1/2.
  const Velocity<S> kept =
      limit(Velocity<S>(S(4), S(1)), VelocityLimits<S>{S(2), S(3), LimitMode::kPreserveDirection});
  CHECK(kept[0] == S(2));
  CHECK(kept[1] == S(0.5));
  // The second bound binds after the first: (4, 6) against (2, 1) scales by 1/6.
  const Velocity<S> both =
      limit(Velocity<S>(S(4), S(6)), VelocityLimits<S>{S(2), S(1), LimitMode::kPreserveDirection});
  CHECK(both[0] == Approx(S(4) / S(6)).epsilon(1e-6));
  CHECK(both[1] == Approx(S(1)).epsilon(1e-6));
}
