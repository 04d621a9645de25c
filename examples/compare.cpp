// Head to head: the paper's switched controllers and the controllers a robot developer already
// knows (examples/baselines: Nav2's graceful controller, the polar move-to-pose law), on the same
// seeded starts, robot, control rate, limits, noise and delay. One table row per controller,
// a summary CSV and a per-run CSV (shards merge with `sweep merge`).
#include <unistd.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "baselines/graceful.hpp"
#include "baselines/polar.hpp"
#include "cli.hpp"
#include "streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kPi = EIGEN_PI;
constexpr double kPhysicsDt = 1e-3;
constexpr double kStartRadius = 10.0;   // starts uniform over the disc of this radius [m]
constexpr double kHeldPosition = 0.03;  // held: within 3 cm and 3 degrees over the last 10 s
constexpr double kHeldHeading = 3 * kPi / 180;
constexpr double kHeldWindow = 10.0;
constexpr int kSettleUpdates = 3;  // practical: the goal latches after 3 updates within tolerance
constexpr double kTrackingGain = 200.0;  // F = 200 (v_ref - v), N = 200 (w_ref - w): Table 1
const uc::VelocityLimitsd kReferenceLimits{1.0, 2.0, uc::LimitMode::kPreserveDirection};

constexpr const char* kSummaryHeader =
    "robot,controller,samples,reached_pct,t50,t90,max_excursion_ratio,max_turn_rate,"
    "max_winding_turns,switches_p99,final_error_p90,held_pct";
constexpr const char* kRunHeader =
    "index,robot,controller,start,x0,y0,theta0,reached,reach_time,excursion_ratio,"
    "max_turn_rate,winding_turns,switches,final_error,held,cause";

struct Options {
  bool dynamic = false;
  std::vector<std::string> controllers;
  long samples = 1000;
  unsigned long seed = 1;
  double rate = 100;
  double duration = 60;
  double limit_a = 0, limit_b = 0;  // 0: the robot's default limits below
  double noise_xy = 0, noise_theta_deg = 0;
  long delay = 0;
  double mass_factor = 1, inertia_factor = 1;  // the controller's m and I over the robot's
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  long shard = 0, shards = 1;
  std::string summary, csv, paths;
  int progress = -1;
};

struct Outcome {
  bool reached = false;
  double reach_time = -1;
  double excursion = 0;  // max distance / max(start distance, 1 m)
  double turn_rate = 0;  // max |omega| [rad/s]
  double winding = 0;    // max |theta(t) - theta(0)| / 2 pi
  long switches = 0;
  double final_error = 0;
  bool held = false;
  std::string cause;  // empty when reached
};

uc::Posed start_pose(const Options& o, long k) {
  std::seed_seq seq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(k)};
  std::mt19937_64 gen(seq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double radius = kStartRadius * std::sqrt(unit(gen));
  const double bearing = 2 * kPi * unit(gen);
  return {radius * std::cos(bearing), radius * std::sin(bearing),
          uc::wrap_angle(2 * kPi * unit(gen))};
}

// A kinematic loop (pose -> (v, w)) on the dynamic robot: its (v, w), limited to the kinematic
// robot's |v| <= 1 m/s and |w| <= 2 rad/s (direction kept), tracked by the library's
// velocity-tracking feedback, F = 200 (v_ref - v), N = 200 (w_ref - w).
template <typename KinematicLoop>
class TrackedLoop {
 public:
  using State = uc::DynamicStated;
  using Input = uc::Wrenchd;
  using Output = baselines::LoopOutput<Input>;
  explicit TrackedLoop(KinematicLoop loop) : loop_(std::move(loop)) {}
  void set_goal(const uc::Posed& goal) { loop_.set_goal(goal); }
  Output update(double t, const State& measured) {
    const auto out = loop_.update(t, uc::Posed(measured.head<3>()));
    const uc::Velocityd reference = uc::limit(out.command, kReferenceLimits);
    return {Input(kTrackingGain * (reference[0] - measured[3]),
                  kTrackingGain * (reference[1] - measured[4])),
            out.law, out.status};
  }

 private:
  KinematicLoop loop_;
};

