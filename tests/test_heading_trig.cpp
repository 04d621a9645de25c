// HeadingTrig::near() against long-double sine and cosine, its fallbacks, and the closed-loop step
// that shares one sin/cos per step against the same step with sin/cos at every stage.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "test_support.hpp"
#include "unicycle_control/dynamic_controller.hpp"
#include "unicycle_control/dynamic_model.hpp"
#include "unicycle_control/heading_trig.hpp"
#include "unicycle_control/kinematic_controller.hpp"
#include "unicycle_control/kinematic_model.hpp"
#include "unicycle_control/simulation.hpp"
#include "unicycle_control/velocity_tracking.hpp"

using namespace unicycle_control;

namespace {

bool same_bits(double a, double b) {
  std::uint64_t x = 0;
  std::uint64_t y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

// Reference headings: random ones and those where sin or cos is 0 or ±1.
std::vector<double> reference_headings() {
  std::vector<double> thetas = {0.0, 1e-9, -0.3, 1.0, M_PI / 2, M_PI, -M_PI, 2.5, 1e3, -7.5};
  auto gen = test_support::rng(20071029);
  std::uniform_real_distribution<double> dist(-50.0, 50.0);
  for (int i = 0; i < 200; ++i) thetas.push_back(dist(gen));
  return thetas;
}

// Steps across both series and the fallback, including both sides of each tier's bound.
std::vector<double> steps() {
  const double short_max = HeadingTrigd::kMaxShortSeriesStep;
  const double max = HeadingTrigd::kMaxSeriesStep;
  std::vector<double> d = {0.0,
                           1e-300,
                           1e-12,
                           1e-6,
                           5e-4,
                           1e-3,
                           2e-3,
                           short_max * 0.999,
                           short_max * 1.001,
                           0.01,
                           0.02,
                           0.025,
                           max * 0.999,
                           max * 1.001,
                           0.1,
                           1.0};
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) d.push_back(-d[i]);
  return d;
}

}  // namespace

TEST_CASE("heading trig near is within half an ulp of 1 of the long double sine and cosine",
          "[heading_trig]") {
  // |error| <= 2^-53 = 1.1e-16, the bound heading_trig.hpp and README state: the series are cut
  // far below it, so what remains is the rounding of std::sin, std::cos and the last addition.
  const double bound = std::numeric_limits<double>::epsilon() / 2;
  double worst = 0;
  for (const double theta : reference_headings()) {
    const HeadingTrigd first = HeadingTrigd::of(theta);
    for (const double d : steps()) {
      const double other = theta + d;
      const HeadingTrigd h = first.near(other);
      const long double exact_sin = std::sin(static_cast<long double>(other));
      const long double exact_cos = std::cos(static_cast<long double>(other));
      const double err = static_cast<double>(
          std::max(std::fabs(h.sin_theta - exact_sin), std::fabs(h.cos_theta - exact_cos)));
      worst = std::max(worst, err);
      INFO("theta " << theta << " step " << d << " error " << err);
      REQUIRE(h.theta == other);
      REQUIRE(err <= bound);
    }
  }
  WARN("largest error of near(): " << worst);
}

TEST_CASE("heading trig near beyond the series range is exactly std sin and cos",
          "[heading_trig]") {
  for (const double theta : {0.0, 1.0, -2.0, 40.0}) {
    const HeadingTrigd first = HeadingTrigd::of(theta);
    for (const double d : {HeadingTrigd::kMaxSeriesStep * 1.001, 0.1, -0.5, 3.0, 1e6}) {
      const HeadingTrigd h = first.near(theta + d);
      REQUIRE(same_bits(h.sin_theta, std::sin(theta + d)));
      REQUIRE(same_bits(h.cos_theta, std::cos(theta + d)));
    }
  }
}

