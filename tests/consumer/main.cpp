#include <cstdio>
#include <unicycle_control/unicycle_control.hpp>

int main() {
  namespace uc = unicycle_control;
  uc::DynamicState<double> start;
  start << 0.0, 2.0, 0.0, 0.0, 0.0;
  const auto run = uc::simulate(uc::DynamicModeld{}, uc::DynamicControllerd{}, start, {1e-3, 40.0});
  const double error = run.samples.back().state.head<2>().norm();
  if (!(error < 1e-2)) {
    std::printf("did not park: final position error %g m\n", error);
    return 1;
  }
  std::printf("unicycle_control %s: parked with %d switch\n", UNICYCLE_CONTROL_VERSION_STRING,
              run.switch_count());
  return 0;
}