// (t, x, y, theta) of a run at 10 Hz, for --paths.
using Path = std::vector<std::array<double, 4>>;

template <typename Model, typename Loop, typename Limit>
Outcome run_one(const Options& o, const Model& model, Loop& loop, const uc::Posed& start,
                long index, const Limit& limit, Path* path) {
  using State = typename Model::State;
  using Input = typename Model::Input;
  std::seed_seq seq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(index), 7UL};
  std::mt19937_64 gen(seq);
  std::normal_distribution<double> gauss(0.0, 1.0);
  State initial = State::Zero();
  initial.template head<3>() = start;
  const double start_distance = std::hypot(start[0], start[1]);
  uc::SampledSimulationOptionsd options;
  options.control_period = 1.0 / o.rate;
  options.physics_dt = std::min(kPhysicsDt, options.control_period);
  options.duration = o.duration;
  const uc::GoalTolerance<double> goal;  // 1 cm and 1 degree
  const auto measure = [&](double, const State& s) {
    State m = s;
    if (o.noise_xy > 0 || o.noise_theta_deg > 0) {
      m[0] += o.noise_xy * gauss(gen);
      m[1] += o.noise_xy * gauss(gen);
      m[2] += o.noise_theta_deg * kPi / 180 * gauss(gen);
    }
    return m;
  };
  std::deque<Input> pending(static_cast<std::size_t>(o.delay), Input::Zero());
  const auto actuate = [&](double, const State&, const Input& command) {
    pending.push_back(limit(command));
    Input out = pending.front();
    pending.pop_front();
    return out;
  };
  Outcome r;
  bool inside = false, first = true, held = true;
  uc::Law last_law = uc::Law::kSingularity;
  const auto observe = [&](const auto& record) {
    const State& s = record.state;
    if (path != nullptr &&
        std::lround(record.t * o.rate) % std::max(1L, std::lround(o.rate / 10)) == 0) {
      path->push_back({record.t, s[0], s[1], s[2]});
    }
    const double distance = std::hypot(s[0], s[1]);
    r.excursion = std::max(r.excursion, distance / std::max(start_distance, 1.0));
    double w = 0;  // the true turning rate: the state's on the dynamic robot, the input's else
    if constexpr (std::is_same_v<State, uc::DynamicStated>) {
      w = s[uc::state_index::kOmega];
    } else {
      w = record.applied[uc::input_index::kAngular];
    }
    r.turn_rate = std::max(r.turn_rate, std::abs(w));
    r.winding = std::max(r.winding, std::abs(s[2] - start[2]) / (2 * kPi));
    const bool within = goal.contains(uc::Posed(s.template head<3>()));
    if (within && !inside) r.reach_time = record.t;
    inside = within;
    if (!first && record.law != last_law) ++r.switches;
    first = false;
    last_law = record.law;
    if (record.t >= o.duration - kHeldWindow) {
      held = held && distance <= kHeldPosition && std::abs(uc::wrap_angle(s[2])) <= kHeldHeading;
    }
  };
  const State end = uc::run_sampled(model, loop, initial, options, measure, actuate, observe);
  const bool finite = end.allFinite();
  r.final_error = finite ? std::hypot(end[0], end[1]) : std::numeric_limits<double>::infinity();
  r.reached = finite && inside && goal.contains(uc::Posed(end.template head<3>()));
  r.held = finite && held;
  if (!r.reached) {
    r.reach_time = -1;
    r.cause = !finite                ? "non-finite"
              : r.excursion > 2      ? "excursion"
              : r.winding > 2        ? "winding"
              : r.switches > 10      ? "chatter"
              : r.final_error > 0.05 ? "not-converged"
                                     : "not-settled";
  }
  return r;
}

// The practical mode's loop on either robot: it stops at the goal once kSettleUpdates
// consecutive updates are within tolerance (so measurement noise cannot latch the stop early).
uc::ControlLoopParamsd practical_loop_params() {
  uc::ControlLoopParamsd p;
  p.stop_at_goal = true;
  p.settle_updates = kSettleUpdates;
  return p;
}

