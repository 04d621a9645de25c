# A downstream project: finds the installed package and uses it as robot code would.
cmake_minimum_required(VERSION 3.21)
project(unicycle_control_consumer LANGUAGES CXX)
# The version asked for; ctest asks for 0.1 as well, which a 0.2 package must refuse.
set(UNICYCLE_CONTROL_REQUEST 0.2 CACHE STRING "unicycle_control version to ask for")
find_package(unicycle_control ${UNICYCLE_CONTROL_REQUEST} REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE unicycle_control::unicycle_control)
