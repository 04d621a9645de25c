# Benchmarks: built on request (-DUNICYCLE_CONTROL_BUILD_BENCHMARKS=ON), never in the default
# test run. Google Benchmark and Boost.Odeint from Debian (libbenchmark-dev, libboost-dev).
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_executable(unicycle_control_benchmarks benchmarks.cpp)
target_link_libraries(unicycle_control_benchmarks PRIVATE
  unicycle_control::unicycle_control benchmark::benchmark Boost::headers)

# A fixed number of steps of one stepper, for instruction counts under callgrind.
add_executable(unicycle_control_step_count step_count.cpp)
target_link_libraries(unicycle_control_step_count PRIVATE
  unicycle_control::unicycle_control Boost::headers)
