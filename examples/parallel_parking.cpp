// The paper's Section IV experiment: parallel parking from rest at (0, 2, 0) to the origin with
// Table 1's parameters, by the kinematic controller with velocity tracking (unconstrained and
// force/torque-limited) and by the dynamic controller, all on the dynamic model (1).
//
//   parallel_parking [--controller kinematic|constrained|dynamic|all] [--eta-bar E] [--dt S]
//                    [--duration S] [--start x,y,theta] [--force-limit N] [--torque-limit NM]
//                    [--csv FILE] [--sweep E1,E2,...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cli.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

using Run = uc::Trajectory<uc::DynamicStated, uc::Wrenchd>;

enum class Kind { kKinematic, kConstrained, kDynamic };

const char* name(Kind kind) {
  switch (kind) {
    case Kind::kKinematic:
      return "kinematic";
    case Kind::kConstrained:
      return "constrained";
    case Kind::kDynamic:
      return "dynamic";
  }
  return "?";
}

struct Options {
  std::vector<Kind> kinds = {Kind::kKinematic, Kind::kConstrained, Kind::kDynamic};
  double eta_bar = uc::kDefaultEtaBar;
  double dt = 1e-3;
  double duration = 30.0;
  uc::Posed start{0.0, 2.0, 0.0};
  uc::WrenchLimitsd limits;      // the constrained run's |F|, |N| bounds
  bool scaled_tracking = false;  // F = m K (v_ref - v), N = I K (w_ref - w) instead of F = K (...)
  double settle_band = 0.02;     // settling band, fraction of the initial distance
  double control_period = 0;     // > 0: sampled-data control with a zero-order hold
  std::string csv;
  std::vector<double> sweep;
};

constexpr const char* kDescription =
    R"(Runs the parallel-parking experiment of DeVon & Bretl (IROS 2007), Section IV, on the dynamic
unicycle model with Table 1's parameters, and prints a summary per controller.)";

constexpr const char* kFooter =
    R"(--tracking: unscaled is F = 200 (v_ref - v), N = 200 (w_ref - w); scaled is
F = 200 m (v_ref - v), N = 200 I (w_ref - w).
Settling time: the last time the distance to the goal exceeds the settling band (2 % of the
initial distance by default); "never" if the run ends outside the band.)";

Options parse(int argc, char** argv) {
  Options options;
  CLI::App app(kDescription);
  cli::setup(app, "parallel_parking", kFooter);
  std::string controller = "all";
  app.add_option("--controller", controller, "kinematic | constrained | dynamic | all")
      ->check(CLI::IsMember({"kinematic", "constrained", "dynamic", "all"}))
      ->capture_default_str();
  app.add_option("--eta-bar", options.eta_bar, "switching threshold eta_bar > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--dt", options.dt, "RK4 step [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--duration", options.duration, "simulated time [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--start",
         [&options](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--start", text, 3);
           options.start = uc::Posed(v[0], v[1], v[2]);
         },
         "initial pose x,y,theta [m, m, rad], at rest (default: 0,2,0)")
      ->type_name("X,Y,TH");
  app.add_option("--force-limit", options.limits.max_force,
                 "|F| bound of the constrained run [N] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--torque-limit", options.limits.max_torque,
                 "|N| bound of the constrained run [N m] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  std::string tracking = "unscaled";
  app.add_option("--tracking", tracking, "velocity-tracking gains: unscaled | scaled (see below)")
      ->check(CLI::IsMember({"unscaled", "scaled"}))
      ->capture_default_str();
  app.add_option("--settle-band", options.settle_band,
                 "settling band as a fraction of the initial distance")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--control-period", options.control_period,
                 "hold each command T s (zero-order hold) (default: continuous)")
      ->check(cli::positive());
  app.add_option("--csv", options.csv, "write one row per step and controller to FILE");
  app.add_option_function<std::string>(
         "--sweep",
         [&options](const std::string& text) {
           options.sweep = cli::parse_list("--sweep", text);
           for (double e : options.sweep) {
             if (!(e > 0)) throw CLI::ValidationError("--sweep", "every eta_bar must be > 0");
           }
         },
         "instead of one run, tabulate every controller for each eta_bar")
      ->type_name("E1,E2,...");
  cli::parse(app, argc, argv);
  if (controller == "kinematic") options.kinds = {Kind::kKinematic};
  if (controller == "constrained") options.kinds = {Kind::kConstrained};
  if (controller == "dynamic") options.kinds = {Kind::kDynamic};
  options.scaled_tracking = tracking == "scaled";
  if (options.duration < options.dt) cli::fail("--duration must be at least --dt");
  if (options.control_period > 0 && options.control_period < options.dt) {
    cli::fail("--control-period must be at least --dt");
  }
  return options;
}

