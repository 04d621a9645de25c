// Google Benchmark: the laws, the switched controllers and a bare sin/cos; one closed-loop RK4 step
// and the whole 20 s parking run, by this library, by Boost.Odeint (std::array and Eigen states)
// and by a naive Eigen::VectorXd RK4; and the latencies that bound a step. Prints, last, each
// closed-loop figure as a ratio to odeint's std::array step measured in the same process, and the
// step against its latency bound.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "closed_loop.hpp"

namespace uc = unicycle_control;

namespace {

constexpr double kDt = 1e-3;
constexpr int kParkingSteps = 20000;  // 20 s at 1 ms

// Inputs cycled through so that the compiler cannot hoist the work out of the loop.
struct States {
  std::array<uc::DynamicStated, 64> s;
  States() {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double a = 0.1 * static_cast<double>(i);
      s[i] << std::sin(a) * 2, std::cos(3 * a), 0.7 * a - 2, 0.3 * std::sin(5 * a), 0.2 * a - 1;
    }
  }
};
const States kStates;

void BM_sincos(benchmark::State& st) {
  std::size_t i = 0;
  for (auto _ : st) {
    const double th = kStates.s[i++ & 63][2];
    benchmark::DoNotOptimize(std::sin(th));
    benchmark::DoNotOptimize(std::cos(th));
  }
}
BENCHMARK(BM_sincos);

template <typename Law>
void law_on_rho(benchmark::State& st, const Law& law) {
  std::size_t i = 0;
  for (auto _ : st) {
    // Transform included: the state -> rho map computes sin and cos of theta.
    benchmark::DoNotOptimize(law(uc::to_double_integrator(kStates.s[i++ & 63])));
  }
}

void BM_law6(benchmark::State& st) {
  const uc::KinematicInvariantLawd law;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(law(uc::to_integrator(kStates.s[i++ & 63].head<3>())));
  }
}
void BM_law7(benchmark::State& st) {
  const uc::KinematicSingularityLawd law;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(law(uc::to_integrator(kStates.s[i++ & 63].head<3>())));
  }
}
void BM_law8(benchmark::State& st) { law_on_rho(st, uc::DynamicInvariantLawd{}); }
void BM_law9(benchmark::State& st) { law_on_rho(st, uc::DynamicSingularityLawd{}); }
BENCHMARK(BM_law6);
BENCHMARK(BM_law7);
BENCHMARK(BM_law8);
BENCHMARK(BM_law9);

void BM_switched_kinematic(benchmark::State& st) {
  const uc::KinematicControllerd c;
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(c.compute(kStates.s[i++ & 63].head<3>()));
}
void BM_switched_dynamic(benchmark::State& st) {
  const uc::DynamicControllerd c;
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(c.compute(kStates.s[i++ & 63]));
}
BENCHMARK(BM_switched_kinematic);
BENCHMARK(BM_switched_dynamic);

