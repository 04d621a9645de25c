# A downstream project: finds the installed package and uses it as robot code would.
cmake_minimum_required(VERSION 3.21)
project(unicycle_control_consumer LANGUAGES CXX)
find_package(unicycle_control 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE unicycle_control::unicycle_control)
