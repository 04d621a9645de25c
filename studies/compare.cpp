// Head to head: the paper's switched controllers and the controllers a robot developer already
// knows (studies/baselines: Nav2's graceful controller, the polar move-to-pose law), on the same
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
#include "core/cli.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kPi = EIGEN_PI;
constexpr double kPhysicsDt = 1e-3;
constexpr double kStartRadius = 10.0;   // starts uniform over the disc of this radius [m]
constexpr double kHeldPosition = 0.03;  // held: within 3 cm and 3 degrees over the last 10 s
constexpr double kHeldHeading = 3 * kPi / 180;
constexpr double kHeldWindow = 10.0;
constexpr double kTrackingGain = 200.0;  // F = 200 (v_ref - v), N = 200 (w_ref - w): Table 1

constexpr const char* kSummaryHeader =
    "robot,controller,samples,reached_pct,t50,t90,max_excursion_ratio,max_turn_rate,"
    "max_winding_turns,switches_p99,final_error_p90,held_pct,t90_bound,t90_over_bound,"
    "max_command_ratio";
constexpr const char* kRunHeader =
    "index,robot,controller,start,x0,y0,theta0,reached,reach_time,excursion_ratio,"
    "max_turn_rate,winding_turns,switches,final_error,held,cause,t_bound";

struct Options {
  bool dynamic = false;
  std::vector<std::string> controllers;
  long samples = 1000;
  unsigned long seed = 1;
  double rate = 100;
  double duration = 60;
  double limit_a = 0, limit_b = 0;          // 0: the robot's default limits below
  double speed_cap = 1, turn_cap = 2;       // dynamic robot: the speeds its controllers keep to
  double mass = 10, inertia = 15;           // dynamic robot: Table 1
  std::string starts = "disc";              // the start family
  double radius_min = -1, radius_max = -1;  // < 0: the family's own
  bool auto_duration = true;                // per start: max(60 s, 3 t_bound + 20 s)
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
  double command_ratio = 0;  // max |command| / its bound over both channels (<= 1: within)
  std::string cause;         // empty when reached
};

// The start families: where users' robots start from (goal at the origin, heading 0).
//   disc:    uniform over the disc of radius 10 m, any heading (the default);
//   near:    0.02-0.5 m, uniform over the annulus, any heading;
//   lateral: beside the goal at its heading, x = 0, theta = 0, |y| uniform in 0.001-1 m (the
//            paper's parking problem);
//   far:     20-50 m, uniform over the annulus, any heading;
//   away:    as disc, facing away from the goal's heading (theta within 45 degrees of pi).
// --radius replaces the family's distance range (for lateral: the range of |y|).
std::pair<double, double> radius_range(const Options& o) {
  std::pair<double, double> range{0.0, kStartRadius};
  if (o.starts == "near") range = {0.02, 0.5};
  if (o.starts == "lateral") range = {0.001, 1.0};
  if (o.starts == "far") range = {20.0, 50.0};
  if (o.radius_min >= 0) range = {o.radius_min, o.radius_max};
  return range;
}

uc::Posed start_pose(const Options& o, long k) {
  std::seed_seq seq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(k)};
  std::mt19937_64 gen(seq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto [r0, r1] = radius_range(o);
  if (o.starts == "lateral") {
    const double offset = r0 + (r1 - r0) * unit(gen);
    return {0.0, unit(gen) < 0.5 ? -offset : offset, 0.0};
  }
  // Area-uniform between r0 and r1 (for r0 = 0 and the default radius: the original sampler).
  const double radius = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * unit(gen));
  const double bearing = 2 * kPi * unit(gen);
  const double heading =
      o.starts == "away" ? kPi + (unit(gen) - 0.5) * kPi / 2 : 2 * kPi * unit(gen);
  return {radius * std::cos(bearing), radius * std::sin(bearing), uc::wrap_angle(heading)};
}

// Rest to rest over a distance (or angle) d with acceleration a and speed cap v: bang-bang,
// with a cruise at v where d is long enough; d / v where the acceleration is unbounded.
double move_time(double d, double a, double v) {
  if (!(a < std::numeric_limits<double>::infinity())) return d / v;
  return d <= v * v / a ? 2 * std::sqrt(d / a) : d / v + v / a;
}

// The rotate-drive-rotate time within the robot's limits, forwards or backwards, whichever is
// shorter: turn towards the goal, drive straight, turn to the goal's heading (rest to rest on
// the dynamic robot). A reference time of the simplest manoeuvre, not the optimum: turning while
// driving beats it from small sideways offsets.
double time_bound(const Options& o, const uc::Posed& start) {
  const double inf = std::numeric_limits<double>::infinity();
  const double v = o.dynamic ? o.speed_cap : o.limit_a, w = o.dynamic ? o.turn_cap : o.limit_b;
  const double a = o.dynamic ? o.limit_a / o.mass : inf,
               alpha = o.dynamic ? o.limit_b / o.inertia : inf;
  const double d = std::hypot(start[0], start[1]);
  if (d == 0) return move_time(std::abs(start[2]), alpha, w);
  double best = inf;
  for (const double reverse : {0.0, kPi}) {
    const double travel = uc::wrap_angle(std::atan2(-start[1], -start[0]) + reverse);
    const double t = move_time(std::abs(uc::wrap_angle(travel - start[2])), alpha, w) +
                     move_time(d, a, v) + move_time(std::abs(uc::wrap_angle(-travel)), alpha, w);
    best = std::min(best, t);
  }
  return best;
}

