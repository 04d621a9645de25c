// simulation.hpp: the recorded trajectory, its switch counts and times, option validation.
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

TEST_CASE("simulate records every step at k dt and the final state's command", "[simulation]") {
  const KinematicControllerd controller;
  const Posed start(1.0, 1.0, 0.2);
  const auto run = simulate(KinematicModeld{}, controller, start, {0.01, 0.5});
  REQUIRE(run.samples.size() == 51);
  CHECK(run.samples.front().state == start);
  CHECK(run.samples.front().command == controller(start));
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    CHECK(run.samples[k].t == 0.01 * static_cast<double>(k));
  }
  const auto& last = run.samples.back();
  CHECK(last.command == controller(last.state));
  CHECK(last.law == controller.compute(last.state).law);
  // Each step advances the state by the held law's RK4 step.
  const auto step = closed_loop_step(KinematicModeld{}, controller, start, 0.0, 0.01);
  CHECK(run.samples[1].state == step.next);
}

TEST_CASE("trajectory counts law changes and reports their times", "[simulation]") {
  Trajectory<Posed, Velocityd> run;
  const Law sequence[] = {Law::kSingularity, Law::kSingularity, Law::kInvariant,
                          Law::kInvariant,   Law::kSingularity, Law::kInvariant};
  const Velocityd zero = Velocityd::Zero();
  for (int k = 0; k < 6; ++k) {
    run.samples.push_back({0.5 * k, Posed::Zero(), zero, zero, sequence[k], LoopStatus::kRunning});
  }
  CHECK(run.switch_count() == 3);
  CHECK(run.switch_times() == std::vector<double>{1.0, 2.0, 2.5});
  Trajectory<Posed, Velocityd> steady;
  for (int k = 0; k < 4; ++k) {
    steady.samples.push_back(
        {0.5 * k, Posed::Zero(), zero, zero, Law::kInvariant, LoopStatus::kRunning});
  }
  CHECK(steady.switch_count() == 0);
  CHECK(steady.switch_times().empty());
  // A change between the first two samples counts too.
  Trajectory<Posed, Velocityd> early;
  for (const Law law : {Law::kSingularity, Law::kInvariant, Law::kInvariant}) {
    early.samples.push_back({0.5 * static_cast<double>(early.samples.size()), Posed::Zero(), zero,
                             zero, law, LoopStatus::kRunning});
  }
  CHECK(early.switch_count() == 1);
  CHECK(early.switch_times() == std::vector<double>{0.5});
}