TEST_CASE("heading trig near falls back to std sin and cos for non-finite headings",
          "[heading_trig]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const HeadingTrigd first = HeadingTrigd::of(0.5);
  for (const double other : {nan, inf, -inf}) {
    const HeadingTrigd h = first.near(other);
    REQUIRE(std::isnan(h.sin_theta));
    REQUIRE(std::isnan(h.cos_theta));
  }
  // From a non-finite reference a finite heading still gets its own sine and cosine.
  const HeadingTrigd h = HeadingTrigd{nan, nan, nan}.near(0.5);
  REQUIRE(same_bits(h.sin_theta, std::sin(0.5)));
  REQUIRE(same_bits(h.cos_theta, std::cos(0.5)));
}

TEST_CASE("heading trig near in float is within one float ulp of 1", "[heading_trig]") {
  const float bound = std::numeric_limits<float>::epsilon();
  for (const double theta : reference_headings()) {
    const auto t = static_cast<float>(theta);
    const HeadingTrigf first = HeadingTrigf::of(t);
    for (const double d : steps()) {
      const float other = t + static_cast<float>(d);
      const HeadingTrigf h = first.near(other);
      INFO("theta " << t << " step " << d);
      REQUIRE(std::fabs(h.sin_theta - std::sin(static_cast<double>(other))) <= bound);
      REQUIRE(std::fabs(h.cos_theta - std::cos(static_cast<double>(other))) <= bound);
    }
  }
}

namespace {

// The library's model and controller without their HeadingTrig overloads: closed_loop_step then
// takes its generic path, std::sin and std::cos at every stage.
template <typename M>
struct PlainModel {
  using State = typename M::State;
  using Input = typename M::Input;
  M model;
  State derivative(const State& s, const Input& u) const { return model.derivative(s, u); }
};

template <typename C>
struct PlainController {
  using State = typename C::State;
  using Input = typename C::Input;
  C controller;
  ControlOutput<Input> compute(const State& s) const { return controller.compute(s); }
  Input command(const State& s, Law law) const { return controller.command(s, law); }
};

// Runs both paths from start; returns the switch count.
template <typename Model, typename Controller>
int require_same_run(const Model& model, const Controller& controller,
                     const typename Model::State& start) {
  static_assert(detail::SharesHeading<Model, Controller>::value,
                "the library's types take the shared heading path");
  static_assert(!detail::SharesHeading<PlainModel<Model>, PlainController<Controller>>::value,
                "the wrappers take the generic path");
  const SimulationOptions<double> options{1e-3, 30.0};
  const auto shared = simulate(model, controller, start, options);
  const auto plain =
      simulate(PlainModel<Model>{model}, PlainController<Controller>{controller}, start, options);
  REQUIRE(shared.switch_times() == plain.switch_times());
  double worst = 0;
  for (std::size_t i = 0; i < shared.samples.size(); ++i) {
    worst =
        std::max(worst, (shared.samples[i].state - plain.samples[i].state).cwiseAbs().maxCoeff());
  }
  INFO("largest state difference " << worst);
  REQUIRE(worst <= 1e-12);  // measured: below 1e-14
  return shared.switch_count();
}

}  // namespace

TEST_CASE("closed loop step sharing one sin and cos per step matches sin and cos at every stage",
          "[heading_trig][closed_loop]") {
  DynamicStated start;
  start << 0.0, 2.0, 0.0, 0.0, 0.0;
  // The parking start switches once: the comparison covers both laws and the switch.
  SECTION("dynamic") {
    REQUIRE(require_same_run(DynamicModeld{}, DynamicControllerd{}, start) == 1);
  }
  SECTION("velocity-tracked kinematic") {
    REQUIRE(require_same_run(DynamicModeld{}, TrackedKinematicControllerd{}, start) == 1);
  }
  SECTION("kinematic") {
    REQUIRE(require_same_run(KinematicModeld{}, KinematicControllerd{}, Posed(0.0, 2.0, 0.0)) == 1);
  }
  SECTION("dynamic from a turning start") {
    start << -1.0, 1.5, 2.5, 0.3, 1.0;  // |omega| = 1 rad/s: the series from the first step on
    require_same_run(DynamicModeld{}, DynamicControllerd{}, start);
  }
}
