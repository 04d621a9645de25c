// A simulated differential-drive robot parking at a goal pose: physics (the dynamic unicycle,
// RK4) at 1 kHz, the controller at a lower rate through ControlLoop, its (F, N) turned into wheel
// torques and limited per wheel, optional seeded measurement noise. Prints progress and a
// summary; --csv writes one row per control update.
//
//   diff_drive_robot --goal x,y,theta [--start x,y,theta] [--controller dynamic|kinematic]
//                    [--rate HZ] [--max-wheel-torque NM] [--noise-position M]
//                    [--noise-heading RAD] [--seed N] [--duration S] [--csv FILE]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>

#include "cli.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kPhysicsDt = 1e-3;  // 1 kHz physics

constexpr const char* kUsage = R"(usage: diff_drive_robot --goal x,y,theta [options]

Parks a simulated differential-drive robot (Table 1's m = 10 kg, I = 15 kg m^2; wheels of
radius 0.1 m on a 0.5 m track) at the goal pose. Physics runs at 1 kHz; the controller runs at
--rate and its command is held between updates; wheel torques are limited per wheel keeping the
direction of (F, N).

options:
  --goal x,y,theta        goal pose [m, m, rad] (required)
  --start x,y,theta       start pose, at rest                      (default: 0,0,0)
  --controller C          dynamic | kinematic (velocity-tracked)   (default: dynamic)
  --rate HZ               control rate [Hz], 1..1000               (default: 50)
  --max-wheel-torque NM   per-wheel torque bound [N m] > 0         (default: 5)
  --noise-position M      std. dev. of measured x and y [m] >= 0   (default: 0)
  --noise-heading RAD     std. dev. of measured theta [rad] >= 0   (default: 0)
  --seed N                noise seed                               (default: 1)
  --eta-hysteresis H      hysteresis on the eta switch >= 0        (default: 0)
  --duration S            simulated time [s] > 0                   (default: 60)
  --progress S            progress line every S seconds > 0        (default: 5)
  --csv FILE              one row per control update
  --help                  print this help

The goal counts as reached within 1 cm, 1 degree, 0.01 m/s and 0.01 rad/s.
)";

struct Options {
  std::optional<uc::Posed> goal;
  uc::Posed start = uc::Posed::Zero();
  bool dynamic = true;
  double rate = 50;
  double max_wheel_torque = 5;
  double noise_position = 0;
  double noise_heading = 0;
  unsigned long seed = 1;
  double eta_hysteresis = 0;
  double duration = 60;
  double progress = 5;
  std::string csv;
};

