#!/usr/bin/env bash
# Builds the benchmarks with the default Release flags and with -O3 -march=native, runs both
# (median of 5 repetitions), and counts instructions per closed-loop step with callgrind.
# Needs: apt-get install libbenchmark-dev libboost-dev valgrind
set -euo pipefail
cd "$(dirname "$0")/../.."
for config in release native; do
  flags=""
  [ "$config" = native ] && flags="-O3 -march=native"
  cmake -S . -B "build/bench-$config" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" \
    -DUNICYCLE_CONTROL_BUILD_BENCHMARKS=ON -DUNICYCLE_CONTROL_BUILD_TESTS=OFF \
    -DUNICYCLE_CONTROL_BUILD_EXAMPLES=OFF > /dev/null
  cmake --build "build/bench-$config" -j"$(nproc)" > /dev/null
  echo "== $config (CMAKE_CXX_FLAGS='$flags', Release adds -O3 -DNDEBUG)"
  "build/bench-$config/tests/benchmarks/unicycle_control_benchmarks" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_display_aggregates_only=true \
    --benchmark_color=false | grep -v -E "_(mean|stddev|cv) "
done
echo "== instructions per closed-loop step (callgrind, release build, 20000 steps minus 0 steps)"
counter=build/bench-release/tests/benchmarks/unicycle_control_step_count
for stepper in library odeint; do
  ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$counter" "$stepper" "$1" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'; }
  a=$(ir 0)
  b=$(ir 20000)
  echo "$stepper: $(( (b - a) / 20000 )) instructions per step"
done