// The controller on the model: continuously (law evaluated at every RK4 stage) or, with
// --control-period, through a ControlLoop whose command is held over each period.
template <typename Controller>
Run run_controller(const typename Controller::Params& params, const Options& options) {
  uc::DynamicStated start;
  start << options.start, 0.0, 0.0;
  const uc::DynamicModeld model;  // Table 1: m = 10 kg, I = 15 kg m^2
  if (options.control_period <= 0) {
    return uc::simulate(model, Controller(params), start, {options.dt, options.duration});
  }
  uc::ControlLoop<Controller> loop(params);
  Run run;  // one record type for both: the sampled run's records are the trajectory
  run.samples = uc::simulate_sampled(model, loop, start,
                                     {options.control_period, options.dt, options.duration});
  return run;
}

Run simulate(Kind kind, const Options& options, double eta_bar) {
  if (kind == Kind::kDynamic) {
    uc::DynamicControllerParamsd params;
    params.eta_bar = eta_bar;
    return run_controller<uc::DynamicControllerd>(params, options);
  }
  uc::VelocityTrackingParamsd params;  // gain 200 N s/m and 200 N m s/rad, unscaled
  params.controller.eta_bar = eta_bar;
  if (options.scaled_tracking) {
    params.force_gain = uc::table1::kVelocityFeedbackGain * uc::table1::kMass;
    params.torque_gain = uc::table1::kVelocityFeedbackGain * uc::table1::kInertia;
  }
  if (kind == Kind::kConstrained) params.limits = options.limits;
  return run_controller<uc::TrackedKinematicControllerd>(params, options);
}

struct Summary {
  int switches = 0;
  std::vector<double> switch_times;
  std::optional<double> settling_time;  // empty: never settled
  double peak_force = 0;
  double peak_torque = 0;
  double final_distance = 0;
  double final_heading = 0;  // |theta| wrapped into [0, pi]
};

Summary summarise(const Run& run, double settle_band) {
  Summary s;
  s.switches = run.switch_count();
  s.switch_times = run.switch_times();
  const double initial = run.samples.front().state.head<2>().norm();
  const double band = settle_band * initial;
  double last_outside = -1;
  for (const auto& sample : run.samples) {
    s.peak_force = std::max(s.peak_force, std::abs(sample.command[uc::input_index::kLinear]));
    s.peak_torque = std::max(s.peak_torque, std::abs(sample.command[uc::input_index::kAngular]));
    if (sample.state.head<2>().norm() > band) last_outside = sample.t;
  }
  const auto& last = run.samples.back();
  s.final_distance = last.state.head<2>().norm();
  s.final_heading = std::abs(uc::wrap_angle(last.state[uc::state_index::kTheta]));
  if (last_outside < last.t) s.settling_time = std::max(0.0, last_outside);
  return s;
}

std::string format_times(const std::vector<double>& times) {
  std::string text;
  char buffer[32];
  for (std::size_t i = 0; i < times.size() && i < 6; ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.3f", i ? " " : "", times[i]);
    text += buffer;
  }
  if (times.size() > 6) text += " ...";
  return text.empty() ? "-" : text;
}

