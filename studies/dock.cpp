// Docking head to head: the library's DockingLoop (the practical mode and the paper's laws) and
// Nav2's docking server (baselines/opennav_docking.hpp) from the same seeded staging starts, with
// the same perception of the dock: measured at a rate, late, noisier further away, fed to each
// controller as it takes it. What a docking engineer measures: success within the dock's
// tolerance, the lateral error before and at contact, the contact speed, the time, the worst
// lateral excursion, failures by cause.
#include <unistd.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "baselines/opennav_docking.hpp"
#include "core/cli.hpp"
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

namespace {

using studies::kPi;
constexpr double kDegree = kPi / 180;

// The dock's tolerance (success) and the approach's checkpoints [m, rad].
constexpr double kLateralTolerance = 0.005;
constexpr double kAlongTolerance = 0.01;
constexpr double kHeadingTolerance = kDegree;
constexpr double kRestSpeed = 0.001, kRestTurnRate = 0.01;  // at rest [m/s, rad/s]

/// How the dock is seen: every cycle and exactly ("perfect"), or at a rate, late, with noise of
/// sigma 2 mm + 1 % of the distance (x and y, in the robot's frame) and 0.5 deg + 0.5 deg per m.
struct Perception {
  std::string name = "perfect";
  double rate = 0;     // [Hz]; 0: every control update
  double latency = 0;  // [s]
  bool noise = false;
  static double position_sigma(double d) { return 0.002 + 0.01 * d; }
  static double heading_sigma(double d) { return (0.5 + 0.5 * d) * kDegree; }
};

struct Options {
  long samples = 200;
  unsigned long seed = 1;
  unsigned threads = std::max(1U, std::thread::hardware_concurrency());
  double rate = 50;       // control [Hz]: the docking server's controller_frequency
  double duration = 150;  // [s]: four 30 s approaches and their resets fit
  std::vector<std::string> robots = {"kinematic", "dynamic"};
  std::vector<std::string> directions = {"forward", "backward"};
  std::vector<Perception> perceptions;
  std::vector<std::string> controllers = {"practical", "paper", "opennav"};
  double opennav_threshold = 0.05;  // docking_threshold
  double approach_distance = uc::DockingParamsd{}.approach_distance;
  double freeze_distance = uc::DockingParamsd{}.freeze_distance;
  double freeze_sigma_ratio = uc::DockingParamsd{}.freeze_sigma_ratio;
  double contact_speed = uc::DockingParamsd{}.contact_speed;
  double insertion_rate = uc::DockingParamsd{}.insertion_rate;
  std::string summary, csv, paths;
  long path_runs = 0;
  double observer = 0;  // --observer: the force-driven practical mode's b_d / min(b_v, b_w)
  double min_rate = 2;  // --min-rate: the practical mode's KinematicRobot::min_rate [1/s]
  // --plant mujoco: the force-driven robots' plant, and the robot it is (limits, identified m, I)
  std::shared_ptr<const studies::PlantFactory> plant;
  studies::Robot plant_robot;
};

// The docking robots: the speeds of opennav_docking's controller (0.25 m/s, 0.75 rad/s); the
// force-driven one a 20 kg base with I = 0.8 kg m^2, |F| <= 20 N, |N| <= 4 N m. Any other is
// k:V:W (|v|, |w|) or d:M:I:F:N:V:W (m, I, |F|, |N|, the speeds kept to).
studies::Robot robot_named(const std::string& name, double rate) {
  studies::Robot r;
  r.rate = rate;
  r.speed_cap = 0.25;
  r.turn_cap = 0.75;
  if (name == "dynamic") {
    r.drive = studies::Drive::kForce;
    r.mass = 20;
    r.inertia = 0.8;
    r.limit_a = 20;
    r.limit_b = 4;
  } else if (name == "kinematic") {
    r.drive = studies::Drive::kVelocity;
    r.limit_a = 0.25;
    r.limit_b = 0.75;
  } else {
    std::vector<double> v;
    std::size_t begin = 2;
    const bool kinematic = name.rfind("k:", 0) == 0, dynamic = name.rfind("d:", 0) == 0;
    while (begin <= name.size() && (kinematic || dynamic)) {
      const std::size_t colon = name.find(':', begin);
      v.push_back(cli::parse_number("--robots", name.substr(begin, colon - begin)));
      if (colon == std::string::npos) break;
      begin = colon + 1;
    }
    const bool positive = std::all_of(v.begin(), v.end(), [](double x) { return x > 0; });
    if (kinematic && v.size() == 2 && positive) {
      r.drive = studies::Drive::kVelocity;
      r.limit_a = r.speed_cap = v[0];
      r.limit_b = r.turn_cap = v[1];
    } else if (dynamic && v.size() == 6 && positive) {
      r.drive = studies::Drive::kForce;
      r.mass = v[0];
      r.inertia = v[1];
      r.limit_a = v[2];
      r.limit_b = v[3];
      r.speed_cap = v[4];
      r.turn_cap = v[5];
    } else {
      throw CLI::ValidationError("--robots",
                                 "expected kinematic, dynamic, k:V:W or "
                                 "d:M:I:F:N:V:W with values > 0, got '" +
                                     name + "'");
    }
  }
  return r;
}

/// The staging start k: 0.5-2 m in front of the dock, within 0.3 m of its axis, the heading
/// within 30 degrees of the docked one (the dock's, or the dock's + pi backwards).
uc::Posed staging_start(unsigned long seed, long k, bool backward) {
  std::mt19937_64 gen = studies::run_generator(seed, k);
  std::uniform_real_distribution<double> u(0, 1);
  const double x = -(0.5 + 1.5 * u(gen));
  const double y = -0.3 + 0.6 * u(gen);
  const double th = (-30 + 60 * u(gen)) * kDegree + (backward ? kPi : 0);
  return {x, y, uc::wrap_angle(th)};
}

// The library's docking loop for each controller on each drive.
uc::ControlLoopParamsd docking_loop_params() {
  uc::ControlLoopParamsd p = uc::practical_loop_params<double>();
  p.tolerance.position = 0.005;  // along: inside the dock's 1 cm
  p.tolerance.lateral = 0.001;   // sideways: inside its 5 mm, with the estimate's error to spare
  p.tolerance.heading = 0.5 * kDegree;
  p.goal_jump_distance = 0.1;
  p.goal_jump_heading = 10 * kDegree;
  return p;
}

uc::DockingParamsd docking_params(const Options& o, bool backward) {
  uc::DockingParamsd d;
  d.approach_distance = o.approach_distance;
  d.freeze_distance = o.freeze_distance;
  d.freeze_sigma_ratio = o.freeze_sigma_ratio;
  d.contact_speed = o.contact_speed;
  d.insertion_rate = o.insertion_rate;
  d.direction = backward ? uc::DockDirection::kBackward : uc::DockDirection::kForward;
  return d;
}

/// One run's measures.
struct DockOutcome {
  bool success = false, docked = false, crossed = false;
  double dock_time = std::numeric_limits<double>::infinity();      // success: when it docked
  double declared_time = std::numeric_limits<double>::infinity();  // when it said so
  double lateral_020 = std::numeric_limits<double>::quiet_NaN();
  double lateral_005 = std::numeric_limits<double>::quiet_NaN();
  double lateral_contact = std::numeric_limits<double>::quiet_NaN();
  double contact_speed = std::numeric_limits<double>::quiet_NaN();  // max |v| within 1 cm
  double max_lateral = 0;
  double final_lateral = 0, final_along = 0, final_heading = 0;
  long restarts = 0, retries = 0;
  std::string cause = "";
};

/// The perception of a run: captures at the rate from the true pose, delivered after the latency.
class Camera {
 public:
  Camera(const Perception& p, unsigned long seed, long index, double control_period)
      : p_(p),
        gen_(studies::noise_generator(seed, index)),
        period_(p.rate > 0 ? 1 / p.rate : control_period) {}
  struct Detection {
    double stamp, arrival;
    uc::Posed dock;
    double sigma_p, sigma_h;
  };
  // The detections that arrive by time t, given the robot's pose now.
  template <typename Sink>
  void step(double t, const uc::Posed& robot, const Sink& sink) {
    if (t + 1e-9 >= next_) {
      next_ += period_;
      const double d = std::hypot(robot[0], robot[1]);
      const double sp = Perception::position_sigma(d), sh = Perception::heading_sigma(d);
      uc::Posed dock = uc::Posed::Zero();
      if (p_.noise) {  // the error is the camera's: in the robot's frame
        const double ex = sp * gauss_(gen_), ey = sp * gauss_(gen_);
        const double c = std::cos(robot[2]), s = std::sin(robot[2]);
        dock[0] = c * ex - s * ey;
        dock[1] = s * ex + c * ey;
        dock[2] = sh * gauss_(gen_);
      }
      pending_.push_back({t, t + p_.latency, dock, sp, sh});
    }
    while (!pending_.empty() && pending_.front().arrival <= t + 1e-9) {
      sink(pending_.front());
      pending_.pop_front();
    }
  }

