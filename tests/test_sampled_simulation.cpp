// sampled_simulation.hpp: the measurement and actuator hooks, the observer, the zero-order hold
// against the exact arc, the substep count, and sampled-data convergence and its stability bound.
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

TEST_CASE("sampled dynamic control converges at 1 kHz 100 Hz and 20 Hz", "[sampled]") {
  // The continuous dynamic model (RK4 at 1 ms inside each period) under the dynamic and the
  // velocity-tracked kinematic controllers, the command held over each control period.
  for (double period : {0.001, 0.01, 0.05}) {
    INFO("control period " << period << " s");
    DynamicStated s;
    s << 0, 2, 0, 0, 0;
    ControlLoop<DynamicControllerd> dynamic;
    simulate_sampled(DynamicModeld{}, dynamic, s, {period, 1e-3, 40.0});
    CHECK(dynamic.goal_reached());
    CHECK(dynamic.switch_count() == 1);
    ControlLoop<TrackedKinematicControllerd> kinematic;
    simulate_sampled(DynamicModeld{}, kinematic, s, {period, 1e-3, 40.0});
    CHECK(kinematic.goal_reached());
    CHECK(kinematic.switch_count() == 1);
  }
}

TEST_CASE("sampled velocity tracking diverges beyond its discrete stability bound", "[sampled]") {
  // Holding F = kF (v_ref - v) over T gives v a discrete pole 1 - kF T / m: unstable for
  // T > 2 m / kF = 0.1 s with Table 1. At 5 Hz the tracked kinematic loop blows up; the
  // dynamic controller, whose gains are slow, still parks (README: up to T = 1 s).
  DynamicStated s;
  s << 0, 2, 0, 0, 0;
  ControlLoop<TrackedKinematicControllerd> kinematic;
  const auto k = simulate_sampled(DynamicModeld{}, kinematic, s, {0.2, 1e-3, 40.0});
  CHECK_FALSE(kinematic.goal_reached());
  CHECK(k.back().state.head<2>().norm() > 10.0);
  ControlLoop<DynamicControllerd> dynamic;
  simulate_sampled(DynamicModeld{}, dynamic, s, {0.2, 1e-3, 40.0});
  CHECK(dynamic.goal_reached());
}

TEST_CASE("simulate sampled feeds the loop what measure returns", "[sampled]") {
  // The loop sees measure(t, state); the records keep the true state.
  ControlLoop<KinematicControllerd> loop;
  const Posed start(2.0, -1.0, 0.3);
  int calls = 0;
  const auto records = simulate_sampled(KinematicModeld{}, loop, start, {0.1, 0.01, 1.0},
                                        [&](double t, const Posed& s) {
                                          CHECK(t == Approx(0.1 * calls).margin(1e-12));
                                          ++calls;
                                          return Posed(s + Posed(0.5, 0.0, 0.0));
                                        });
  CHECK(calls == 10);
  REQUIRE(records.size() == 10);
  CHECK(records[0].state == start);
  const KinematicControllerd controller;
  CHECK(records[0].command == controller(start + Posed(0.5, 0.0, 0.0)));
  CHECK(records[0].command != controller(start));
  // A measurement that is never finite: every update commands zero, and the robot stays put.
  ControlLoop<KinematicControllerd> blind;
  const auto stuck =
      simulate_sampled(KinematicModeld{}, blind, start, {0.1, 0.01, 1.0}, [](double, const Posed&) {
        return Posed::Constant(std::numeric_limits<double>::quiet_NaN());
      });
  for (const auto& r : stuck) {
    CHECK(r.status == LoopStatus::kInvalidMeasurement);
    CHECK(r.command == Velocityd::Zero());
    CHECK(r.state == start);
  }
}

TEST_CASE("simulate sampled gives the actuator each update's time and state", "[sampled]") {
  // The model gets what actuate(t, state, command) returns, at the update's t and the true state.
  ControlLoop<KinematicControllerd> loop;
  const Posed start(2.0, -1.0, 0.3);
  int calls = 0;
  std::vector<Posed> seen;
  const auto records = simulate_sampled(KinematicModeld{}, loop, start, {0.1, 0.01, 1.0},
                                        detail::PerfectMeasurement{},
                                        [&](double t, const Posed& s, const Velocityd& command) {
                                          CHECK(t == Approx(0.1 * calls).margin(1e-12));
                                          seen.push_back(s);
                                          ++calls;
                                          return Velocityd(command / 2);
                                        });
  CHECK(calls == 10);
  REQUIRE(records.size() == 10);
  for (std::size_t k = 0; k < records.size(); ++k) {
    CHECK(records[k].applied == records[k].command / 2);
    CHECK(seen[k] == records[k].state);
  }
}

