// Runs N closed-loop steps with one stepper, so that `valgrind --tool=callgrind` can count
// instructions per step: (Ir(N) - Ir(0)) / N.  usage: step_count library|odeint N
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "closed_loop.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: step_count library|odeint N\n");
    return 2;
  }
  const long n = std::atol(argv[2]);
  const double dt = 1e-3;
  const bench::uc::DynamicModeld model;
  const bench::uc::DynamicControllerd controller;
  double checksum = 0;
  if (std::strcmp(argv[1], "library") == 0) {
    const bench::LibraryStepper lib;
    bench::uc::DynamicStated s = bench::parking_start();
    for (long k = 0; k < n; ++k) lib.step(s, k * dt, dt);
    checksum = s.sum();
  } else if (std::strcmp(argv[1], "odeint") == 0) {
    const bench::OdeintArraySystem sys{&model, &controller};
    bench::OdeintArrayStepper stepper;
    bench::ArrayState x{0, 2, 0, 0, 0};
    for (long k = 0; k < n; ++k) stepper.do_step(sys, x, k * dt, dt);
    checksum = x[0] + x[1] + x[2] + x[3] + x[4];
  } else {
    std::fprintf(stderr, "unknown stepper %s\n", argv[1]);
    return 2;
  }
  std::printf("%s %ld steps, checksum %.12g\n", argv[1], n, checksum);
  return 0;
}