 private:
  Perception p_;
  std::mt19937_64 gen_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double period_, next_ = 0;
  std::deque<Detection> pending_;
};

/// What the run's observer keeps: the checkpoints of the approach and the end.
class DockRecorder {
 public:
  void observe(double t, const uc::Posed& pose, double v, uc::LoopStatus status) {
    const double along = -pose[0], lateral = std::abs(pose[1]);
    if (along <= 0.2 && std::isnan(o.lateral_020)) o.lateral_020 = lateral;
    if (along <= 0.05 && std::isnan(o.lateral_005)) o.lateral_005 = lateral;
    if (along <= kAlongTolerance) {
      if (std::isnan(o.lateral_contact)) o.lateral_contact = lateral;
      o.contact_speed =
          std::isnan(o.contact_speed) ? std::abs(v) : std::max(o.contact_speed, std::abs(v));
    }
    if (pose[0] > kAlongTolerance) o.crossed = true;
    o.max_lateral = std::max(o.max_lateral, lateral);
    if (status == uc::LoopStatus::kGoalReached && !o.docked) {
      o.docked = true;
      o.dock_time = t;
      o.declared_time = t;
    }
  }
  DockOutcome finish(const uc::Posed& end, double v, double w, bool backward) {
    o.final_lateral = std::abs(end[1]);
    o.final_along = std::abs(end[0]);
    o.final_heading = std::abs(uc::wrap_angle(end[2] - (backward ? kPi : 0.0)));
    const bool rest = std::abs(v) <= kRestSpeed && std::abs(w) <= kRestTurnRate;
    if (o.crossed) {
      o.cause = "crossed";
    } else if (!o.docked) {
      if (o.cause.empty()) o.cause = "not-docked";
    } else if (o.final_along > kAlongTolerance) {
      o.cause = "short";
    } else if (o.final_lateral > kLateralTolerance) {
      o.cause = "lateral";
    } else if (o.final_heading > kHeadingTolerance) {
      o.cause = "heading";
    } else if (!rest) {
      o.cause = "moving";
    } else {
      o.success = true;
    }
    if (!o.success && o.docked) o.dock_time = std::numeric_limits<double>::infinity();
    return o;
  }
  DockOutcome o;
};

// opennav_docking on the force-driven robot: its (v, w) tracked by studies::TrackedLoop, as
// `compare` tracks every kinematic baseline.
using TrackedOpennav = studies::TrackedLoop<baselines::OpennavDockingLoop>;

struct Setup {
  const Options* options;
  studies::Robot robot;
  Perception perception;
  bool backward;
  std::string controller;
};

template <typename Loop>
DockOutcome run_loop(const Setup& s, Loop& loop, const uc::Posed& start, long index,
                     std::vector<std::array<double, 4>>* path) {
  using State = typename Loop::State;
  using Input = typename Loop::Input;
  constexpr bool kForce = std::is_same_v<State, uc::DynamicStated>;
  constexpr bool kOpennav =
      std::is_same_v<Loop, baselines::OpennavDockingLoop> || std::is_same_v<Loop, TrackedOpennav>;
  State initial = State::Zero();
  initial.template head<3>() = start;
  uc::SampledSimulationOptionsd options;
  options.control_period = 1 / s.robot.rate;
  options.physics_dt = std::min(studies::kPhysicsDt, options.control_period);
  options.duration = s.options->duration;
  Camera camera(s.perception, s.options->seed, index, options.control_period);
  DockRecorder recorder;
  const auto measure = [&](double t, const State& state) {
    camera.step(t, uc::Posed(state.template head<3>()), [&](const Camera::Detection& d) {
      if constexpr (std::is_same_v<Loop, TrackedOpennav>) {
        loop.inner().perceive(d.dock, d.stamp);
      } else if constexpr (kOpennav) {
        loop.perceive(d.dock, d.stamp);
      } else {
        if (loop.perceive(d.dock, d.sigma_p, d.sigma_h, d.stamp) == uc::GoalUpdate::kRestarted &&
            d.stamp > 0) {
          ++recorder.o.restarts;
        }
      }
    });
    return state;
  };
  uc::VelocityLimitsd speeds;
  speeds.max_speed = s.robot.limit_a;
  speeds.max_turn_rate = s.robot.limit_b;
  speeds.mode = uc::LimitMode::kPreserveDirection;
  uc::WrenchLimitsd wrenches;
  wrenches.max_force = s.robot.limit_a;
  wrenches.max_torque = s.robot.limit_b;
  wrenches.mode = uc::LimitMode::kClamp;
  const auto actuate = [&](double, const State&, const Input& c) -> Input {
    if constexpr (kForce) {
      return uc::limit(c, wrenches);
    } else {
      return uc::limit(c, speeds);
    }
  };
  const auto observe = [&](const auto& r) {
    const double v = kForce ? r.state[3] : r.applied[0];
    recorder.observe(r.t, uc::Posed(r.state.template head<3>()), v, r.status);
    // the path at 10 Hz, until a second after the controller said docked
    const long every = std::max(1L, std::lround(s.robot.rate / 10));
    if (path != nullptr && std::lround(r.t * s.robot.rate) % every == 0 &&
        !(recorder.o.docked && r.t > recorder.o.declared_time + 1)) {
      path->push_back({r.t, r.state[0], r.state[1], r.state[2]});
    }
  };
  State end;
  double v_end = 0, w_end = 0;
  if constexpr (kForce) {
    if (s.options->plant != nullptr) {
      const std::unique_ptr<studies::ExternalPlant> external = s.options->plant->make();
      end = studies::run_external(*external, loop, start, options, measure, actuate, observe);
    } else {
      uc::DynamicModelParamsd plant;
      plant.mass = s.robot.mass;
      plant.inertia = s.robot.inertia;
      end = uc::run_sampled(uc::DynamicModeld(plant), loop, initial, options, measure, actuate,
                            observe);
    }
    v_end = end[3];
    w_end = end[4];
  } else {
    Input last = Input::Zero();
    const auto observe_last = [&](const auto& r) {
      last = r.applied;
      observe(r);
    };
    end = uc::run_sampled(uc::KinematicModeld{}, loop, initial, options, measure, actuate,
                          observe_last);
    v_end = last[0];
    w_end = last[1];
  }
  if constexpr (kOpennav) {
    const baselines::OpennavDockingLoop* nav = nullptr;
    if constexpr (std::is_same_v<Loop, TrackedOpennav>) {
      nav = &loop.inner();
    } else {
      nav = &loop;
    }
    recorder.o.retries = nav->retries();
    if (nav->failure() == baselines::OpennavFailure::kFailedToDetectDock)
      recorder.o.cause = "failed-to-detect";
    if (nav->failure() == baselines::OpennavFailure::kFailedToControl)
      recorder.o.cause = "failed-to-control";
  }
  return recorder.finish(uc::Posed(end.template head<3>()), v_end, w_end, s.backward);
}

baselines::OpennavDockingParams opennav_params(const Setup& s) {
  baselines::OpennavDockingParams p;
  p.dock_backwards = s.backward;
  p.docking_threshold = s.options->opennav_threshold;
  // a backward dock's staging pose faces away from it (the robot's heading when docked)
  if (s.backward) p.staging_yaw_offset = kPi;
  return p;
}

DockOutcome run_one(const Setup& s, long index, std::vector<std::array<double, 4>>* path) {
  const uc::Posed start = staging_start(s.options->seed, index, s.backward);
  const bool force = s.robot.drive == studies::Drive::kForce;
  const uc::ControlLoopParamsd loop_params = docking_loop_params();
  const uc::DockingParamsd docking = docking_params(*s.options, s.backward);
  if (s.controller == "practical") {
    if (force) {
      uc::DockingLoop<uc::PracticalDynamicControllerd> loop(studies::tuned_dynamic(s.robot),
                                                            loop_params, docking);
      return run_loop(s, loop, start, index, path);
    }
    uc::DockingLoop<uc::PracticalKinematicControllerd> loop(studies::tuned_kinematic(s.robot),
                                                            loop_params, docking);
    return run_loop(s, loop, start, index, path);
  }
  if (s.controller == "paper") {
    if (force) {
      uc::DynamicControllerParamsd p;
      p.model.mass = s.robot.mass;
      p.model.inertia = s.robot.inertia;
      uc::DockingLoop<uc::DynamicControllerd> loop(p, loop_params, docking);
      return run_loop(s, loop, start, index, path);
    }
    uc::DockingLoop<uc::KinematicControllerd> loop({}, loop_params, docking);
    return run_loop(s, loop, start, index, path);
  }
  baselines::OpennavDockingLoop nav(opennav_params(s), uc::Posed::Zero());
  if (force) {
    TrackedOpennav loop(nav, s.robot);
    return run_loop(s, loop, start, index, path);
  }
  return run_loop(s, nav, start, index, path);
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Tally {
  streaming::PrintedQuantiles time{"%.2f"}, declared{"%.2f"}, lat_contact{"%.2f"}, lat_020{"%.2f"},
      lat_005{"%.2f"}, lat_final{"%.2f"}, max_lateral{"%.1f"};
  long n = 0, success = 0, restarts = 0, contacts = 0;
  double contact_speed = 0;
  std::map<std::string, long> causes;
  void add(const DockOutcome& r) {
    ++n;
    success += r.success ? 1 : 0;
    time.add(r.success ? r.dock_time : std::numeric_limits<double>::infinity());
    declared.add(r.declared_time);
    const double inf = std::numeric_limits<double>::infinity();
    lat_final.add(r.docked ? 1e3 * r.final_lateral : inf);
    lat_contact.add(std::isnan(r.lateral_contact) ? inf : 1e3 * r.lateral_contact);
    lat_020.add(std::isnan(r.lateral_020) ? inf : 1e3 * r.lateral_020);
    lat_005.add(std::isnan(r.lateral_005) ? inf : 1e3 * r.lateral_005);
    max_lateral.add(1e3 * r.max_lateral);
    if (!std::isnan(r.contact_speed)) {
      ++contacts;
      contact_speed = std::max(contact_speed, r.contact_speed);
    }
    restarts += r.restarts;
    if (!r.success) ++causes[r.cause];
  }
};

Perception parse_perception(const std::string& text) {
  Perception p;
  if (text == "perfect") return p;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    throw CLI::ValidationError("--perception",
                               "expected perfect or RATE:LATENCY, got '" + text + "'");
  p.name = text;
  p.rate = cli::parse_number("--perception", text.substr(0, colon));
  p.latency = cli::parse_number("--perception", text.substr(colon + 1));
  if (!(p.rate > 0 && p.rate <= 1000) || !(p.latency >= 0 && p.latency <= 10))
    throw CLI::ValidationError("--perception",
                               "RATE in (0, 1000] Hz, LATENCY in [0, 10] s, got '" + text + "'");
  p.noise = true;
  return p;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) out.push_back(item);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app(
      "Docks a robot at a dock at the origin (heading 0: the robot's heading when docked "
      "forwards) from seeded staging starts (0.5-2 m in front of it, within 0.3 m of its axis, "
      "within 30 degrees of the docked heading), with the library's DockingLoop (practical, "
      "paper) and Nav2's docking server (opennav), the dock's pose perceived during the run.");
  cli::setup(app, "dock",
             "Success: docked (the controller says so), at rest, within 5 mm of the dock's axis, "
             "1 cm along it and 1 degree, never past the dock by more than 1 cm. Contact: within "
             "1 cm of the dock along its axis. Perception RATE:LATENCY adds noise of sigma 2 mm "
             "+ 1 % of the distance and 0.5 deg + 0.5 deg per m; perfect: exact, every cycle.");
  double samples = 200, seed = 1, threads = o.threads, path_runs = 0;
  app.add_option("--samples", samples, "staging starts per cell")
      ->check(cli::whole_number(1, 1e7))
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the starts and the perception's noise")
      ->check(cli::whole_number(0, 1e15))
      ->capture_default_str();
  std::string robots = "kinematic,dynamic", directions = "forward,backward",
              perceptions = "perfect,10:0.1", controllers = "practical,paper,opennav";
  app.add_option("--robots", robots,
                 "kinematic (|v| <= 0.25 m/s, |w| <= 0.75 rad/s), dynamic "
                 "(20 kg, 0.8 kg m^2, 20 N, 4 N m, the same speeds), k:V:W, d:M:I:F:N:V:W")
      ->capture_default_str();
  app.add_option("--directions", directions, "forward, backward")->capture_default_str();
  app.add_option("--perception", perceptions, "comma-separated: perfect | RATE:LATENCY")
      ->capture_default_str();
  app.add_option("--controllers", controllers, "practical, paper, opennav")->capture_default_str();
  app.add_option("--opennav-docking-threshold", o.opennav_threshold,
                 "opennav's docking_threshold [m] (its default 0.05)")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--approach-distance", o.approach_distance, "DockingParams::approach_distance [m]")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--freeze-distance", o.freeze_distance, "DockingParams::freeze_distance [m]")
      ->check(cli::non_negative())
      ->capture_default_str();
  app.add_option("--freeze-sigma-ratio", o.freeze_sigma_ratio,
                 "DockingParams::freeze_sigma_ratio (large: no wait)")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--contact-speed", o.contact_speed, "DockingParams::contact_speed [m/s]")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--insertion-rate", o.insertion_rate, "DockingParams::insertion_rate [1/s]")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--min-rate", o.min_rate,
                 "the practical mode's tuning: KinematicRobot::min_rate, DynamicRobot::min_rate "
                 "[1/s] (the tuner default 1)")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--rate", o.rate, "control rate [Hz]")
      ->check(cli::number([](double v) { return v >= 1 && v <= 1000; }, "must be 1..1000 Hz"))
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time per run [s]")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--threads", threads, "worker threads")->check(cli::whole_number(1, 1024));
  app.add_option("--summary", o.summary, "one row per cell (CSV)");
  app.add_option("--csv", o.csv, "one row per run (CSV)");
  app.add_option("--paths", o.paths,
                 "the paths (t, x, y, theta at 10 Hz, to 1 s after docking) of the first runs");
  app.add_option("--path-runs", path_runs, "runs per cell in --paths")
      ->check(cli::whole_number(0, 1000));
  app.add_option("--observer", o.observer,
                 "force-driven robots: the practical mode's disturbance observer at b_d = R "
                 "min(b_v, b_w) (0: off, the default; docs/mujoco.md)")
      ->check(CLI::Range(0.0, 100.0))
      ->type_name("R")
      ->capture_default_str();
  std::string plant = "model";