TEST_CASE("simulate sampled holds each command over its period along the exact arc", "[sampled]") {
  // Between updates the kinematic robot drives a constant (v, omega): the arc
  // x = x0 + v/w (sin(th0 + w T) - sin th0), y = y0 - v/w (cos(th0 + w T) - cos th0).
  ControlLoop<KinematicControllerd> loop;
  const Posed start(3.0, 1.0, -0.4);
  const double period = 0.05;
  const auto records = simulate_sampled(KinematicModeld{}, loop, start, {period, 0.005, 0.5});
  REQUIRE(records.size() == 10);
  for (std::size_t k = 0; k + 1 < records.size(); ++k) {
    INFO("update " << k);
    CHECK(records[k].t == Approx(period * static_cast<double>(k)).margin(1e-15));
    const Posed& p = records[k].state;
    const double v = records[k].command[0], w = records[k].command[1];
    REQUIRE(std::abs(w) > 1e-3);
    const Posed exact(p[0] + v / w * (std::sin(p[2] + w * period) - std::sin(p[2])),
                      p[1] - v / w * (std::cos(p[2] + w * period) - std::cos(p[2])),
                      p[2] + w * period);
    CHECK((records[k + 1].state - exact).norm() < 1e-11);
  }
}

TEST_CASE("simulate sampled splits each period into round of period over physics dt RK4 steps",
          "[sampled]") {
  // Documented: control_period is split into round(control_period / physics_dt) equal RK4 steps.
  // With T = 0.3 and physics_dt = 0.11 that is 3 steps of 0.1 (not 2 of 0.15, nor of 0.11): the
  // first period must equal three rk4_step() calls of 0.1 under the held command, to the bit.
  ControlLoop<DynamicControllerd> loop;
  DynamicStated start;
  start << 2.0, -1.0, 0.5, 0.4, -0.3;
  const DynamicModeld model;
  const auto records = simulate_sampled(model, loop, start, {0.3, 0.11, 0.6});
  REQUIRE(records.size() == 2);
  const Wrenchd held = records[0].command;
  const auto rhs = [&](double, const DynamicStated& s) { return model.derivative(s, held); };
  DynamicStated manual = start;
  for (int j = 0; j < 3; ++j) manual = rk4_step(rhs, 0.1 * j, manual, 0.1);
  CHECK(records[1].state == manual);
  DynamicStated two = start;
  for (int j = 0; j < 2; ++j) two = rk4_step(rhs, 0.15 * j, two, 0.15);
  CHECK((records[1].state - two).norm() > 1e-9);  // the step count is visible at this size
}

TEST_CASE("the actuator hook decides what the model gets and the record keeps both", "[sampled]") {
  // An actuator that applies nothing: the robot stays where it is, whatever the loop commands.
  const DynamicStated start(1.0, 2.0, 0.5, 0.0, 0.0);
  ControlLoop<DynamicControllerd> loop;
  const auto stuck = [](double, const DynamicStated&, const Wrenchd&) { return Wrenchd::Zero(); };
  const auto perfect = [](double, const DynamicStated& s) { return s; };
  const auto records =
      simulate_sampled(DynamicModeld{}, loop, start, {0.01, 1e-3, 0.5}, perfect, stuck);
  REQUIRE(records.size() == 50);
  for (const auto& r : records) {
    CHECK(r.state == start);  // nothing moved: zero input keeps the dynamic state exactly
    CHECK(r.applied == Wrenchd::Zero());
    CHECK(r.command.norm() > 0.0);  // the loop kept asking
  }
}

TEST_CASE("a delaying actuator applies each command one period late", "[sampled]") {
  const DynamicStated start(0.0, 2.0, 0.0, 0.0, 0.0);
  ControlLoop<DynamicControllerd> loop;
  Wrenchd pending = Wrenchd::Zero();
  const auto delay = [&pending](double, const DynamicStated&, const Wrenchd& command) {
    Wrenchd out = pending;
    pending = command;
    return out;
  };
  const auto records = simulate_sampled(
      DynamicModeld{}, loop, start, {0.01, 1e-3, 1.0},
      [](double, const DynamicStated& s) { return s; }, delay);
  REQUIRE(records.size() == 100);
  CHECK(records[0].applied == Wrenchd::Zero());
  for (std::size_t k = 1; k < records.size(); ++k) {
    CHECK(records[k].applied == records[k - 1].command);
  }
}

