// A consumer of the headers alone: built by check.py with only `-I include` and Eigen's include
// path (no CMake, no generated file), and with a strict warning set. It touches every
// part of the API that is a function template (class templates are instantiated by
// tests/test_instantiation.cpp, which check.py builds with the same warnings), in float and
// double, and checks that the paper's parking run parks.
#include <cstdio>

#include "unicycle_control/unicycle_control.hpp"

namespace uc = unicycle_control;

template <typename S>
bool exercise() {
  using std::abs;
  uc::DynamicState<S> start;
  start << S(0), S(2), S(0), S(0), S(0);
  uc::SimulationOptions<S> options;
  options.duration = S(40);
  const auto dynamic =
      uc::simulate(uc::DynamicModel<S>{}, uc::DynamicController<S>{}, start, options);
  const auto tracked =
      uc::simulate(uc::DynamicModel<S>{}, uc::TrackedKinematicController<S>{}, start, options);
  const uc::Pose<S> pose(S(0), S(2), S(0));
  const auto kinematic =
      uc::simulate(uc::KinematicModel<S>{}, uc::KinematicController<S>{}, pose, options);

  uc::ControlLoop<uc::DynamicController<S>> loop({}, {}, uc::WrenchLimits<S>{});
  loop.set_goal(uc::Pose<S>(S(1), S(-1), S(0.5)));
  uc::SampledSimulationOptions<S> sampled;
  sampled.duration = S(2);
  const auto records = uc::simulate_sampled(uc::DynamicModel<S>{}, loop, start, sampled);

  const uc::IntegratorState<S> x = uc::to_integrator(pose);
  const uc::Pose<S> back = uc::pose_from_integrator(x);
  const uc::DoubleIntegratorState<S> rho = uc::to_double_integrator(start);
  const uc::DynamicState<S> state = uc::state_from_double_integrator(rho);
  const uc::Velocity<S> velocity = uc::integrator_input_to_velocity(
      pose, uc::velocity_to_integrator_input(pose, uc::Velocity<S>(S(1), S(0.5))));
  const uc::DynamicModelParams<S> model;
  const uc::Wrench<S> wrench = uc::integrator_input_to_wrench(
      state, uc::wrench_to_integrator_input(state, uc::Wrench<S>(S(1), S(2)), model), model);
  const uc::Velocity<S> limited = uc::limit(velocity, uc::VelocityLimits<S>{});
  const uc::Pose<S> relative = uc::to_goal_frame(pose, uc::Pose<S>(S(1), S(1), S(3)));
  const S eta = uc::singularity_measure(x);
  const bool sufficient =
      uc::violated_conditions(uc::KinematicControllerParams<S>{}).empty() &&
      !uc::violated_conditions(uc::DynamicControllerParams<S>{}).empty();  // Table 1 violates
  const S error = dynamic.samples.back().state.template head<2>().norm();
  std::printf("%s: parked to %g m, %d switch(es); %zu sampled records\n",
              sizeof(S) == sizeof(double) ? "double" : "float", static_cast<double>(error),
              dynamic.switch_count(), records.size());
  return error < S(0.01) && dynamic.switch_count() == 1 && sufficient &&
         tracked.samples.size() == kinematic.samples.size() && (back - pose).norm() < S(1e-5) &&
         abs(wrench[0] - S(1)) < S(1e-3) && limited.allFinite() && relative.allFinite() &&
         eta == eta;
}

int main() {
  const bool ok = exercise<double>() && exercise<float>();
  std::printf("unicycle_control %s from -I include: %s\n", UNICYCLE_CONTROL_VERSION_STRING,
              ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
