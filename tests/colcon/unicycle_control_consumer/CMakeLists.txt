# A package of a colcon workspace: finds unicycle_control from the workspace's install space and
# runs the consumer as its test (colcon test runs ctest).
cmake_minimum_required(VERSION 3.21)
project(unicycle_control_consumer LANGUAGES CXX)
find_package(unicycle_control 0.2 REQUIRED)
add_executable(consumer main.cpp)  # tests/consumer/main.cpp, copied in by .ci/colcon-check
target_link_libraries(consumer PRIVATE unicycle_control::unicycle_control)
install(TARGETS consumer DESTINATION bin)
enable_testing()
add_test(NAME parks COMMAND consumer)
set_tests_properties(parks PROPERTIES PASS_REGULAR_EXPRESSION "parked with 1 switch")
