# The studies: compare, sweep and robustness, the programs behind docs/comparison*.md,
# docs/reliability.md and docs/performance.md. A CMake project of its own: built from the
# repository's top level (UNICYCLE_CONTROL_BUILD_STUDIES), or alone against an installed library:
#   cmake -S studies -B build/studies && cmake --build build/studies
# core/ is what the three share (command lines, streaming output, the controller registry, the
# start families, the outcome of a run); baselines/ the controllers they are compared with.
cmake_minimum_required(VERSION 3.21)
project(unicycle_control_studies LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  find_package(unicycle_control 0.2 REQUIRED)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/dev_options.cmake)
endif()

# The command lines are CLI11's (Debian: libcli11-dev); the library does not use it.
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
add_library(unicycle_control_studies_core INTERFACE)
target_include_directories(unicycle_control_studies_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unicycle_control_studies_core INTERFACE
  unicycle_control::unicycle_control CLI11::CLI11 Threads::Threads)

foreach(study robustness sweep compare dock)
  add_executable(${study} ${study}.cpp)
  target_link_libraries(${study} PRIVATE unicycle_control_studies_core unicycle_control_dev_options)
endforeach()

# With MuJoCo (Debian: libmujoco-dev), `compare --plant mujoco` runs the force-driven controllers
# on studies/mujoco/diff_drive.xml. Found by hand: Debian 12's mujocoConfig.cmake names an
# include directory (libqhull_r) that the package does not install.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  message(STATUS "studies: MuJoCo found (${MUJOCO_LIBRARY}): compare and dock --plant mujoco")
  add_library(unicycle_control_studies_mujoco INTERFACE)
  target_include_directories(unicycle_control_studies_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(unicycle_control_studies_mujoco INTERFACE unicycle_control_studies_core
    ${MUJOCO_LIBRARY})
  target_compile_definitions(unicycle_control_studies_mujoco INTERFACE
    UNICYCLE_CONTROL_STUDIES_MUJOCO
    UNICYCLE_CONTROL_STUDIES_MJCF="${CMAKE_CURRENT_SOURCE_DIR}/mujoco/diff_drive.xml")
  target_link_libraries(compare PRIVATE unicycle_control_studies_mujoco)
  target_link_libraries(dock PRIVATE unicycle_control_studies_mujoco)
else()
  message(STATUS "studies: MuJoCo not found (libmujoco-dev): compare without --plant")
endif()
