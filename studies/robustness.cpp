// Robustness study: random start poses (up to 10 m from the goal, any heading, at rest) parked
// by the velocity-tracked kinematic and the dynamic controller on the dynamic model, nominally and
// with model error, measurement noise, slow sampling, delay and saturation. Seeded: the same
// flags give the same table.
//
//   robustness [--samples N] [--seed S] [--duration T] [--scenario NAME|all]
//              [--controller kinematic|dynamic|all] [--threads K] [--csv FILE]
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/cli.hpp"
#include "core/hooks.hpp"
#include "core/outcome.hpp"
#include "core/starts.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

using studies::kPi;  // the one pi of the studies (core/starts.hpp)
constexpr double kPhysicsDt = 1e-3;
constexpr double kNearGoal = 0.05;  // m: switches closer than this are chatter

enum class Scenario { kNominal, kModelError, kNoise, kSampling50ms, kDelay, kSaturation };
const Scenario kAllScenarios[] = {Scenario::kNominal, Scenario::kModelError,
                                  Scenario::kNoise,   Scenario::kSampling50ms,
                                  Scenario::kDelay,   Scenario::kSaturation};

const char* name(Scenario s) {
  switch (s) {
    case Scenario::kNominal:
      return "nominal";
    case Scenario::kModelError:
      return "mass-inertia-30pc";
    case Scenario::kNoise:
      return "noise-1cm-1deg";
    case Scenario::kSampling50ms:
      return "sampling-50ms";
    case Scenario::kDelay:
      return "delay-1-sample";
    case Scenario::kSaturation:
      return "saturation-20";
  }
  return "?";
}

constexpr const char* kDescription =
    R"(Parks the dynamic unicycle (Table 1: m = 10 kg, I = 15 kg m^2) from random start poses, at rest,
up to 10 m from the goal (uniform over the disc) with any heading, using the velocity-tracked
kinematic controller and the dynamic controller (Table 1 gains, eta_bar = 3), and tabulates per
scenario the share of runs that reach the goal, final errors and switch counts.)";

constexpr const char* kFooter =
    R"(Base set-up: control at 100 Hz with a zero-order hold, physics by RK4 at 1 ms. Scenarios:
  nominal             exact model, exact measurement
  mass-inertia-30pc   the plant's m and I each off by a uniform factor in [0.7, 1.3]
  noise-1cm-1deg      Gaussian measurement noise, sigma 1 cm on x and y, 1 degree on theta
  sampling-50ms       control at 20 Hz instead of 100 Hz
  delay-1-sample      each command applied one control period (10 ms) late
  saturation-20       |F| <= 20 N and |N| <= 20 N m, clamped

A run reaches the goal if its true pose is within 1 cm and 1 degree of it from some time on to
the end of the run. Chatter: law switches while the true distance to the goal is below 5 cm.)";

struct Options {
  long samples = 1000;
  unsigned long seed = 1;
  double duration = 60;
  std::vector<Scenario> scenarios{std::begin(kAllScenarios), std::end(kAllScenarios)};
  std::vector<bool> dynamic = {false, true};
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  double eta_hysteresis = 0;
  double require_reached = -1;  // percent; exit 1 if any row falls below
  std::string csv;
};

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app(kDescription);
  cli::setup(app, "robustness", kFooter);
  double samples = 1000, seed = 1, threads = o.threads;
  app.add_option("--samples", samples, "start poses per scenario and controller")
      ->check(cli::whole_number(1, 1e9))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the start poses and the noise")
      ->check(cli::whole_number(0, 1e15))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time per run [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  std::vector<std::string> names = {"all"};
  for (Scenario s : kAllScenarios) names.emplace_back(name(s));
  std::string scenario = "all";
  app.add_option("--scenario", scenario, "one of the scenarios below, or all")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  std::string controller = "all";
  app.add_option("--controller", controller, "kinematic | dynamic | all")
      ->check(CLI::IsMember({"kinematic", "dynamic", "all"}))
      ->capture_default_str();
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(cli::whole_number(1, 1024))
      ->type_name("N");
  app.add_option("--eta-hysteresis", o.eta_hysteresis,
                 "hysteresis on the eta switch >= 0 (0: the paper's)")
      ->check(cli::non_negative())
      ->capture_default_str();
  app.add_option("--require-reached", o.require_reached,
                 "exit with status 1 if any row reaches the goal in under P %")
      ->check(cli::non_negative())
      ->type_name("P");
  app.add_option("--csv", o.csv, "one row per run");
  cli::parse(app, argc, argv);
  o.samples = static_cast<long>(samples);
  o.seed = static_cast<unsigned long>(seed);
  o.threads = static_cast<unsigned>(threads);
  if (scenario != "all") {
    o.scenarios.clear();
    for (Scenario s : kAllScenarios) {
      if (scenario == name(s)) o.scenarios.push_back(s);
    }
  }
  if (controller == "kinematic") o.dynamic = {false};
  if (controller == "dynamic") o.dynamic = {true};
  return o;
}

