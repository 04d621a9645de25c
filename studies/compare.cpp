// Head to head: the paper's switched controllers and the controllers a robot developer already
// knows (studies/baselines: Nav2's graceful controller, the polar move-to-pose law), on the same
// seeded starts, robot, control rate, limits, noise and delay. One table row per controller,
// a summary CSV and a per-run CSV (shards merge with `sweep merge`).
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "core/cli.hpp"
#include "core/outcome.hpp"
#include "core/registry.hpp"
#include "core/robot.hpp"
#include "core/run.hpp"
#include "core/starts.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"
#ifdef UNICYCLE_CONTROL_STUDIES_MUJOCO
#include "mujoco/mujoco_plant.hpp"
#endif

namespace uc = unicycle_control;
using studies::Outcome;

namespace {

constexpr const char* kSummaryHeader =
    "robot,controller,samples,reached_pct,t50,t90,max_excursion_ratio,max_turn_rate,"
    "max_winding_turns,switches_p99,final_error_p90,held_pct,t90_bound,t90_over_bound,"
    "max_command_ratio";
constexpr const char* kRunHeader =
    "index,robot,controller,start,x0,y0,theta0,reached,reach_time,excursion_ratio,"
    "max_turn_rate,winding_turns,switches,final_error,held,cause,t_bound,command_ratio";

// With --plant: the plant's own columns, after the others.
constexpr const char* kPlantSummaryColumns = ",wheel_slip_max,saturated_pct";
constexpr const char* kPlantRunColumns = ",wheel_slip,saturated_pct";

struct Options {
  studies::Robot robot;
  studies::Scenario scenario;
  studies::StartFamily starts;
  std::vector<const studies::Controller*> controllers;
  long samples = 1000;
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  long shard = 0, shards = 1;
  std::string summary, csv, paths;
  std::string summarize;  // --summarize: a per-run CSV to summarise instead of running
  int progress = -1;
  std::shared_ptr<const studies::PlantFactory> plant;  // --plant: null for the model's RK4
};

uc::Posed start_pose(const Options& o, long k) {
  std::mt19937_64 gen = studies::run_generator(o.scenario.seed, k);
  return o.starts.draw(gen);
}

Outcome run_controller(const Options& o, const studies::Controller& controller, long index,
                       studies::Path* path = nullptr) {
  return controller.run(o.scenario, o.robot, start_pose(o, index), index, path);
}

std::string format_time(double t) {
  if (!std::isfinite(t)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", t);
  return buffer;
}

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app(
      "Runs the paper's switched controllers and the baselines (Nav2's graceful controller, the "
      "polar move-to-pose law) on the same seeded starts, uniform over the disc of radius 10 m "
      "with any heading, at rest, goal at the origin; control at --rate with a zero-order hold, "
      "RK4 at 1 ms.");
  cli::setup(app, "compare",
             "Reached: within 1 cm and 1 degree from some time on to the end. Excursion: max "
             "distance / max(start distance, 1 m). Winding: max |theta(t) - theta(0)| / 2 pi. "
             "Held: within 3 cm and 3 degrees over the last 10 s.");
  std::optional<std::pair<double, double>> radius, limits;  // --radius, --limits if given
  std::string robot = "kinematic";
  app.add_option("--robot", robot, "kinematic | dynamic (m = 10 kg, I = 15 kg m^2)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}))
      ->capture_default_str();
  std::string controllers;
  std::string known_text;
  for (const studies::Controller& c : studies::controllers()) {
    known_text += std::string(known_text.empty() ? "" : "; ") + c.name + " (" +
                  studies::drive_name(c.drive) + "): " + c.description;
  }
  app.add_option("--controllers", controllers,
                 "comma-separated, from: " + known_text + " (default: all for the robot)");
  double samples = 1000, seed = 1, threads = o.threads, delay = 0;
  app.add_option("--samples", samples, "start poses")
      ->check(cli::whole_number(1, 1e8))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the starts and the noise")
      ->check(cli::whole_number(0, 1e15))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--rate", o.robot.rate, "control rate [Hz], 1..1000")
      ->check(
          cli::number([](double v) { return v >= 1 && v <= 1000; }, "must be within 1..1000 Hz"))
      ->capture_default_str();
  app.add_option_function<double>(
         "--duration",
         [&o](double d) {
           o.scenario.duration = d;
           o.scenario.auto_duration = false;
         },
         "simulated time per run [s] > 0 (default: max(60, 3 t_bound + 20) for each start)")
      ->check(cli::positive());
  std::string starts = "disc";
  app.add_option("--starts", starts,
                 "disc (0-10 m, any heading) | near (0.02-0.5 m) | lateral (x = 0, theta = 0, "
                 "|y| 0.001-1 m) | far (20-50 m) | away (as disc, facing away from the goal's "
                 "heading)")
      ->check(CLI::IsMember(studies::StartFamily::names()))
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--radius",
         [&radius](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--radius", text, 2);
           if (!(v[0] >= 0) || !(v[1] > v[0]))
             throw CLI::ValidationError("--radius", "must be 0 <= MIN < MAX, got " + text);
           radius = {v[0], v[1]};
         },
         "the family's distance range from the goal [m] (lateral: of |y|)")
      ->type_name("MIN,MAX");
  app.add_option_function<std::string>(
         "--speeds",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--speeds", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--speeds", "must be > 0, got " + text);
           o.robot.speed_cap = v[0];
           o.robot.turn_cap = v[1];
         },
         "dynamic robot: the |v| [m/s], |w| [rad/s] its controllers keep to (default 1,2)")
      ->type_name("V,W");
  app.add_option("--mass", o.robot.mass, "dynamic robot: m [kg] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--inertia", o.robot.inertia, "dynamic robot: I [kg m^2] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--limits",
         [&limits](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--limits", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--limits", "must be > 0, got " + text);
           limits = {v[0], v[1]};
         },
         "|v|,|w| (kinematic, default 1,2) or |F|,|N| (dynamic, default 20,20)")
      ->type_name("A,B");
  app.add_option_function<std::string>(
         "--noise",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--noise", text, 2);
           if (v[0] < 0 || v[1] < 0)
             throw CLI::ValidationError("--noise", "must be >= 0, got " + text);
           o.scenario.noise_xy = v[0];
           o.scenario.noise_theta_deg = v[1];
         },
         "measurement noise: sigma of x, y [m] and of theta [deg] (default: 0,0)")
      ->type_name("SXY,STH");
  app.add_option_function<std::string>(
         "--model-error",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--model-error", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--model-error", "must be > 0, got " + text);
           o.robot.mass_factor = v[0];
           o.robot.inertia_factor = v[1];
         },
         "dynamic robot: the controllers' m and I are the robot's times these factors "
         "(default: 1,1)")
      ->type_name("FM,FI");
  app.add_option_function<std::string>(
         "--tolerance",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--tolerance", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--tolerance", "must be > 0, got " + text);
           o.robot.stop_position = v[0];
           o.robot.stop_heading = v[1] * studies::kPi / 180;
         },
         "the practical mode's goal tolerance: its loop stops within P [m] and DEG [deg] "
         "(default 0.01,1; reached is still judged at 1 cm and 1 degree)")
      ->type_name("P,DEG");
  app.add_option("--observer", o.robot.observer_ratio,
                 "dynamic robot: the practical mode's disturbance observer at b_d = R min(b_v, "
                 "b_w) (0: off, the default; docs/mujoco.md)")
      ->check(CLI::Range(0.0, 100.0))
      ->type_name("R")
      ->capture_default_str();
  app.add_option("--delay", delay, "commands applied this many control periods late")
      ->check(cli::whole_number(0, 1000))
      ->type_name("K")
      ->capture_default_str();
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(cli::whole_number(1, 1024))
      ->type_name("N");
  cli::add_shard(app, o.shard, o.shards, 1e6, "run only starts k with k mod n = i (default: 0/1)");
  app.add_option("--summary", o.summary, "one row per controller, the columns of the table");
  app.add_option("--csv", o.csv, "one row per run and controller (merge shards with sweep merge)");
  app.add_option("--summarize", o.summarize,
                 "summarise the runs of a per-run CSV (the shards of a run with these flags, "
                 "merged by sweep merge) instead of running them: --summary and the table as "
                 "the unsharded run gives them, byte for byte")
      ->check(CLI::ExistingFile)
      ->excludes("--csv")
      ->excludes("--shard");
  app.add_option("--paths", o.paths,
                 "the paths (t, x, y, theta at 10 Hz) of each controller's three worst runs");
  std::string plant = "model";