Outcome run_controller(const Options& o, const std::string& name, long index,
                       Path* path = nullptr) {
  const uc::Posed start = start_pose(o, index);
  const uc::Posed origin = uc::Posed::Zero();
  if (!o.dynamic) {
    const uc::KinematicModeld model;
    const uc::VelocityLimitsd limits{o.limit_a, o.limit_b, uc::LimitMode::kPreserveDirection};
    const auto limit = [&](const uc::Velocityd& c) { return uc::limit(c, limits); };
    if (name == "paper") {
      uc::ControlLoop<uc::KinematicControllerd> loop;
      return run_one(o, model, loop, start, index, limit, path);
    }
    if (name == "practical") {
      uc::KinematicRobotd robot;
      robot.max_speed = o.limit_a;
      robot.max_turn_rate = o.limit_b;
      robot.control_period = 1.0 / o.rate;
      uc::ControlLoop<uc::PracticalKinematicControllerd> loop(uc::tune_practical(robot),
                                                              practical_loop_params());
      return run_one(o, model, loop, start, index, limit, path);
    }
    if (name == "graceful") {
      baselines::GracefulParams p;
      p.v_linear_max = o.limit_a;
      p.v_angular_max = o.limit_b;
      p.xy_goal_tolerance = 0.01;
      p.yaw_goal_tolerance = kPi / 180;
      baselines::GracefulLoop loop(p);
      loop.set_goal(origin);
      return run_one(o, model, loop, start, index, limit, path);
    }
    // PythonRobotics' own clipping (15 m/s, 7 rad/s) stays; the robot's limits apply to it as to
    // every controller. Its 1 mm stop belongs to move_to_pose.py's simulation, not to the law.
    baselines::PolarParams p;
    p.goal_distance = 0;
    baselines::PolarLoop loop(p);
    loop.set_goal(origin);
    return run_one(o, model, loop, start, index, limit, path);
  }
  const uc::DynamicModeld model;  // Table 1: m = 10 kg, I = 15 kg m^2
  const uc::WrenchLimitsd limits{o.limit_a, o.limit_b, uc::LimitMode::kClamp};
  const auto limit = [&](const uc::Wrenchd& c) { return uc::limit(c, limits); };
  if (name == "paper") {
    uc::DynamicControllerParamsd p;
    p.model.mass *= o.mass_factor;
    p.model.inertia *= o.inertia_factor;
    uc::ControlLoop<uc::DynamicControllerd> loop(p);
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "practical") {
    uc::DynamicRobotd robot;  // speeds as on the kinematic robot
    robot.model.mass *= o.mass_factor;
    robot.model.inertia *= o.inertia_factor;
    robot.max_force = o.limit_a;
    robot.max_torque = o.limit_b;
    robot.max_speed = kReferenceLimits.max_speed;
    robot.max_turn_rate = kReferenceLimits.max_turn_rate;
    robot.control_period = 1.0 / o.rate;
    uc::ControlLoop<uc::PracticalDynamicControllerd> loop(uc::tune_practical(robot),
                                                          practical_loop_params());
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "paper-tracked") {
    uc::ControlLoop<uc::TrackedKinematicControllerd> loop;
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "graceful") {
    baselines::GracefulParams p;  // speeds as on the kinematic robot
    p.v_linear_max = kReferenceLimits.max_speed;
    p.v_angular_max = kReferenceLimits.max_turn_rate;
    p.xy_goal_tolerance = 0.01;
    p.yaw_goal_tolerance = kPi / 180;
    baselines::GracefulLoop kinematic(p);
    kinematic.set_goal(origin);
    TrackedLoop<baselines::GracefulLoop> loop(kinematic);
    return run_one(o, model, loop, start, index, limit, path);
  }
  baselines::PolarParams p;  // as on the kinematic robot; its (v, w) tracked, then limited
  p.goal_distance = 0;
  baselines::PolarLoop kinematic(p);
  kinematic.set_goal(origin);
  TrackedLoop<baselines::PolarLoop> loop(kinematic);
  return run_one(o, model, loop, start, index, limit, path);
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
  std::string robot = "kinematic";
  app.add_option("--robot", robot, "kinematic | dynamic (m = 10 kg, I = 15 kg m^2)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}))
      ->capture_default_str();
  std::string controllers;
  app.add_option(
      "--controllers", controllers,
      "comma-separated: practical, paper, paper-tracked (dynamic robot), graceful, polar "
      "(default: all for the robot)");
  double samples = 1000, seed = 1, threads = o.threads, delay = 0;
  app.add_option("--samples", samples, "start poses")
      ->check(cli::whole_number(1, 1e8))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the starts and the noise")
      ->check(cli::whole_number(0, 1e15))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--rate", o.rate, "control rate [Hz], 1..1000")
      ->check(
          cli::number([](double v) { return v >= 1 && v <= 1000; }, "must be within 1..1000 Hz"))
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time per run [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--limits",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--limits", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--limits", "must be > 0, got " + text);
           o.limit_a = v[0];
           o.limit_b = v[1];
         },
         "|v|,|w| (kinematic, default 1,2) or |F|,|N| (dynamic, default 20,20)")
      ->type_name("A,B");
  app.add_option_function<std::string>(
         "--noise",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--noise", text, 2);
           if (v[0] < 0 || v[1] < 0)
             throw CLI::ValidationError("--noise", "must be >= 0, got " + text);
           o.noise_xy = v[0];
           o.noise_theta_deg = v[1];
         },
         "measurement noise: sigma of x, y [m] and of theta [deg] (default: 0,0)")
      ->type_name("SXY,STH");
  app.add_option_function<std::string>(
         "--model-error",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--model-error", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--model-error", "must be > 0, got " + text);
           o.mass_factor = v[0];
           o.inertia_factor = v[1];
         },
         "dynamic robot: the controllers' m and I are the robot's times these factors "
         "(default: 1,1)")
      ->type_name("FM,FI");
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
  app.add_option("--paths", o.paths,
                 "the paths (t, x, y, theta at 10 Hz) of each controller's three worst runs");
  std::string progress = "auto";
  app.add_option("--progress", progress, "auto (on a terminal) | on | off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cli::parse(app, argc, argv);
  o.dynamic = robot == "dynamic";
  o.samples = static_cast<long>(samples);
  o.seed = static_cast<unsigned long>(seed);
  o.threads = static_cast<unsigned>(threads);
  o.delay = static_cast<long>(delay);
  o.progress = progress == "auto" ? -1 : progress == "on" ? 1 : 0;
  if (o.limit_a == 0) {
    o.limit_a = o.dynamic ? 20 : 1;
    o.limit_b = o.dynamic ? 20 : 2;
  }
  const std::vector<std::string> known =
      o.dynamic
          ? std::vector<std::string>{"practical", "paper", "paper-tracked", "graceful", "polar"}
          : std::vector<std::string>{"practical", "paper", "graceful", "polar"};
  if (controllers.empty()) {
    o.controllers = known;
  } else {
    std::stringstream list(controllers);
    std::string name;
    while (std::getline(list, name, ',')) {
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string message = "--controllers: unknown controller '" + name;
        message += "' for the ";
        message += robot;
        cli::fail(message + " robot");
      }
      o.controllers.push_back(name);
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
  double excursion = 0, turn_rate = 0, winding = 0;
  long reached = 0, held = 0;
  // Worst first: not reached, then the largest final error, then the largest excursion; ties in
  // start order (a stable sort of all runs would give the same three).
  std::vector<std::pair<long, Outcome>> worst;

  void add(long start, const Outcome& r) {
    reach.add(r.reached ? r.reach_time : std::numeric_limits<double>::infinity());
    switches.add(static_cast<double>(r.switches));
    final_error.add(r.final_error);
    excursion = std::max(excursion, r.excursion);
    turn_rate = std::max(turn_rate, r.turn_rate);
    winding = std::max(winding, r.winding);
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

int compare(const Options& o) {
  const long starts = o.shard < o.samples ? (o.samples - o.shard + o.shards - 1) / o.shards : 0;
  const auto start_of = [&](long s) { return o.shard + s * o.shards; };
  const long nc = static_cast<long>(o.controllers.size());
  std::vector<Tally> tallies(static_cast<std::size_t>(nc));
  std::atomic<long> done{0};
  const bool progress = o.progress == 1 || (o.progress == -1 && isatty(STDERR_FILENO));
  const char* robot = o.dynamic ? "dynamic" : "kinematic";
  std::optional<streaming::AtomicFile> csv;
  if (!o.csv.empty()) {
    csv.emplace(o.csv, "--csv");
    csv->stream() << kRunHeader << '\n';
  }
  streaming::ProgressBar bar(progress, starts * nc, done, "runs");
  // Run i is start i / nc with controller i % nc; rows go out in that order as they complete.
  streaming::ordered_parallel<Outcome>(
      starts * nc, o.threads,
      [&](long i) {
        return run_controller(o, o.controllers[static_cast<std::size_t>(i % nc)], start_of(i / nc));
      },
      [&](long i, const Outcome& r) {
        const long s = start_of(i / nc), c = i % nc;
        tallies[static_cast<std::size_t>(c)].add(s, r);
        if (!csv) return;
        const uc::Posed start = start_pose(o, s);
        char row[512];
        std::snprintf(
            row, sizeof row, "%ld,%s,%s,%ld,%.9g,%.9g,%.9g,%d,%.2f,%.6g,%.6g,%.6g,%ld,%.6g,%d,%s",
            s * nc + c, robot, o.controllers[static_cast<std::size_t>(c)].c_str(), s, start[0],
            start[1], start[2], r.reached ? 1 : 0, r.reach_time, r.excursion, r.turn_rate,
            r.winding, r.switches, r.final_error, r.held ? 1 : 0, r.cause.c_str());
        csv->stream() << row << '\n';
      },
      done);
  bar.finish();

  std::ostringstream summary;
  summary << kSummaryHeader << '\n';
  std::printf(
      "%ld starts (shard %ld/%ld), seed %lu, %s robot, %g Hz, %g s, limits %g,%g, noise "
      "%g m %g deg, delay %ld\n",
      starts, o.shard, o.shards, o.seed, robot, o.rate, o.duration, o.limit_a, o.limit_b,
      o.noise_xy, o.noise_theta_deg, o.delay);
  std::printf("%-14s %8s %7s %7s %9s %9s %8s %9s %10s %7s\n", "controller", "reached", "t50", "t90",
              "excursion", "turn rate", "winding", "switches", "final p90", "held");
  for (long c = 0; c < nc; ++c) {
    const Tally& t = tallies[static_cast<std::size_t>(c)];
    const auto n = static_cast<double>(starts);
    const double pct = 100.0 * static_cast<double>(t.reached) / n;
    const std::string t50 = format_time(t.reach.percentile(50));
    const std::string t90 = format_time(t.reach.percentile(90));
    const char* name = o.controllers[static_cast<std::size_t>(c)].c_str();
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%ld,%.1f,%s,%s,%.3f,%.3f,%.3f,%.0f,%.3g,%.1f", robot,
                  name, starts, pct, t50.c_str(), t90.c_str(), t.excursion, t.turn_rate, t.winding,
                  t.switches.percentile(99), t.final_error.percentile(90),
                  100.0 * static_cast<double>(t.held) / n);
    summary << row << '\n';
    std::printf("%-14s %7.1f%% %7s %7s %9.3f %9.3f %8.3f %9.0f %10.3g %6.1f%%\n", name, pct,
                t50.empty() ? "-" : t50.c_str(), t90.empty() ? "-" : t90.c_str(), t.excursion,
                t.turn_rate, t.winding, t.switches.percentile(99), t.final_error.percentile(90),
                100.0 * static_cast<double>(t.held) / n);
  }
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
      const std::string& name = o.controllers[static_cast<std::size_t>(c)];
      for (const auto& [s, outcome] : tallies[static_cast<std::size_t>(c)].worst) {
        Path path;
        run_controller(o, name, s, &path);
        for (const auto& p : path) {
          char row[256];
          std::snprintf(row, sizeof row, "%s,%ld,%.2f,%.6g,%.6g,%.6g", name.c_str(), s, p[0], p[1],
                        p[2], p[3]);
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