struct Result {
  uc::Posed start;
  bool reached = false;
  double reach_time = -1;  // start of the final stay within tolerance
  double final_distance = 0;
  double final_heading = 0;
  long switches = 0;
  long near_goal_switches = 0;
};

template <typename Controller>
Result run_one(const Options& o, Scenario scenario, const typename Controller::Params& params,
               long index) {
  std::mt19937_64 gen = studies::run_generator(o.seed, index);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Result result;
  result.start = studies::disc_start(gen, 10.0);
  uc::DynamicModelParamsd plant;  // the controller keeps Table 1's nominal m and I
  if (scenario == Scenario::kModelError) {
    plant.mass *= 0.7 + 0.6 * unit(gen);
    plant.inertia *= 0.7 + 0.6 * unit(gen);
  }
  const uc::DynamicModeld model(plant);
  typename Controller::Params with_hysteresis = params;
  Controller::Spec::switched(with_hysteresis).eta_hysteresis = o.eta_hysteresis;
  uc::ControlLoop<Controller> loop(with_hysteresis);
  uc::SampledSimulationOptionsd options;
  options.control_period = scenario == Scenario::kSampling50ms ? 0.05 : 0.01;
  options.physics_dt = kPhysicsDt;
  options.duration = o.duration;
  uc::WrenchLimitsd saturation;  // clamped per channel
  saturation.max_force = 20.0;
  saturation.max_torque = 20.0;
  saturation.mode = uc::LimitMode::kClamp;

  // The noise continues the start's stream: 1 cm on x and y, 1 degree on theta.
  const bool noisy = scenario == Scenario::kNoise;
  studies::PoseNoise measure(gen, noisy ? 0.01 : 0.0, noisy ? kPi / 180 : 0.0);
  studies::Delay<uc::Wrenchd> delay(scenario == Scenario::kDelay ? 1 : 0);
  const auto actuate = [&](double /*t*/, const uc::DynamicStated& /*state*/,
                           const uc::Wrenchd& command) {
    const uc::Wrenchd applied = delay(command);
    return scenario == Scenario::kSaturation ? uc::limit(applied, saturation) : applied;
  };
  studies::Reach reach;
  bool first = true;
  uc::Law last_law = uc::Law::kSingularity;
  const auto observe = [&](const auto& record) {
    reach.observe(record.t, uc::Posed(record.state.template head<3>()));
    if (!first && record.law != last_law && record.state.template head<2>().norm() < kNearGoal) {
      ++result.near_goal_switches;
    }
    first = false;
    last_law = record.law;
  };
  uc::DynamicStated start;
  start << result.start, 0.0, 0.0;
  const uc::DynamicStated end =
      uc::run_sampled(model, loop, start, options, measure, actuate, observe);
  result.final_distance = end.head<2>().norm();
  result.final_heading = std::abs(uc::wrap_angle(end[2]));
  result.reached = reach.finish(uc::Posed(end.head<3>()));
  result.reach_time = reach.time();
  result.switches = loop.switch_count();
  return result;
}

}  // namespace