// Latency of one stage of the critical chain: theta -> sin/cos -> law -> N -> omega -> theta.
void BM_stage_latency(benchmark::State& st) {
  const uc::DynamicControllerd c;
  uc::DynamicStated s = bench::parking_start();
  s[2] = 0.3;
  s[0] = 0.5;
  for (auto _ : st) {
    const uc::Wrenchd w = c.command(s, uc::Law::kInvariant);
    s[2] += 1e-9 * w[1];  // the next stage's theta depends on this stage's torque
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_stage_latency);

// Latency of one RK4 stage as this library's step runs it: stage k + 1 starts from x0 + h k_k, so
// the four stages form one dependent chain through (v, omega) and (x, y), the heading's sine and
// cosine coming from HeadingTrig::near() (off the chain: theta lags two stages behind).
void BM_rk4_stage_latency(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd c;
  uc::DynamicStated x0 = bench::parking_start();
  x0[0] = 0.5;
  x0[2] = 0.3;
  const auto heading = uc::HeadingTrigd::of(x0[2]);
  uc::DynamicStated s = x0;
  for (auto _ : st) {
    const uc::DynamicStated k =
        model.derivative(s, c.command(s, uc::Law::kInvariant, heading), heading);
    // The next stage's state depends on this stage's derivative; written out coefficient by
    // coefficient as rk4_step does (an Eigen expression here would add packet round trips).
    s[0] = x0[0] + 1e-9 * k[0];
    s[1] = x0[1] + 1e-9 * k[1];
    s[3] = x0[3] + 1e-9 * k[3];
    s[4] = x0[4] + 1e-9 * k[4];  // theta stays: its sine and cosine are off the chain
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_rk4_stage_latency);

// Latency of sin and cos alone on a dependent chain.
void BM_sincos_latency(benchmark::State& st) {
  double th = 0.3;
  for (auto _ : st) {
    th = 0.3 + 1e-9 * (std::sin(th) + std::cos(th));
    benchmark::DoNotOptimize(th);
  }
}
BENCHMARK(BM_sincos_latency);

void BM_step_library(benchmark::State& st) {
  const bench::LibraryStepper lib;
  uc::DynamicStated s = bench::parking_start();
  double t = 0;
  for (auto _ : st) {
    lib.step(s, t, kDt);
    t += kDt;
    benchmark::DoNotOptimize(s);
    if (t > 20) {  // stay on the manoeuvre, not at rest at the origin
      s = bench::parking_start();
      t = 0;
    }
  }
}
void BM_step_odeint_array(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd controller;
  const bench::OdeintArraySystem sys{&model, &controller};
  bench::OdeintArrayStepper stepper;
  bench::ArrayState x{0, 2, 0, 0, 0};
  double t = 0;
  for (auto _ : st) {
    stepper.do_step(sys, x, t, kDt);
    t += kDt;
    benchmark::DoNotOptimize(x);
    if (t > 20) {
      x = {0, 2, 0, 0, 0};
      t = 0;
    }
  }
}
void BM_step_odeint_eigen(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd controller;
  const bench::OdeintEigenSystem sys{&model, &controller};
  bench::OdeintEigenStepper stepper;
  uc::DynamicStated x = bench::parking_start();
  double t = 0;
  for (auto _ : st) {
    stepper.do_step(sys, x, t, kDt);
    t += kDt;
    benchmark::DoNotOptimize(x);
    if (t > 20) {
      x = bench::parking_start();
      t = 0;
    }
  }
}
void BM_step_naive_vectorxd(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd controller;
  const bench::NaiveEigenStepper naive = bench::make_naive(model, controller);
  Eigen::VectorXd x = bench::parking_start();
  double t = 0;
  for (auto _ : st) {
    naive.step(x, kDt);
    t += kDt;
    benchmark::DoNotOptimize(x.data());
    if (t > 20) {
      x = bench::parking_start();
      t = 0;
    }
  }
}
BENCHMARK(BM_step_library);
BENCHMARK(BM_step_odeint_array);
BENCHMARK(BM_step_odeint_eigen);
BENCHMARK(BM_step_naive_vectorxd);

void BM_parking_library(benchmark::State& st) {
  const bench::LibraryStepper lib;
  for (auto _ : st) {
    uc::DynamicStated s = bench::parking_start();
    for (int k = 0; k < kParkingSteps; ++k) lib.step(s, k * kDt, kDt);
    benchmark::DoNotOptimize(s);
  }
}
void BM_parking_library_recorded(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd controller;
  for (auto _ : st) {
    benchmark::DoNotOptimize(uc::simulate(model, controller, bench::parking_start(), {kDt, 20.0}));
  }
}
void BM_parking_odeint_array(benchmark::State& st) {
  const uc::DynamicModeld model;
  const uc::DynamicControllerd controller;
  const bench::OdeintArraySystem sys{&model, &controller};
  bench::OdeintArrayStepper stepper;
  for (auto _ : st) {
    bench::ArrayState x{0, 2, 0, 0, 0};
    for (int k = 0; k < kParkingSteps; ++k) stepper.do_step(sys, x, k * kDt, kDt);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_parking_library)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_parking_library_recorded)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_parking_odeint_array)->Unit(benchmark::kMillisecond);

// Collects each benchmark's real time per iteration [ns] for the closing ratios.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration || run.aggregate_name == "median") {
        ns[run.run_name.function_name] = run.GetAdjustedRealTime() *
                                         benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
                                         benchmark::GetTimeUnitMultiplier(run.time_unit);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  auto& ns = collector.ns;
  const double base = ns["BM_step_odeint_array"];
  if (base <= 0) return 0;  // filtered out: no ratios
  std::printf("\nratios to BM_step_odeint_array (%.2f ns per step), same process:\n", base);
  for (const char* name : {"BM_step_library", "BM_step_odeint_array", "BM_step_odeint_eigen",
                           "BM_step_naive_vectorxd"}) {
    std::printf("  %-28s %6.3f\n", name, ns[name] / base);
  }
  const double run_base = ns["BM_parking_odeint_array"];
  for (const char* name : {"BM_parking_library", "BM_parking_library_recorded"}) {
    std::printf("  %-28s %6.3f (to BM_parking_odeint_array)\n", name, ns[name] / run_base);
  }
  const double bound = 2 * ns["BM_stage_latency"];
  std::printf("latency bound of a step = 2 x BM_stage_latency = %.2f ns (sin/cos chain %.2f ns)\n",
              bound, ns["BM_sincos_latency"]);
  std::printf("  BM_step_library / bound       %6.3f\n", ns["BM_step_library"] / bound);
  const double chain = ns["BM_sincos_latency"] + 4 * ns["BM_rk4_stage_latency"];
  std::printf("this step's chain = BM_sincos_latency + 4 x BM_rk4_stage_latency = %.2f ns\n",
              chain);
  std::printf("  BM_step_library / chain       %6.3f\n", ns["BM_step_library"] / chain);
  return 0;
}