TEST_CASE("run sampled hands every record to the observer and returns the final state",
          "[sampled]") {
  // Against simulate_sampled on the same loop set-up: the same records, in order, and the final
  // state one period after the last record, integrated from it with its held command.
  const DynamicStated start(-1.0, 1.5, 2.0, 0.0, 0.0);
  const SampledSimulationOptionsd options{0.02, 1e-3, 3.0};
  ControlLoop<DynamicControllerd> recorded_loop;
  const auto records = simulate_sampled(DynamicModeld{}, recorded_loop, start, options);
  ControlLoop<DynamicControllerd> observed_loop;
  std::vector<Record<DynamicStated, Wrenchd>> seen;
  const auto perfect = [](double, const DynamicStated& s) { return s; };
  const auto ideal = [](double, const DynamicStated&, const Wrenchd& c) { return c; };
  const DynamicStated end = run_sampled(DynamicModeld{}, observed_loop, start, options, perfect,
                                        ideal, [&seen](const auto& r) { seen.push_back(r); });
  REQUIRE(seen.size() == records.size());
  REQUIRE(seen.size() == 150);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    CHECK(seen[k].t == records[k].t);
    CHECK(seen[k].state == records[k].state);
    CHECK(seen[k].command == records[k].command);
    CHECK(seen[k].applied == records[k].command);
    CHECK(seen[k].law == records[k].law);
    CHECK(seen[k].status == records[k].status);
  }
  const DynamicModeld model;
  const Wrenchd held = seen.back().command;
  DynamicStated s = seen.back().state;
  const auto rhs = [&](double, const DynamicStated& x) { return model.derivative(x, held); };
  for (int j = 0; j < 20; ++j) s = rk4_step(rhs, 0.0, s, 1e-3);
  CHECK(end == s);
}

TEST_CASE("simulate sampled allocates its record once and checks options before sizing it",
          "[sampled]") {
  // The record is reserved once from duration / control_period: no regrowth (150 records, not a
  // power of two, so a doubling vector would show a larger capacity).
  ControlLoop<DynamicControllerd> loop;
  const auto records =
      simulate_sampled(DynamicModeld{}, loop, DynamicStated(0.0, 2.0, 0.0, 0.0, 0.0),
                       SampledSimulationOptionsd{0.02, 1e-3, 3.0});
  REQUIRE(records.size() == 150);
  CHECK(records.capacity() == records.size());
  // A negative period would size the record from -duration / period: refused first, by name.
  ControlLoop<DynamicControllerd> other;
  CHECK_THROWS_WITH(simulate_sampled(DynamicModeld{}, other, DynamicStated::Zero(),
                                     SampledSimulationOptionsd{-0.02, -1e-3, 3.0}),
                    Catch::Matchers::Contains("SampledSimulationOptions::control_period"));
}

TEST_CASE("run sampled counts updates and substeps only up to 9e15", "[sampled]") {
  // Beyond 9e15 a double no longer counts every step: refused up front, naming the step.
  const KinematicModeld model;
  ControlLoop<KinematicControllerd> loop;
  SampledSimulationOptionsd options;
  options.control_period = 1;
  options.physics_dt = 1e-16;  // 1e16 substeps per period
  options.duration = 1;
  const auto none = [](const auto&) {};
  CHECK_THROWS_WITH(run_sampled(model, loop, Posed(1, 1, 0), options, detail::PerfectMeasurement{},
                                detail::IdealActuator{}, none),
                    Catch::Contains("SampledSimulationOptions::physics_dt"));
  options.control_period = 1e-3;
  options.physics_dt = 1e-3;
  options.duration = 1e13;  // 1e16 updates
  CHECK_THROWS_WITH(run_sampled(model, loop, Posed(1, 1, 0), options, detail::PerfectMeasurement{},
                                detail::IdealActuator{}, none),
                    Catch::Contains("SampledSimulationOptions::control_period"));
}

TEST_CASE("run sampled refuses invalid options itself", "[sampled]") {
  // Called directly, not through simulate_sampled(): a physics step longer than the period
  // would otherwise run one step per period, and a negative duration no update at all.
  const KinematicModeld model;
  ControlLoop<KinematicControllerd> loop;
  const auto none = [](const auto&) {};
  SampledSimulationOptionsd long_step;
  long_step.physics_dt = 2 * long_step.control_period;
  CHECK_THROWS_WITH(run_sampled(model, loop, Posed(1, 1, 0), long_step,
                                detail::PerfectMeasurement{}, detail::IdealActuator{}, none),
                    Catch::Contains("SampledSimulationOptions::physics_dt") &&
                        Catch::Contains("must not exceed control_period"));
  SampledSimulationOptionsd backwards;
  backwards.duration = -1;
  CHECK_THROWS_WITH(run_sampled(model, loop, Posed(1, 1, 0), backwards,
                                detail::PerfectMeasurement{}, detail::IdealActuator{}, none),
                    Catch::Contains("SampledSimulationOptions::duration = -1"));
}