#ifdef UNICYCLE_CONTROL_STUDIES_MUJOCO
  app.add_option("--plant", plant,
                 "force-driven robots: model (the dynamic unicycle, RK4) | mujoco (the MuJoCo "
                 "differential-drive robot, " UNICYCLE_CONTROL_STUDIES_MJCF
                 ", as the robot dynamic: its F, N limits the wheels', its m and I identified "
                 "from an excitation run within 1 m/s and 2 rad/s; docking speeds as above) | "
                 "mujoco:FILE.xml")
      ->capture_default_str();
#endif
  cli::parse(app, argc, argv);
  o.samples = static_cast<long>(samples);
  o.seed = static_cast<unsigned long>(seed);
  o.threads = static_cast<unsigned>(threads);
  o.path_runs = static_cast<long>(path_runs);
  o.robots = split(robots);
  o.directions = split(directions);
  o.controllers = split(controllers);
  try {
    for (const auto& r : o.robots) robot_named(r, o.rate);
  } catch (const CLI::ValidationError& e) {
    cli::fail(e.what());
  }
  for (const auto& d : o.directions)
    if (d != "forward" && d != "backward") cli::fail("--directions: unknown '" + d + "'");
  for (const auto& c : o.controllers)
    if (c != "practical" && c != "paper" && c != "opennav")
      cli::fail("--controllers: unknown controller '" + c + "'");
  try {
    for (const auto& p : split(perceptions)) o.perceptions.push_back(parse_perception(p));
  } catch (const CLI::ValidationError& e) {
    cli::fail(e.what());
  }
  if (!o.paths.empty() && o.path_runs == 0) o.path_runs = 20;
  if (plant != "model") {
#ifdef UNICYCLE_CONTROL_STUDIES_MUJOCO
    for (const auto& r : o.robots)
      if (r != "dynamic") cli::fail("--plant " + plant + ": needs --robots dynamic, got " + r);
    std::string file;
    try {
      file = studies::mujoco::plant_file(plant, UNICYCLE_CONTROL_STUDIES_MJCF);
    } catch (const std::invalid_argument& e) {
      cli::fail(e.what());
    }
    o.plant_robot = robot_named("dynamic", o.rate);
    // Identified as the robot's own (its full speeds), not only the docking speeds.
    o.plant = studies::mujoco::configure(file, o.plant_robot, false, false, false, 1.0, 2.0);
    std::printf("the MuJoCo robot: m %.4g kg, I %.4g kg m^2, |F| <= %.3g N, |N| <= %.3g N m\n",
                o.plant_robot.mass, o.plant_robot.inertia, o.plant_robot.limit_a,
                o.plant_robot.limit_b);
#endif
  }
  return o;
}

}  // namespace