// A kinematic loop (pose -> (v, w)) on the dynamic robot: its (v, w), limited to the speeds the
// dynamic robot keeps to (--speeds, direction kept), tracked by the library's velocity-tracking
// feedback, F = 200 (v_ref - v), N = 200 (w_ref - w).
template <typename KinematicLoop>
class TrackedLoop {
 public:
  using State = uc::DynamicStated;
  using Input = uc::Wrenchd;
  using Output = baselines::LoopOutput<Input>;
  TrackedLoop(KinematicLoop loop, const uc::VelocityLimitsd& limits)
      : loop_(std::move(loop)), limits_(limits) {}
  void set_goal(const uc::Posed& goal) { loop_.set_goal(goal); }
  Output update(double t, const State& measured) {
    const auto out = loop_.update(t, uc::Posed(measured.head<3>()));
    const uc::Velocityd reference = uc::limit(out.command, limits_);
    return {Input(kTrackingGain * (reference[0] - measured[3]),
                  kTrackingGain * (reference[1] - measured[4])),
            out.law, out.status};
  }

 private:
  KinematicLoop loop_;
  uc::VelocityLimitsd limits_;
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
  options.duration =
      o.auto_duration ? std::max(o.duration, 3 * time_bound(o, start) + 20) : o.duration;
  const double duration = options.duration;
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
  Outcome r;
  const double bound_a = o.limit_a, bound_b = o.limit_b;
  const auto actuate = [&](double, const State&, const Input& command) {
    r.command_ratio = std::max(
        r.command_ratio, std::max(std::abs(command[0]) / bound_a, std::abs(command[1]) / bound_b));
    if (!command.allFinite()) r.command_ratio = std::numeric_limits<double>::infinity();
    pending.push_back(limit(command));
    Input out = pending.front();
    pending.pop_front();
    return out;
  };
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
    if (record.t >= duration - kHeldWindow) {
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
      robot.position_noise = o.noise_xy;  // the tuner raises the noise floor with it
      uc::ControlLoop<uc::PracticalKinematicControllerd> loop(uc::tune_practical(robot),
                                                              uc::practical_loop_params<double>());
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
  const uc::DynamicModeld model(uc::DynamicModelParamsd{o.mass, o.inertia});
  const uc::WrenchLimitsd limits{o.limit_a, o.limit_b, uc::LimitMode::kClamp};
  const auto limit = [&](const uc::Wrenchd& c) { return uc::limit(c, limits); };
  const uc::VelocityLimitsd speeds{o.speed_cap, o.turn_cap, uc::LimitMode::kPreserveDirection};
  if (name == "paper") {
    uc::DynamicControllerParamsd p;
    p.model.mass = o.mass * o.mass_factor;
    p.model.inertia = o.inertia * o.inertia_factor;
    uc::ControlLoop<uc::DynamicControllerd> loop(p);
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "practical") {
    uc::DynamicRobotd robot;  // tuned for the robot; --model-error is the estimate's error
    robot.model.mass = o.mass;
    robot.model.inertia = o.inertia;
    robot.max_force = o.limit_a;
    robot.max_torque = o.limit_b;
    robot.max_speed = o.speed_cap;
    robot.max_turn_rate = o.turn_cap;
    robot.control_period = 1.0 / o.rate;
    robot.position_noise = o.noise_xy;  // the tuner raises the noise floor with it
    uc::PracticalDynamicParamsd params = uc::tune_practical(robot);
    params.model.mass *= o.mass_factor;
    params.model.inertia *= o.inertia_factor;
    uc::ControlLoop<uc::PracticalDynamicControllerd> loop(params,
                                                          uc::practical_loop_params<double>());
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "paper-tracked") {
    uc::ControlLoop<uc::TrackedKinematicControllerd> loop;
    return run_one(o, model, loop, start, index, limit, path);
  }
  if (name == "graceful") {
    baselines::GracefulParams p;  // the speeds the dynamic robot keeps to
    p.v_linear_max = o.speed_cap;
    p.v_angular_max = o.turn_cap;
    p.xy_goal_tolerance = 0.01;
    p.yaw_goal_tolerance = kPi / 180;
    baselines::GracefulLoop kinematic(p);
    kinematic.set_goal(origin);
    TrackedLoop<baselines::GracefulLoop> loop(kinematic, speeds);
    return run_one(o, model, loop, start, index, limit, path);
  }
  baselines::PolarParams p;  // as on the kinematic robot; its (v, w) tracked, then limited
  p.goal_distance = 0;
  baselines::PolarLoop kinematic(p);
  kinematic.set_goal(origin);
  TrackedLoop<baselines::PolarLoop> loop(kinematic, speeds);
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
  app.add_option_function<double>(
         "--duration",
         [&o](double d) {
           o.duration = d;
           o.auto_duration = false;
         },
         "simulated time per run [s] > 0 (default: max(60, 3 t_bound + 20) for each start)")
      ->check(cli::positive());
  app.add_option("--starts", o.starts,
                 "disc (0-10 m, any heading) | near (0.02-0.5 m) | lateral (x = 0, theta = 0, "
                 "|y| 0.001-1 m) | far (20-50 m) | away (as disc, facing away from the goal's "
                 "heading)")
      ->check(CLI::IsMember({"disc", "near", "lateral", "far", "away"}))
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--radius",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--radius", text, 2);
           if (!(v[0] >= 0) || !(v[1] > v[0]))
             throw CLI::ValidationError("--radius", "must be 0 <= MIN < MAX, got " + text);
           o.radius_min = v[0];
           o.radius_max = v[1];
         },
         "the family's distance range from the goal [m] (lateral: of |y|)")
      ->type_name("MIN,MAX");
  app.add_option_function<std::string>(
         "--speeds",
         [&o](const std::string& text) {
           const std::vector<double> v = cli::parse_list("--speeds", text, 2);
           if (!(v[0] > 0) || !(v[1] > 0))
             throw CLI::ValidationError("--speeds", "must be > 0, got " + text);
           o.speed_cap = v[0];
           o.turn_cap = v[1];
         },
         "dynamic robot: the |v| [m/s], |w| [rad/s] its controllers keep to (default 1,2)")
      ->type_name("V,W");
  app.add_option("--mass", o.mass, "dynamic robot: m [kg] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--inertia", o.inertia, "dynamic robot: I [kg m^2] > 0")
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
  streaming::PrintedQuantiles bound{"%.2f"};  // the start's rotate-drive-rotate time
  double excursion = 0, turn_rate = 0, winding = 0, command_ratio = 0;
  long reached = 0, held = 0;
  // Worst first: not reached, then the largest final error, then the largest excursion; ties in
  // start order (a stable sort of all runs would give the same three).
  std::vector<std::pair<long, Outcome>> worst;

  void add(long start, const Outcome& r, double t_bound) {
    bound.add(t_bound);
    command_ratio = std::max(command_ratio, r.command_ratio);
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
        const uc::Posed start = start_pose(o, s);
        const double t_bound = time_bound(o, start);
        tallies[static_cast<std::size_t>(c)].add(s, r, t_bound);
        if (!csv) return;
        char row[512];
        std::snprintf(row, sizeof row,
                      "%ld,%s,%s,%ld,%.9g,%.9g,%.9g,%d,%.2f,%.6g,%.6g,%.6g,%ld,%.6g,%d,%s,%.2f",
                      s * nc + c, robot, o.controllers[static_cast<std::size_t>(c)].c_str(), s,
                      start[0], start[1], start[2], r.reached ? 1 : 0, r.reach_time, r.excursion,
                      r.turn_rate, r.winding, r.switches, r.final_error, r.held ? 1 : 0,
                      r.cause.c_str(), t_bound);
        csv->stream() << row << '\n';
      },
      done);
  bar.finish();

  std::ostringstream summary;
  summary << kSummaryHeader << '\n';
  std::printf(
      "%ld %s starts (shard %ld/%ld), seed %lu, %s robot, %g Hz, %s s, limits %g,%g, noise "
      "%g m %g deg, delay %ld\n",
      starts, o.starts.c_str(), o.shard, o.shards, o.seed, robot, o.rate,
      o.auto_duration ? "auto" : format_time(o.duration).c_str(), o.limit_a, o.limit_b, o.noise_xy,
      o.noise_theta_deg, o.delay);
  if (o.dynamic) {
    std::printf("m %g kg, I %g kg m^2, speeds kept to %g m/s, %g rad/s\n", o.mass, o.inertia,
                o.speed_cap, o.turn_cap);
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
    const char* name = o.controllers[static_cast<std::size_t>(c)].c_str();
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%ld,%.1f,%s,%s,%.3f,%.3f,%.3f,%.0f,%.3g,%.1f,%s,%s,%.3f",
                  robot, name, starts, pct, t50.c_str(), t90.c_str(), t.excursion, t.turn_rate,
                  t.winding, t.switches.percentile(99), t.final_error.percentile(90),
                  100.0 * static_cast<double>(t.held) / n, format_time(t90_bound).c_str(),
                  ratio_text, t.command_ratio);
    summary << row << '\n';
    std::printf("%-14s %7.1f%% %7s %7s %6s %9.3f %9.3f %8.3f %9.0f %10.3g %6.1f%% %7.3f\n", name,
                pct, t50.empty() ? "-" : t50.c_str(), t90.empty() ? "-" : t90.c_str(),
                ratio_text[0] == 0 ? "-" : ratio_text, t.excursion, t.turn_rate, t.winding,
                t.switches.percentile(99), t.final_error.percentile(90),
                100.0 * static_cast<double>(t.held) / n, t.command_ratio);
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