TEST_CASE("simulate and simulate sampled refuse invalid options naming the field", "[simulation]") {
  const auto message = [](auto&& run) {
    try {
      run();
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  ControlLoop<KinematicControllerd> loop;
  const Posed start(1.0, 0.0, 0.0);
  CHECK_THAT(message([&] {
               simulate_sampled(KinematicModeld{}, loop, start, {0.0, 1e-3, 1.0});
             }),
             Catch::Matchers::Contains("SampledSimulationOptions::control_period = 0"));
  CHECK_THAT(message([&] {
               simulate_sampled(KinematicModeld{}, loop, start, {0.01, 0.02, 1.0});
             }),
             Catch::Matchers::Contains("SampledSimulationOptions::physics_dt = 0.02"));
  CHECK_THAT(message([&] {
               simulate(KinematicModeld{}, KinematicControllerd{}, start, {-1, 1});
             }),
             Catch::Matchers::Contains("SimulationOptions::dt = -1"));
  CHECK_THAT(message([&] {
               simulate(KinematicModeld{}, KinematicControllerd{}, start, {0.1, 0});
             }),
             Catch::Matchers::Contains("SimulationOptions::duration = 0"));
}

TEST_CASE("a run shorter than half a step records the start alone", "[simulation]") {
  // round(duration / dt) = 0 steps: one sample, at t = 0, with the start's command.
  const KinematicControllerd controller;
  const Posed start(1.0, 2.0, 0.5);
  const auto run = simulate(KinematicModeld{}, controller, start, {1e-3, 4e-4});
  REQUIRE(run.samples.size() == 1);
  CHECK(run.samples[0].t == 0.0);
  CHECK(run.samples[0].state == start);
  CHECK(run.samples[0].command == controller(start));
  CHECK(run.switch_count() == 0);
}

TEST_CASE("runs too long to record are refused naming the step and the count", "[simulation]") {
  using Catch::Matchers::Contains;
  // round(duration / dt) = 1e300 samples: refused before any conversion or allocation.
  CHECK_THROWS_WITH(simulate(KinematicModeld{}, KinematicControllerd{}, Posed(0.0, 2.0, 0.0),
                             SimulationOptionsd{1e-300, 1.0}),
                    Contains("SimulationOptions::dt = 1e-300") && Contains("e+299 steps"));
  // The documented bound (docs/reliability.md) and a run just over it.
  STATIC_REQUIRE(kMaxRecordedSamples == 1e8);
  CHECK_THROWS_AS(simulate(KinematicModeld{}, KinematicControllerd{}, Posed(0.0, 2.0, 0.0),
                           SimulationOptionsd{1.0, kMaxRecordedSamples}),
                  InvalidParameter);
  ControlLoop<KinematicControllerd> loop;
  CHECK_THROWS_WITH(simulate_sampled(KinematicModeld{}, loop, Posed(0.0, 2.0, 0.0),
                                     SampledSimulationOptionsd{1e-200, 1e-300, 1.0}),
                    Contains("SampledSimulationOptions::control_period"));
  CHECK_THROWS_WITH(
      simulate_sampled(KinematicModeld{}, loop, Posed(0.0, 2.0, 0.0),
                       SampledSimulationOptionsd{0.01, 0.01, 2 * kMaxRecordedSamples * 0.01}),
      Contains("SampledSimulationOptions::control_period"));
  // run_sampled records nothing: its bound is where a double still counts exactly.
  CHECK_THROWS_WITH(
      run_sampled(
          KinematicModeld{}, loop, Posed(0.0, 2.0, 0.0),
          SampledSimulationOptionsd{1.0, 1e-300, 1.0}, [](double, const Posed& s) { return s; },
          [](double, const Posed&, const Velocityd& c) { return c; }, [](const auto&) {}),
      Contains("SampledSimulationOptions::physics_dt"));
}

TEST_CASE("run continuous hands simulate's records to an observer and keeps none", "[simulation]") {
  const DynamicModeld model;
  const DynamicControllerd controller;
  DynamicStated start;
  start << 0, 2, 0, 0, 0;
  SimulationOptionsd options;
  options.dt = 1e-3;
  options.duration = 12;
  const auto recorded = simulate(model, controller, start, options);
  std::size_t i = 0;
  bool same = true;
  const DynamicStated end = run_continuous(
      model, controller, start, options, [&](const Record<DynamicStated, Wrenchd>& r) {
        const auto& s = recorded.samples[std::min(i, recorded.samples.size() - 1)];
        same = same && i < recorded.samples.size() && r.t == s.t && r.state == s.state &&
               r.command == s.command && r.applied == s.applied && r.law == s.law &&
               r.status == s.status;
        ++i;
      });
  CHECK(same);
  CHECK(i == recorded.samples.size());
  CHECK(end == recorded.samples.back().state);
  // Beyond what simulate() may record, but counted: refused only past 9e15 steps.
  options.dt = 1e-300;
  options.duration = 1;
  CHECK_THROWS_WITH(
      run_continuous(model, controller, start, options, [](const auto&) {}),
      Catch::Contains("SimulationOptions::dt") && Catch::Contains("9000000000000000 allowed"));
  // Invalid options are refused by name before anything runs, the duration as well as the step.
  options.dt = 1e-3;
  options.duration = -1;
  int observed = 0;
  CHECK_THROWS_WITH(
      run_continuous(model, controller, start, options, [&observed](const auto&) { ++observed; }),
      Catch::Contains("SimulationOptions::duration = -1"));
  CHECK(observed == 0);
}
