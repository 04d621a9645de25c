// The firmware's parking runs on the host, in float (or -DPARKING_RUNS_SCALAR=double), for
// tests/check_firmware.py to compare with what the firmware prints under QEMU.
#include <cstdio>

#include "parking_runs.hpp"

#ifndef PARKING_RUNS_SCALAR
#define PARKING_RUNS_SCALAR float
#endif

int main() {
  using Scalar = PARKING_RUNS_SCALAR;
  static parking_runs::Loops<Scalar> loops;
  parking_runs::run_all(
      loops, [](auto&& update) { update(); },
      [](const char* name, int index, const parking_runs::Outcome<Scalar>& outcome) {
        parking_runs::print_outcome(
            [](const char* format, auto... args) { std::printf(format, args...); }, name, index,
            outcome);
      });
  return 0;
}