uc::Posed pose_of(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

Options parse(int argc, char** argv) {
  Options o;
  cli::parse_flags(argc, argv, 1, kUsage, [&](const std::string& flag, const std::string& value) {
    if (flag == "--goal") {
      o.goal = pose_of(cli::parse_triple(flag, value));
    } else if (flag == "--start") {
      o.start = pose_of(cli::parse_triple(flag, value));
    } else if (flag == "--controller") {
      if (value != "dynamic" && value != "kinematic") {
        cli::fail("--controller: expected dynamic or kinematic, got '" + value + "'");
      }
      o.dynamic = value == "dynamic";
    } else if (flag == "--rate") {
      o.rate = cli::parse_positive(flag, value);
      if (o.rate < 1 || o.rate > 1000) cli::fail("--rate: must be within 1..1000 Hz, got " + value);
    } else if (flag == "--max-wheel-torque") {
      o.max_wheel_torque = cli::parse_positive(flag, value);
    } else if (flag == "--noise-position") {
      o.noise_position = cli::parse_non_negative(flag, value);
    } else if (flag == "--noise-heading") {
      o.noise_heading = cli::parse_non_negative(flag, value);
    } else if (flag == "--seed") {
      const double seed = cli::parse_non_negative(flag, value);
      if (seed != std::floor(seed) || seed > 1e15) cli::fail("--seed: expected an integer");
      o.seed = static_cast<unsigned long>(seed);
    } else if (flag == "--eta-hysteresis") {
      o.eta_hysteresis = cli::parse_non_negative(flag, value);
    } else if (flag == "--duration") {
      o.duration = cli::parse_positive(flag, value);
    } else if (flag == "--progress") {
      o.progress = cli::parse_positive(flag, value);
    } else if (flag == "--csv") {
      o.csv = value;
    } else {
      return false;
    }
    return true;
  });
  if (!o.goal) cli::fail("--goal x,y,theta is required");
  return o;
}

const char* law_name(uc::Law law) {
  return law == uc::Law::kInvariant ? "invariant" : "singularity";
}

template <typename Controller>
int run(const Options& o, const typename Controller::Params& params) {
  typename Controller::Params with_hysteresis = params;
  Controller::Spec::switched(with_hysteresis).eta_hysteresis = o.eta_hysteresis;
  uc::ControlLoop<Controller> loop(with_hysteresis);
  loop.set_goal(*o.goal);
  uc::DifferentialDriveParamsd drive_params;
  drive_params.max_wheel_torque = o.max_wheel_torque;
  const uc::DifferentialDrived drive(drive_params);
  const uc::DynamicModeld model;

  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) cli::fail("--csv: cannot open '" + o.csv + "' for writing");
    csv << "t,x,y,theta,v,omega,F,N,tau_left,tau_right,mode,status\n";
    csv.precision(10);
  }

  std::mt19937_64 gen(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  uc::DynamicStated start;
  start << o.start, 0.0, 0.0;
  uc::SampledSimulationOptionsd options;
  options.control_period = 1.0 / o.rate;
  options.physics_dt = std::min(kPhysicsDt, options.control_period);
  options.duration = o.duration;
  const long updates = std::lround(o.duration / options.control_period);
  double peak_torque = 0, next_progress = 0;
  long saturated = 0;
  std::optional<double> reached_at;
  uc::WheelTorquesd torques = uc::WheelTorquesd::Zero();  // of the latest update

  std::printf("goal (%g, %g, %g), %s controller at %g Hz, wheel torque <= %g N m\n", (*o.goal)[0],
              (*o.goal)[1], (*o.goal)[2], o.dynamic ? "dynamic" : "kinematic", o.rate,
              o.max_wheel_torque);
  // The sensors: Gaussian noise on the measured pose.
  const auto measure = [&](double /*t*/, const uc::DynamicStated& state) {
    uc::DynamicStated measured = state;
    measured[0] += o.noise_position * unit(gen);
    measured[1] += o.noise_position * unit(gen);
    measured[2] += o.noise_heading * unit(gen);
    return measured;
  };
  // The motors: the command as wheel torques, limited per wheel.
  const auto actuate = [&](double /*t*/, const uc::DynamicStated& /*state*/,
                           const uc::Wrenchd& command) {
    const uc::WheelTorquesd wanted = drive.wheel_torques(command);
    torques = drive.limit_torques(wanted);
    saturated += (torques - wanted).norm() > 1e-12 ? 1 : 0;
    peak_torque = std::max(peak_torque, torques.cwiseAbs().maxCoeff());
    return drive.wrench(torques);
  };
  const auto observe = [&](const auto& record) {
    const uc::DynamicStated& state = record.state;
    if (!reached_at && record.status == uc::LoopStatus::kGoalReached) reached_at = record.t;
    const uc::Posed error = uc::to_goal_frame(uc::Posed(state.template head<3>()), *o.goal);
    if (record.t >= next_progress) {
      std::printf(
          "t = %6.2f s  distance %.3f m  heading error %+.3f rad  law %-11s  "
          "wheel torques (%+.2f, %+.2f) N m\n",
          record.t, error.template head<2>().norm(), error[2], law_name(record.law), torques[0],
          torques[1]);
      std::fflush(stdout);
      next_progress += o.progress;
    }
    if (csv) {
      csv << record.t << ',' << state[0] << ',' << state[1] << ',' << state[2] << ',' << state[3]
          << ',' << state[4] << ',' << record.applied[0] << ',' << record.applied[1] << ','
          << torques[0] << ',' << torques[1] << ',' << static_cast<int>(record.law) << ','
          << static_cast<int>(record.status) << '\n';
    }
  };
  const uc::DynamicStated state =
      uc::run_sampled(model, loop, start, options, measure, actuate, observe);
  const uc::Posed error = uc::to_goal_frame(uc::Posed(state.head<3>()), *o.goal);
  std::printf("\nsummary\n");
  if (reached_at) {
    std::printf("  goal reached      at t = %.2f s\n", *reached_at);
  } else {
    std::printf("  goal reached      no\n");
  }
  std::printf("  switches          %ld\n", loop.switch_count());
  std::printf("  final error       %.2e m, %.2e rad, v = %.1e m/s, omega = %.1e rad/s\n",
              error.head<2>().norm(), std::abs(error[2]), state[3], state[4]);
  std::printf("  peak wheel torque %.2f N m (%.1f %% of updates saturated)\n", peak_torque,
              100.0 * static_cast<double>(saturated) / static_cast<double>(updates));
  if (csv) std::printf("  wrote %s\n", o.csv.c_str());
  return reached_at ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  cli::program() = "diff_drive_robot";
  const Options o = parse(argc, argv);
  try {
    if (o.dynamic) return run<uc::DynamicControllerd>(o, {});
    return run<uc::TrackedKinematicControllerd>(o, {});
  } catch (const uc::InvalidParameter& e) {
    cli::fail(e.what());
  }
}