#ifdef UNICYCLE_CONTROL_STUDIES_MUJOCO
  app.add_option("--plant", plant,
                 "dynamic robot: model (the dynamic unicycle, RK4) | mujoco (the MuJoCo "
                 "differential-drive robot, " UNICYCLE_CONTROL_STUDIES_MJCF
                 ": its F, N limits from the wheels' torque limits, its m and I identified from "
                 "an excitation run unless --mass and --inertia are given) | mujoco:FILE.xml")
      ->capture_default_str();
#endif
  std::string progress = "auto";
  app.add_option("--progress", progress, "auto (on a terminal) | on | off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cli::parse(app, argc, argv);
  o.robot.drive = robot == "dynamic" ? studies::Drive::kForce : studies::Drive::kVelocity;
  o.samples = static_cast<long>(samples);
  o.scenario.seed = static_cast<unsigned long>(seed);
  o.threads = static_cast<unsigned>(threads);
  o.scenario.delay = static_cast<long>(delay);
  o.robot.position_noise = o.scenario.noise_xy;  // the tuner raises the noise floor with it
  o.progress = progress == "auto" ? -1 : progress == "on" ? 1 : 0;
  const bool force = o.robot.drive == studies::Drive::kForce;
  o.robot.limit_a = limits ? limits->first : force ? 20 : 1;
  o.robot.limit_b = limits ? limits->second : force ? 20 : 2;
  if (plant != "model") {
#ifdef UNICYCLE_CONTROL_STUDIES_MUJOCO
    if (!force) cli::fail("--plant " + plant + ": needs --robot dynamic");
    std::string file;
    try {
      file = studies::mujoco::plant_file(plant, UNICYCLE_CONTROL_STUDIES_MJCF);
    } catch (const std::invalid_argument& e) {
      cli::fail(e.what());
    }
    const auto factory =
        studies::mujoco::configure(file, o.robot, limits.has_value(), app.count("--mass") > 0,
                                   app.count("--inertia") > 0, o.robot.speed_cap, o.robot.turn_cap);
    o.plant = factory;
    o.scenario.plant = o.plant.get();
#endif
  }
  o.starts = studies::StartFamily::named(starts);
  if (radius) std::tie(o.starts.radius_min, o.starts.radius_max) = *radius;
  const std::vector<const studies::Controller*> known = studies::controllers(o.robot.drive);
  if (controllers.empty()) {
    o.controllers = known;
  } else {
    std::stringstream list(controllers);
    std::string name;
    while (std::getline(list, name, ',')) {
      const auto found =
          std::find_if(known.begin(), known.end(),
                       [&](const studies::Controller* c) { return c->name == name; });
      if (found == known.end()) {
        std::string message = "--controllers: unknown controller '" + name;
        message += "' for the ";
        message += robot;
        cli::fail(message + " robot");
      }
      o.controllers.push_back(*found);
    }
    if (o.controllers.empty()) cli::fail("--controllers: empty list");
  }
  return o;
}