std::string format_settling(const std::optional<double>& t) {
  if (!t) return "never";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", *t);
  return buffer;
}

void write_csv(streaming::AtomicFile& file, const std::vector<std::pair<Kind, Run>>& runs) {
  std::ofstream& out = file.stream();
  out << "controller,t,x,y,theta,v,omega,F,N,mode,x1,x2,x3,eta\n";
  out.precision(17);  // max_digits10: the CSV reads back as the same doubles
  for (const auto& [kind, run] : runs) {
    for (const auto& s : run.samples) {
      const uc::DoubleIntegratorStated rho = uc::to_double_integrator(s.state);
      out << name(kind) << ',' << s.t << ',' << s.state[0] << ',' << s.state[1] << ',' << s.state[2]
          << ',' << s.state[3] << ',' << s.state[4] << ',' << s.command[0] << ',' << s.command[1]
          << ',' << static_cast<int>(s.law) << ',' << rho[0] << ',' << rho[1] << ',' << rho[2]
          << ',' << uc::singularity_measure(rho) << '\n';
    }
  }
  file.commit();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse(argc, argv);
    options.limits.validate();
    if (!options.sweep.empty()) {
      std::printf("%-8s %-12s %8s %-28s %9s %9s %9s %10s\n", "eta_bar", "controller", "switches",
                  "switch times [s]", "settle[s]", "peak|F|", "peak|N|", "final[m]");
      for (double eta_bar : options.sweep) {
        for (Kind kind : options.kinds) {
          const Summary s = summarise(simulate(kind, options, eta_bar), options.settle_band);
          std::printf("%-8g %-12s %8d %-28s %9s %9.4g %9.4g %10.2e\n", eta_bar, name(kind),
                      s.switches, format_times(s.switch_times).c_str(),
                      format_settling(s.settling_time).c_str(), s.peak_force, s.peak_torque,
                      s.final_distance);
        }
      }
      return 0;
    }
    // The CSV is opened (as FILE.partial, renamed once complete) and every run made before
    // anything is printed: a path that cannot be written or a run the library refuses (too many
    // steps, ...) prints its error alone.
    std::optional<streaming::AtomicFile> csv;
    if (!options.csv.empty()) csv.emplace(options.csv, "--csv");
    std::vector<std::pair<Kind, Run>> runs;
    for (Kind kind : options.kinds) {
      runs.emplace_back(kind, simulate(kind, options, options.eta_bar));
    }
    std::printf("parallel parking from (%g, %g, %g) at rest, eta_bar = %g, dt = %g s, %g s\n",
                options.start[0], options.start[1], options.start[2], options.eta_bar, options.dt,
                options.duration);
    if (options.control_period > 0) {
      std::printf("sampled-data control: period %g s, zero-order hold\n", options.control_period);
    }
    for (const auto& [kind, run] : runs) {
      const Summary s = summarise(run, options.settle_band);
      std::printf("\n%s%s\n", name(kind),
                  kind == Kind::kConstrained ? " (kinematic, |F| and |N| limited)" : "");
      std::printf("  switches          %d at t = %s s\n", s.switches,
                  format_times(s.switch_times).c_str());
      std::printf("  settling time     %s (%g %% band)\n",
                  s.settling_time ? (format_settling(s.settling_time) + " s").c_str()
                                  : "never within the run",
                  100 * options.settle_band);
      std::printf("  peak |F|, |N|     %.1f N, %.1f N m\n", s.peak_force, s.peak_torque);
      std::printf("  final error       %.2e m, %.2e rad\n", s.final_distance, s.final_heading);
    }
    if (csv) {
      write_csv(*csv, runs);
      std::printf("\nwrote %s\n", options.csv.c_str());
    }
    return 0;
  } catch (const std::exception& e) {  // InvalidParameter from the library, or out of memory
    cli::fail(e.what());
  }
}
