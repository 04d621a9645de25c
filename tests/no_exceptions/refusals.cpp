// Each refusal the library makes, by the case named on the command line. Built twice by
// tests/no_exceptions/check.py: with exceptions (it catches InvalidParameter and prints its
// what()) and with -fno-exceptions -fno-rtti (the handler prints the same message from the
// three parts it receives). The check compares the two builds' output case by case.
//
//   refusals CASE           the case; a handler that prints and exits 0 (no-exceptions build)
//   refusals CASE default   no handler installed: the default must print and abort
//   refusals CASE returns   a handler that returns: the library must abort
//   refusals valid          builds valid objects and prints what they compute
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

namespace {

void refuse(const char* name) {
  if (std::strcmp(name, "gain") == 0) {
    uc::KinematicInvariantGainsd gains;
    gains.k1 = -1.0;
    uc::KinematicControllerParamsd params;
    params.invariant = gains;
    const uc::KinematicControllerd controller(params);
    (void)controller;
  } else if (std::strcmp(name, "eta_exit") == 0) {
    uc::PracticalKinematicParamsf params;
    params.singularity.eta_exit = params.eta_bar;
    const uc::PracticalKinematicControllerf controller(params);
    (void)controller;
  } else if (std::strcmp(name, "physics_dt") == 0) {
    uc::SampledSimulationOptionsd options;
    options.physics_dt = 2 * options.control_period;
    options.validate();
  } else if (std::strcmp(name, "tuner") == 0) {
    uc::DynamicRobotf robot;
    robot.max_force = 100 * robot.model.mass;
    (void)uc::tune_practical(robot);
  } else if (std::strcmp(name, "settle") == 0) {
    uc::ControlLoopParamsd params;
    params.settle_updates = 0;
    const uc::ControlLoop<uc::PracticalKinematicControllerd> loop({}, params);
    (void)loop;
  } else if (std::strcmp(name, "steps") == 0) {
    (void)uc::simulate(uc::KinematicModeld{}, uc::KinematicControllerd{}, uc::Posed(1, 1, 0),
                       {1e-300, 1.0});
  } else if (std::strcmp(name, "record") == 0) {
    uc::ExcitationRecordd record;
    record.time.resize(2);
    record.time << 0.0, 1.0;
    (void)uc::identify_dynamics(record);
  } else {
    std::printf("unknown case %s\n", name);
    std::exit(3);
  }
}

int valid() {
  // Valid parameters: nothing is refused, and the objects compute as the exceptions build does.
  uc::KinematicRobotf robot;
  robot.max_speed = 0.5f;
  robot.max_turn_rate = 1.0f;
  uc::ControlLoop<uc::PracticalKinematicControllerf> loop(uc::tune_practical(robot),
                                                          uc::practical_loop_params<float>());
  loop.set_goal(uc::Posef::Zero());
  const auto out = loop.update(0.0f, uc::Posef(0.0f, 0.05f, 0.0f));
  std::printf("valid: command (%.9g, %.9g)\n", static_cast<double>(out.command[0]),
              static_cast<double>(out.command[1]));
  return 0;
}

#if UNICYCLE_CONTROL_NO_EXCEPTIONS
void print_and_exit(const char* field, const char* value, const char* requirement) {
  std::printf("unicycle_control: %s = %s is invalid (%s)\n", field, value, requirement);
  std::exit(0);
}
void print_and_return(const char* field, const char* value, const char* requirement) {
  std::printf("handler returning for %s = %s (%s)\n", field, value, requirement);
  std::fflush(stdout);
}
#endif

}  // namespace

int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape): a test driver
  if (argc < 2) {
    std::printf("usage: refusals CASE [default|returns] | refusals valid\n");
    return 3;
  }
  if (std::strcmp(argv[1], "valid") == 0) {
    return valid();
  }
#if UNICYCLE_CONTROL_NO_EXCEPTIONS
  const char* mode = argc > 2 ? argv[2] : "exits";
  if (std::strcmp(mode, "returns") == 0) {
    uc::set_invalid_parameter_handler(print_and_return);
  } else if (std::strcmp(mode, "default") != 0) {
    uc::set_invalid_parameter_handler(print_and_exit);
  }
  refuse(argv[1]);
#else
  try {
    refuse(argv[1]);
  } catch (const uc::InvalidParameter& e) {
    std::printf("%s\n", e.what());
    return 0;
  }
#endif
  std::printf("%s: not refused\n", argv[1]);
  return 2;
}
