// A Cortex-M4F firmware: the practical kinematic and dynamic controllers, through ControlLoop,
// in float, against an on-target RK4 plant (parking_runs.hpp). It prints each run's outcome
// over semihosting, the instructions one control update takes, and how many heap allocations
// the runs made, and exits with 0 when every run reached its goal.
//
// Instructions are counted with QEMU's -icount shift=0 (one instruction per virtual
// nanosecond) on the MPS2 board's CMSDK timer 0, which counts at the 25 MHz system clock:
// 40 instructions a tick. A loop of known length calibrates that on every run.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "parking_runs.hpp"

#ifndef FIRMWARE_HARNESS_ONLY
#define FIRMWARE_HARNESS_ONLY 0
#endif

namespace {

// CMSDK APB timer 0 of the MPS2 AN385/AN386 (its 32-bit down-counter).
volatile std::uint32_t* const kTimerCtrl = reinterpret_cast<volatile std::uint32_t*>(0x40000000);
volatile std::uint32_t* const kTimerValue = reinterpret_cast<volatile std::uint32_t*>(0x40000004);
volatile std::uint32_t* const kTimerReload = reinterpret_cast<volatile std::uint32_t*>(0x40000008);

void start_timer() {
  *kTimerCtrl = 0;
  *kTimerReload = 0xffffffffu;
  *kTimerValue = 0xffffffffu;
  *kTimerCtrl = 1;  // enable, system clock, no interrupt
}

std::uint32_t ticks() { return 0xffffffffu - *kTimerValue; }

// 4 * n + a few instructions: subs, bne and two nops per pass.
__attribute__((noinline)) void known_loop(std::uint32_t n) {
  __asm__ volatile(
      "1: nop\n"
      "   nop\n"
      "   subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n));
}

#if FIRMWARE_HARNESS_ONLY
// The harness without the library's controllers: the plant, the printing, the timer and the
// heap count, with a zero command for 50 updates a run. Its size is what the full firmware's
// minus the library's part is.
template <typename Input>
struct NoController {
  using Scalar = float;
  struct Output {
    Input command = Input::Zero();
  };
  long updates = 0;
  void reset() { updates = 0; }
  void set_goal(const unicycle_control::Posef&) {}
  bool goal_reached() const { return updates >= 50; }
  long switch_count() const { return 0; }
  template <typename State>
  Output update(float, const State&) {
    ++updates;
    return {};
  }
};
struct NoLoops {
  using Scalar = float;
  NoController<unicycle_control::Velocity<float>> kinematic;
  NoController<unicycle_control::Wrench<float>> dynamic;
};
using FirmwareLoops = NoLoops;
#else
using FirmwareLoops = parking_runs::Loops<float>;
#endif

struct Timing {
  std::uint64_t ticks = 0;
  long updates = 0;
};

Timing timing;

struct Line {
  const char* name;
  int index;
  parking_runs::Outcome<float> outcome;
};
Line lines[2 * parking_runs::kStartCount];  // printed after the runs, out of the timed part

// Built before main by the startup's constructors (a function-local static would bring in
// libsupc++'s guard, which can throw).
FirmwareLoops loops;

}  // namespace

// Heap allocations, counted through the linker's --wrap=malloc: newlib's stdio allocates its
// buffers, the runs must not.
extern "C" {
long heap_allocations = 0;
void* __real_malloc(std::size_t size);
void* __wrap_malloc(std::size_t size) {
  ++heap_allocations;
  return __real_malloc(size);
}
}

int main() {
  std::printf("firmware: unicycle_control %s, Cortex-M4F, float\n",
              UNICYCLE_CONTROL_VERSION_STRING);
  start_timer();
  const std::uint32_t calibration_passes = 100000;
  const std::uint32_t before = ticks();
  known_loop(calibration_passes);
  const std::uint32_t elapsed = ticks() - before;
  std::printf("calibration: %lu passes of 4 instructions in %lu ticks\n",
              static_cast<unsigned long>(calibration_passes), static_cast<unsigned long>(elapsed));

  const long allocations_before = heap_allocations;
  bool all = true;
  int line = 0;
  Timing per_controller[2];
  parking_runs::run_all(
      loops,
      [](auto&& update) {
        const std::uint32_t t0 = ticks();
        update();
        timing.ticks += ticks() - t0;
        ++timing.updates;
      },
      [&](const char* name, int index, const parking_runs::Outcome<float>& outcome) {
        lines[line++] = {name, index, outcome};
        all = all && outcome.reached;
        if (index == parking_runs::kStartCount - 1) {
          per_controller[name[0] == 'd' ? 1 : 0] = timing;
          timing = Timing{};
        }
      });
  const long allocations = heap_allocations - allocations_before;
  for (const Line& l : lines) {
    parking_runs::print_outcome(
        [](const char* format, auto... args) { std::printf(format, args...); }, l.name, l.index,
        l.outcome);
  }
  // An empty timed region, to take the two timer reads out of the update's figure.
  Timing empty;
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t t0 = ticks();
    empty.ticks += ticks() - t0;
    ++empty.updates;
  }
  const char* names[2] = {"kinematic", "dynamic"};
  for (int c = 0; c < 2; ++c) {
    const Timing& t = per_controller[c];
    std::printf("update %s: %ld updates, %llu ticks in all, empty region %llu ticks per 1000\n",
                names[c], t.updates, static_cast<unsigned long long>(t.ticks),
                static_cast<unsigned long long>(empty.ticks));
  }
  std::printf("heap allocations during the runs: %ld\n", allocations);
#if FIRMWARE_HARNESS_ONLY
  std::printf("harness only: no controller\n");
  return allocations == 0 ? 0 : 1;
#else
  std::printf("sizeof ControlLoop: kinematic %u bytes, dynamic %u bytes\n",
              static_cast<unsigned>(sizeof loops.kinematic),
              static_cast<unsigned>(sizeof loops.dynamic));
  std::printf("%s\n", all ? "every run reached its goal" : "NOT every run reached its goal");
  return all && allocations == 0 ? 0 : 1;
#endif
}