int study(const Options& o) {
  std::optional<streaming::AtomicFile> csv;
  if (!o.csv.empty()) {
    csv.emplace(o.csv, "--csv");
    csv->stream() << "scenario,controller,index,x0,y0,theta0,reached,reach_time,final_distance,"
                     "final_heading,switches,near_goal_switches\n";
  }
  std::printf(
      "%ld start poses per row, seed %lu, %g s per run, eta hysteresis %g, goal: 1 cm and 1 deg\n",
      o.samples, o.seed, o.duration, o.eta_hysteresis);
  bool below = false;
  std::printf("%-18s %-10s %8s %9s | %-27s | %-17s | %s\n", "scenario", "controller", "reached",
              "t90 [s]", "final distance p50/p90/p99 [m]", "switches p50/p90/max",
              "near-goal chatter: runs, mean");
  for (Scenario scenario : o.scenarios) {
    for (bool dynamic : o.dynamic) {
      // Rows are written and counted as runs complete, in index order; percentiles are kept as
      // counts of printed values, so memory does not grow with --samples.
      streaming::PrintedQuantiles distance("%8.1e"), switches("%5.0f"), reach("%.1f");
      long reached = 0, chatter_runs = 0, chatter_total = 0;
      std::atomic<long> done{0};
      streaming::ordered_parallel<Result>(
          o.samples, o.threads,
          [&](long i) {
            return dynamic ? run_one<uc::DynamicControllerd>(o, scenario, {}, i)
                           : run_one<uc::TrackedKinematicControllerd>(o, scenario, {}, i);
          },
          [&](long i, const Result& r) {
            distance.add(r.final_distance);
            switches.add(static_cast<double>(r.switches));
            reach.add(r.reached ? r.reach_time : std::numeric_limits<double>::infinity());
            reached += r.reached ? 1 : 0;
            chatter_runs += r.near_goal_switches > 0 ? 1 : 0;
            chatter_total += r.near_goal_switches;
            if (csv) {
              csv->stream() << name(scenario) << ',' << (dynamic ? "dynamic" : "kinematic") << ','
                            << i << ',' << r.start[0] << ',' << r.start[1] << ',' << r.start[2]
                            << ',' << r.reached << ',' << r.reach_time << ',' << r.final_distance
                            << ',' << r.final_heading << ',' << r.switches << ','
                            << r.near_goal_switches << '\n';
            }
          },
          done);
      const double t90 = reach.percentile(90);
      char t90_text[32];
      std::snprintf(t90_text, sizeof t90_text, std::isfinite(t90) ? "%.1f" : "> run", t90);
      std::printf(
          "%-18s %-10s %7.1f%% %9s | %8.1e %8.1e %8.1e | %5.0f %5.0f %5.0f | %5.1f%%, %.2f\n",
          name(scenario), dynamic ? "dynamic" : "kinematic",
          100.0 * static_cast<double>(reached) / static_cast<double>(o.samples), t90_text,
          distance.percentile(50), distance.percentile(90), distance.percentile(99),
          switches.percentile(50), switches.percentile(90), switches.percentile(100),
          100.0 * static_cast<double>(chatter_runs) / static_cast<double>(o.samples),
          static_cast<double>(chatter_total) / static_cast<double>(o.samples));
      std::fflush(stdout);
      below = below || 100.0 * static_cast<double>(reached) <
                           o.require_reached * static_cast<double>(o.samples);
    }
  }
  if (csv) csv->commit();
  if (below) {
    std::printf("FAILED: a row reached the goal in under %g %% of the runs\n", o.require_reached);
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return study(parse(argc, argv));
  } catch (const std::exception& e) {  // InvalidParameter from the library, or out of memory
    cli::fail(e.what());
  }
}