// What the summary keeps of one controller's runs: maxima, counts, printed-value percentiles and
// the three worst runs, so memory does not grow with the number of starts.
struct Tally {
  streaming::PrintedQuantiles reach{"%.2f"};  // reach time, +inf if not reached
  streaming::PrintedQuantiles switches{"%.0f"};
  streaming::PrintedQuantiles final_error{"%.3g"};
  streaming::PrintedQuantiles bound{"%.2f"};  // the start's rotate-drive-rotate time
  double excursion = 0, turn_rate = 0, winding = 0, command_ratio = 0;
  double wheel_slip = 0, saturated_pct = 0;  // an external plant's: max, and the sum of 100 shares
  long reached = 0, held = 0;
  // Worst first: not reached, then the largest final error, then the largest excursion; ties in
  // start order (a stable sort of all runs would give the same three).
  std::vector<std::pair<long, Outcome>> worst;

  // saturated_pct: 100 r.saturated, as the per-run CSV holds it (so --summarize sums the same
  // doubles; 100 (x / 100) need not be x).
  void add(long start, const Outcome& r, double t_bound, double run_saturated_pct) {
    bound.add(t_bound);
    command_ratio = std::max(command_ratio, r.command_ratio);
    reach.add(r.reached ? r.reach_time : std::numeric_limits<double>::infinity());
    switches.add(static_cast<double>(r.switches));
    final_error.add(r.final_error);
    excursion = std::max(excursion, r.excursion);
    turn_rate = std::max(turn_rate, r.turn_rate);
    winding = std::max(winding, r.winding);
    wheel_slip = std::max(wheel_slip, r.wheel_slip);
    saturated_pct += run_saturated_pct;
    reached += r.reached ? 1 : 0;
    held += r.held ? 1 : 0;
    const auto worse = [](const Outcome& x, const Outcome& y) {
      if (x.reached != y.reached) return !x.reached;
      if (x.final_error != y.final_error) return x.final_error > y.final_error;
      return x.excursion > y.excursion;
    };
    auto at = worst.begin();
    while (at != worst.end() && !worse(r, at->second)) ++at;
    if (at - worst.begin() < 3) worst.insert(at, {start, r});
    if (worst.size() > 3) worst.pop_back();
  }
};

