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

#include "core/cli.hpp"
#include "core/streaming.hpp"
#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kPhysicsDt = 1e-3;  // 1 kHz physics

constexpr const char* kDescription =
    R"(Parks a simulated differential-drive robot (Table 1's m = 10 kg, I = 15 kg m^2; wheels of
radius 0.1 m on a 0.5 m track) at the goal pose. Physics runs at 1 kHz; the controller runs at
--rate and its command is held between updates; wheel torques are limited per wheel keeping the
direction of (F, N).)";

constexpr const char* kFooter =
    "The goal counts as reached within 1 cm, 1 degree, 0.01 m/s and 0.01 rad/s.";

struct Options {
  uc::Posed goal = uc::Posed::Zero();
  uc::Posed start = uc::Posed::Zero();
  bool dynamic = true;
  double rate = 50;
  double max_wheel_torque = 5;
  double noise_position = 0;
  double noise_heading = 0;
  double seed = 1;
  double eta_hysteresis = 0;
  double duration = 60;
  double progress = 5;
  std::string csv;
};

// A pose flag "x,y,theta".
CLI::Option* add_pose(CLI::App& app, const std::string& flag, uc::Posed& pose,
                      const std::string& help) {
  return app.add_option_function<std::string>(
      flag,
      [flag, &pose](const std::string& text) {
        const std::vector<double> v = cli::parse_list(flag, text, 3);
        pose = uc::Posed(v[0], v[1], v[2]);
      },
      help);
}

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app(kDescription);
  cli::setup(app, "diff_drive_robot", kFooter);
  add_pose(app, "--goal", o.goal, "goal pose x,y,theta [m, m, rad]")
      ->required()
      ->type_name("X,Y,TH");
  add_pose(app, "--start", o.start, "start pose, at rest (default: 0,0,0)")->type_name("X,Y,TH");
  std::string controller = "dynamic";
  app.add_option("--controller", controller, "dynamic | kinematic (velocity-tracked)")
      ->check(CLI::IsMember({"dynamic", "kinematic"}))
      ->capture_default_str();
  app.add_option("--rate", o.rate, "control rate [Hz], 1..1000")
      ->check(
          cli::number([](double v) { return v >= 1 && v <= 1000; }, "must be within 1..1000 Hz"))
      ->capture_default_str();
  app.add_option("--max-wheel-torque", o.max_wheel_torque, "per-wheel torque bound [N m] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--noise-position", o.noise_position, "std. dev. of measured x and y [m] >= 0")
      ->check(cli::non_negative())
      ->capture_default_str();
  app.add_option("--noise-heading", o.noise_heading, "std. dev. of measured theta [rad] >= 0")
      ->check(cli::non_negative())
      ->capture_default_str();
  app.add_option("--seed", o.seed, "noise seed")
      ->check(cli::whole_number(0, 1e15))
      ->type_name("N")
      ->capture_default_str();
  app.add_option("--eta-hysteresis", o.eta_hysteresis, "hysteresis on the eta switch >= 0")
      ->check(cli::non_negative())
      ->capture_default_str();
  app.add_option("--duration", o.duration, "simulated time [s] > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--progress", o.progress, "progress line every S seconds > 0")
      ->check(cli::positive())
      ->capture_default_str();
  app.add_option("--csv", o.csv, "one row per control update");
  cli::parse(app, argc, argv);
  o.dynamic = controller == "dynamic";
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
  loop.set_goal(o.goal);
  uc::DifferentialDriveParamsd drive_params;
  drive_params.max_wheel_torque = o.max_wheel_torque;
  const uc::DifferentialDrived drive(drive_params);
  const uc::DynamicModeld model;

  std::optional<streaming::AtomicFile> file;  // complete or absent, never half written
  if (!o.csv.empty()) file.emplace(o.csv, "--csv");
  std::ofstream null_stream;  // not open: writes to it do nothing
  std::ofstream& csv = file ? file->stream() : null_stream;
  if (file) {
    csv << "t,x,y,theta,v,omega,F,N,tau_left,tau_right,mode,status\n";
    csv.precision(10);
  }

  std::mt19937_64 gen(static_cast<unsigned long>(o.seed));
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

  std::printf("goal (%g, %g, %g), %s controller at %g Hz, wheel torque <= %g N m\n", (o.goal)[0],
              (o.goal)[1], (o.goal)[2], o.dynamic ? "dynamic" : "kinematic", o.rate,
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
    const uc::Posed error = uc::to_goal_frame(uc::Posed(state.template head<3>()), o.goal);
    if (record.t >= next_progress) {
      std::printf(
          "t = %6.2f s  distance %.3f m  heading error %+.3f rad  law %-11s  "
          "wheel torques (%+.2f, %+.2f) N m\n",
          record.t, error.template head<2>().norm(), error[2], law_name(record.law), torques[0],
          torques[1]);
      std::fflush(stdout);
      next_progress += o.progress;
    }
    if (file) {
      csv << record.t << ',' << state[0] << ',' << state[1] << ',' << state[2] << ',' << state[3]
          << ',' << state[4] << ',' << record.applied[0] << ',' << record.applied[1] << ','
          << torques[0] << ',' << torques[1] << ',' << static_cast<int>(record.law) << ','
          << static_cast<int>(record.status) << '\n';
    }
  };
  const uc::DynamicStated state =
      uc::run_sampled(model, loop, start, options, measure, actuate, observe);
  const uc::Posed error = uc::to_goal_frame(uc::Posed(state.head<3>()), o.goal);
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
  if (file) {
    file->commit();
    std::printf("  wrote %s\n", o.csv.c_str());
  }
  return reached_at ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    if (o.dynamic) return run<uc::DynamicControllerd>(o, {});
    return run<uc::TrackedKinematicControllerd>(o, {});
  } catch (const std::exception& e) {  // InvalidParameter from the library, or out of memory
    cli::fail(e.what());
  }
}