int dock(const Options& o) {
  std::optional<streaming::AtomicFile> csv, summary, paths;
  if (!o.csv.empty()) {
    csv.emplace(o.csv, "--csv");
    csv->stream() << "robot,direction,perception,controller,index,x0,y0,theta0,success,cause,"
                     "dock_time,lateral_020,lateral_005,lateral_contact,contact_speed,"
                     "max_lateral,final_lateral,final_along,final_heading,restarts,retries\n";
  }
  if (!o.summary.empty()) {
    summary.emplace(o.summary, "--summary");
    summary->stream() << "robot,direction,perception,controller,samples,success_pct,t50,t90,"
                         "t90_declared,lateral_020_p99_mm,lateral_005_p99_mm,"
                         "lateral_1cm_p99_mm,lateral_docked_p99_mm,contact_speed_max,"
                         "max_lateral_p99_mm,goal_restarts,failures\n";
  }
  if (!o.paths.empty()) {
    paths.emplace(o.paths, "--paths");
    paths->stream() << "robot,direction,perception,controller,index,t,x,y,theta\n";
  }
  std::printf("%ld staging starts per cell, seed %lu, control %g Hz, %g s per run\n\n", o.samples,
              o.seed, o.rate, o.duration);
  std::printf(
      "| robot | direction | perception | controller | success | t50 [s] | t90 [s] | "
      "t90 said docked [s] | lateral p99 [mm] at 0.2 m | at 0.05 m | at 1 cm | docked | "
      "contact speed max [m/s] | max lateral p99 [mm] | failures |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& robot_name : o.robots) {
    for (const std::string& direction : o.directions) {
      for (const Perception& perception : o.perceptions) {
        for (const std::string& controller : o.controllers) {
          studies::Robot robot = o.plant ? o.plant_robot : robot_named(robot_name, o.rate);
          robot.observer_ratio = o.observer;
          robot.min_rate = o.min_rate;
          Setup s{&o, robot, perception, direction == "backward", controller};
          std::vector<DockOutcome> results(static_cast<std::size_t>(o.samples));
          std::vector<std::vector<std::array<double, 4>>> traces(
              static_cast<std::size_t>(std::min(o.samples, o.path_runs)));
          std::atomic<long> next{0};
          std::mutex failed;
          std::exception_ptr error;  // a run's exception (a robot the tuner refuses): stop
          const auto worker = [&] {
            try {
              for (long k = next++; k < o.samples; k = next++) {
                auto* path = k < static_cast<long>(traces.size())
                                 ? &traces[static_cast<std::size_t>(k)]
                                 : nullptr;
                results[static_cast<std::size_t>(k)] = run_one(s, k, path);
              }
            } catch (...) {
              next = o.samples;
              const std::lock_guard<std::mutex> lock(failed);
              if (!error) error = std::current_exception();
            }
          };
          std::vector<std::thread> pool;
          for (unsigned t = 1; t < o.threads; ++t) pool.emplace_back(worker);
          worker();
          for (auto& t : pool) t.join();
          if (error) std::rethrow_exception(error);
          Tally tally;
          for (long k = 0; k < o.samples; ++k) {
            const DockOutcome& r = results[static_cast<std::size_t>(k)];
            tally.add(r);
            if (csv) {
              const uc::Posed x0 = staging_start(o.seed, k, s.backward);
              char row[768];
              std::snprintf(row, sizeof row,
                            "%s,%s,%s,%s,%ld,%.6f,%.6f,%.6f,%d,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,"
                            "%.6g,%.6g,%.6g,%ld,%ld",
                            robot_name.c_str(), direction.c_str(), perception.name.c_str(),
                            controller.c_str(), k, x0[0], x0[1], x0[2], r.success ? 1 : 0,
                            r.cause.c_str(), fmt("%.3f", r.dock_time).c_str(), r.lateral_020,
                            r.lateral_005, r.lateral_contact, r.contact_speed, r.max_lateral,
                            r.final_lateral, r.final_along, r.final_heading, r.restarts, r.retries);
              csv->stream() << row << '\n';
            }
          }
          for (std::size_t k = 0; k < traces.size() && paths; ++k) {
            for (const auto& p : traces[k]) {
              char row[256];
              std::snprintf(row, sizeof row, "%s,%s,%s,%s,%zu,%.3f,%.6f,%.6f,%.6f",
                            robot_name.c_str(), direction.c_str(), perception.name.c_str(),
                            controller.c_str(), k, p[0], p[1], p[2], p[3]);
              paths->stream() << row << '\n';
            }
          }
          std::string failures;
          for (const auto& [cause, count] : tally.causes)
            failures += (failures.empty() ? "" : " ") + cause + " " + std::to_string(count);
          const double pct =
              100.0 * static_cast<double>(tally.success) / static_cast<double>(tally.n);
          const std::string t50 = fmt("%.2f", tally.time.percentile(50)),
                            t90 = fmt("%.2f", tally.time.percentile(90)),
                            l020 = fmt("%.2f", tally.lat_020.percentile(99)),
                            l005 = fmt("%.2f", tally.lat_005.percentile(99)),
                            lc = fmt("%.2f", tally.lat_contact.percentile(99)),
                            ld = fmt("%.2f", tally.lat_final.percentile(99)),
                            t90d = fmt("%.2f", tally.declared.percentile(90)),
                            cs = tally.contacts > 0 ? fmt("%.3f", tally.contact_speed) : "",
                            ml = fmt("%.1f", tally.max_lateral.percentile(99));
          std::printf(
              "| %s | %s | %s | %s | %.1f %% | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
              robot_name.c_str(), direction.c_str(), perception.name.c_str(), controller.c_str(),
              pct, t50.c_str(), t90.c_str(), t90d.c_str(), l020.c_str(), l005.c_str(), lc.c_str(),
              ld.c_str(), cs.c_str(), ml.c_str(), failures.empty() ? "none" : failures.c_str());
          std::fflush(stdout);
          if (summary) {
            summary->stream() << robot_name << ',' << direction << ',' << perception.name << ','
                              << controller << ',' << tally.n << ',' << fmt("%.1f", pct) << ','
                              << t50 << ',' << t90 << ',' << t90d << ',' << l020 << ',' << l005
                              << ',' << lc << ',' << ld << ',' << cs << ',' << ml << ','
                              << tally.restarts << ',' << failures << '\n';
          }
        }
      }
    }
  }
  // What no docking can beat: the straight line to the dock at the robot's full speed (the
  // same starts both ways).
  std::printf("\nThe straight line to the dock at full speed, p90 over the starts:");
  for (const std::string& robot_name : o.robots) {
    const studies::Robot robot = o.plant ? o.plant_robot : robot_named(robot_name, o.rate);
    streaming::PrintedQuantiles straight{"%.2f"};
    for (long k = 0; k < o.samples; ++k) {
      const uc::Posed start = staging_start(o.seed, k, false);
      straight.add(std::hypot(start[0], start[1]) / robot.max_speed());
    }
    std::printf(" %s %s s;", robot_name.c_str(), fmt("%.2f", straight.percentile(90)).c_str());
  }
  std::printf("\n");
  if (csv) csv->commit();
  if (summary) summary->commit();
  if (paths) paths->commit();
  return 0;
}

int main(int argc, char** argv) {
  try {
    return dock(parse(argc, argv));
  } catch (const std::exception& e) {
    cli::fail(e.what());
  }
}