// --summarize: the tallies of the runs in a per-run CSV, as compare() makes them while it runs.
// The CSV holds every value a tally reads exactly (%.17g, or the %.2f the tally rounds to), and
// rows in index order give the same order of add() as a run does; a row set that is not every
// start of every controller exactly once is refused, naming what is missing.
void summarize_runs(const Options& o, std::vector<Tally>& tallies) {
  std::ifstream in(o.summarize);
  std::string line;
  const std::string header = std::string(kRunHeader) + (o.plant ? kPlantRunColumns : "");
  if (!std::getline(in, line) || line != header) {
    cli::fail("--summarize: " + o.summarize + " is not a per-run CSV of these flags (header " +
              line + ")");
  }
  const long nc = static_cast<long>(o.controllers.size());
  long expected = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
    const std::size_t columns = o.plant ? 20 : 18;
    if (f.size() != columns) cli::fail("--summarize: a row of " + o.summarize + ": " + line);
    const long index = std::stol(f[0]);
    if (index != expected) {
      cli::fail("--summarize: " + o.summarize + " has run " + f[0] + " where run " +
                std::to_string(expected) + " belongs (a shard missing or repeated)");
    }
    const long c = index % nc, s = index / nc;
    if (f[2] != o.controllers[static_cast<std::size_t>(c)]->name || std::stol(f[3]) != s) {
      cli::fail("--summarize: run " + f[0] + " is " + f[2] + " from start " + f[3] +
                ", not what these flags give");
    }
    Outcome r;
    r.reached = f[7] == "1";
    r.reach_time = std::strtod(f[8].c_str(), nullptr);
    r.excursion = std::strtod(f[9].c_str(), nullptr);
    r.turn_rate = std::strtod(f[10].c_str(), nullptr);
    r.winding = std::strtod(f[11].c_str(), nullptr);
    r.switches = std::stol(f[12]);
    r.final_error = std::strtod(f[13].c_str(), nullptr);
    r.held = f[14] == "1";
    r.cause = f[15];
    r.command_ratio = std::strtod(f[17].c_str(), nullptr);
    double saturated_pct = 0;
    if (o.plant) {
      r.wheel_slip = std::strtod(f[18].c_str(), nullptr);
      saturated_pct = std::strtod(f[19].c_str(), nullptr);
      r.saturated = saturated_pct / 100;
    }
    tallies[static_cast<std::size_t>(c)].add(s, r, std::strtod(f[16].c_str(), nullptr),
                                             saturated_pct);
    ++expected;
  }
  if (expected != o.samples * nc) {
    cli::fail("--summarize: " + o.summarize + " has " + std::to_string(expected) + " of the " +
              std::to_string(o.samples * nc) + " runs of these flags (a shard missing)");
  }
}

int compare(const Options& o) {
  const long starts = o.shard < o.samples ? (o.samples - o.shard + o.shards - 1) / o.shards : 0;
  const auto start_of = [&](long s) { return o.shard + s * o.shards; };
  const long nc = static_cast<long>(o.controllers.size());
  std::vector<Tally> tallies(static_cast<std::size_t>(nc));
  std::atomic<long> done{0};
  const bool progress = o.progress == 1 || (o.progress == -1 && isatty(STDERR_FILENO));
  const char* robot = studies::drive_name(o.robot.drive);
  std::optional<streaming::AtomicFile> csv;
  if (!o.csv.empty()) {
    csv.emplace(o.csv, "--csv");
    csv->stream() << kRunHeader << (o.plant ? kPlantRunColumns : "") << '\n';
  }
  if (!o.summarize.empty()) {
    summarize_runs(o, tallies);
  } else {
    streaming::ProgressBar bar(progress, starts * nc, done, "runs");
    // Run i is start i / nc with controller i % nc; rows go out in that order as they complete.
    streaming::ordered_parallel<Outcome>(
        starts * nc, o.threads,
        [&](long i) {
          return run_controller(o, *o.controllers[static_cast<std::size_t>(i % nc)],
                                start_of(i / nc));
        },
        [&](long i, const Outcome& r) {
          const long s = start_of(i / nc), c = i % nc;
          const uc::Posed start = start_pose(o, s);
          const double t_bound = studies::time_bound(o.robot, start);
          const double saturated_pct = 100 * r.saturated;
          tallies[static_cast<std::size_t>(c)].add(s, r, t_bound, saturated_pct);
          if (!csv) return;
          char row[512];
          std::snprintf(row, sizeof row,
                        "%ld,%s,%s,%ld,%.9g,%.9g,%.9g,%d,%.2f,%.17g,%.17g,%.17g,%ld,%.17g,%d,%s,"
                        "%.2f,%.17g",
                        s * nc + c, robot, o.controllers[static_cast<std::size_t>(c)]->name, s,
                        start[0], start[1], start[2], r.reached ? 1 : 0, r.reach_time, r.excursion,
                        r.turn_rate, r.winding, r.switches, r.final_error, r.held ? 1 : 0,
                        r.cause.c_str(), t_bound, r.command_ratio);
          csv->stream() << row;
          if (o.plant) {
            std::snprintf(row, sizeof row, ",%.17g,%.17g", r.wheel_slip, saturated_pct);
            csv->stream() << row;
          }
          csv->stream() << '\n';
        },
        done);
    bar.finish();
  }

  std::ostringstream summary;
  summary << kSummaryHeader << (o.plant ? kPlantSummaryColumns : "") << '\n';
  std::printf(
      "%ld %s starts (shard %ld/%ld), seed %lu, %s robot, %g Hz, %s s, limits %g,%g, noise "
      "%g m %g deg, delay %ld\n",
      starts, o.starts.name.c_str(), o.shard, o.shards, o.scenario.seed, robot, o.robot.rate,
      o.scenario.auto_duration ? "auto" : format_time(o.scenario.duration).c_str(), o.robot.limit_a,
      o.robot.limit_b, o.scenario.noise_xy, o.scenario.noise_theta_deg, o.scenario.delay);
  if (o.robot.drive == studies::Drive::kForce) {
    std::printf("m %g kg, I %g kg m^2, speeds kept to %g m/s, %g rad/s\n", o.robot.mass,
                o.robot.inertia, o.robot.speed_cap, o.robot.turn_cap);
    if (o.robot.observer_ratio > 0) {
      std::printf("practical: disturbance observer, b_d = %g min(b_v, b_w)\n",
                  o.robot.observer_ratio);
    }
  }
  if (o.robot.stop_position > 0) {
    std::printf("practical: stops within %g m and %g deg\n", o.robot.stop_position,
                o.robot.stop_heading * 180 / studies::kPi);
  }
  std::printf("%-14s %8s %7s %7s %6s %9s %9s %8s %9s %10s %7s %7s\n", "controller", "reached",
              "t50", "t90", "/bound", "excursion", "turn rate", "winding", "switches", "final p90",
              "held", "command");
  for (long c = 0; c < nc; ++c) {
    const Tally& t = tallies[static_cast<std::size_t>(c)];
    const auto n = static_cast<double>(starts);
    const double pct = 100.0 * static_cast<double>(t.reached) / n;
    const std::string t50 = format_time(t.reach.percentile(50));
    const std::string t90 = format_time(t.reach.percentile(90));
    const double t90_bound = t.bound.percentile(90);
    const double ratio = t90_bound > 0 ? t.reach.percentile(90) / t90_bound
                                       : std::numeric_limits<double>::quiet_NaN();
    char ratio_text[32] = "";
    if (std::isfinite(ratio)) std::snprintf(ratio_text, sizeof ratio_text, "%.2f", ratio);
    const char* name = o.controllers[static_cast<std::size_t>(c)]->name;
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%ld,%.1f,%s,%s,%.3f,%.3f,%.3f,%.0f,%.3g,%.1f,%s,%s,%.3f",
                  robot, name, starts, pct, t50.c_str(), t90.c_str(), t.excursion, t.turn_rate,
                  t.winding, t.switches.percentile(99), t.final_error.percentile(90),
                  100.0 * static_cast<double>(t.held) / n, format_time(t90_bound).c_str(),
                  ratio_text, t.command_ratio);
    summary << row;
    if (o.plant) {
      std::snprintf(row, sizeof row, ",%.4g,%.2f", t.wheel_slip, t.saturated_pct / n);
      summary << row;
    }
    summary << '\n';
    std::printf("%-14s %7.1f%% %7s %7s %6s %9.3f %9.3f %8.3f %9.0f %10.3g %6.1f%% %7.3f\n", name,
                pct, t50.empty() ? "-" : t50.c_str(), t90.empty() ? "-" : t90.c_str(),
                ratio_text[0] == 0 ? "-" : ratio_text, t.excursion, t.turn_rate, t.winding,
                t.switches.percentile(99), t.final_error.percentile(90),
                100.0 * static_cast<double>(t.held) / n, t.command_ratio);
  }
  if (o.plant) {
    std::printf("on %s: wheel slip max [m/s], updates with a wheel at its torque limit [%%]:\n",
                o.plant->name().c_str());
    for (long c = 0; c < nc; ++c) {
      const Tally& t = tallies[static_cast<std::size_t>(c)];
      std::printf("%-14s %9.4g %6.2f%%\n", o.controllers[static_cast<std::size_t>(c)]->name,
                  t.wheel_slip, t.saturated_pct / static_cast<double>(starts));
    }
  }
  std::printf("t90_bound (rotate-drive-rotate within the limits): %s s\n",
              format_time(tallies.empty() ? 0.0 : tallies[0].bound.percentile(90)).c_str());
  if (!o.summary.empty()) {
    streaming::AtomicFile out(o.summary, "--summary");
    out.stream() << summary.str();
    out.commit();
  }
  if (csv) csv->commit();
  if (!o.paths.empty()) {
    streaming::AtomicFile file(o.paths, "--paths");
    std::ofstream& out = file.stream();
    out << "controller,index,t,x,y,theta\n";
    for (long c = 0; c < nc; ++c) {
      const studies::Controller& controller = *o.controllers[static_cast<std::size_t>(c)];
      const char* name = controller.name;
      for (const auto& [s, outcome] : tallies[static_cast<std::size_t>(c)].worst) {
        studies::Path path;
        run_controller(o, controller, s, &path);
        for (const auto& p : path) {
          char row[256];
          std::snprintf(row, sizeof row, "%s,%ld,%.2f,%.6g,%.6g,%.6g", name, s, p[0], p[1], p[2],
                        p[3]);
          out << row << '\n';
        }
      }
    }
    file.commit();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return compare(parse(argc, argv));
  } catch (const std::exception& e) {
    cli::fail(e.what());
  }
}
