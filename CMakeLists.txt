cmake_minimum_required(VERSION 3.21)

# The version is written once, in the header that consumers without CMake also get.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/unicycle_control/version.hpp version_defines
  REGEX "^#define UNICYCLE_CONTROL_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(line IN LISTS version_defines)
  string(REGEX MATCH "VERSION_([A-Z]+) +([0-9]+)" _ "${line}")
  set(version_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(unicycle_control VERSION ${version_MAJOR}.${version_MINOR}.${version_PATCH}
  DESCRIPTION "DeVon & Bretl (IROS 2007) unicycle controllers, header-only, on Eigen"
  LANGUAGES CXX)

# package.xml (colcon / ROS workspaces) states the version too: it must be this one.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/package.xml package_version REGEX "<version>")
string(REGEX REPLACE ".*<version>([^<]*)</version>.*" "\\1" package_version "${package_version}")
if(NOT package_version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "package.xml has version ${package_version}, version.hpp ${PROJECT_VERSION}")
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(UNICYCLE_CONTROL_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(UNICYCLE_CONTROL_BUILD_EXAMPLES "Build the examples, tutorials and studies" ${PROJECT_IS_TOP_LEVEL})
option(UNICYCLE_CONTROL_BUILD_FUZZER "Build the libFuzzer harness (clang)" OFF)
option(UNICYCLE_CONTROL_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark, Boost)" OFF)
option(UNICYCLE_CONTROL_SANITIZE "Build tests and examples with ASan + UBSan, no recovery" OFF)
option(UNICYCLE_CONTROL_BUILD_PYTHON "Build the Python module where pybind11 is found"
  ${PROJECT_IS_TOP_LEVEL})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(unicycle_control INTERFACE)
add_library(unicycle_control::unicycle_control ALIAS unicycle_control)
target_include_directories(unicycle_control INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(unicycle_control INTERFACE Eigen3::Eigen)
target_compile_features(unicycle_control INTERFACE cxx_std_17)

# Installation: headers, exported target, config and version files.
set(UNICYCLE_CONTROL_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/unicycle_control)
install(TARGETS unicycle_control EXPORT unicycle_control_targets)
install(DIRECTORY include/unicycle_control DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT unicycle_control_targets
  NAMESPACE unicycle_control::
  DESTINATION ${UNICYCLE_CONTROL_CMAKE_DIR})
configure_package_config_file(cmake/unicycle_controlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/unicycle_controlConfig.cmake
  INSTALL_DESTINATION ${UNICYCLE_CONTROL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/unicycle_controlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${PROJECT_BINARY_DIR}/unicycle_controlConfig.cmake
  ${PROJECT_BINARY_DIR}/unicycle_controlConfigVersion.cmake
  DESTINATION ${UNICYCLE_CONTROL_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/unicycle_control COMPONENT license)
# pkg-config, for Meson and Make users: share/pkgconfig (the library is architecture-independent).
configure_file(cmake/unicycle_control.pc.in ${PROJECT_BINARY_DIR}/unicycle_control.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/unicycle_control.pc
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# A Debian package of the installed files (`cpack -G DEB` in the build directory):
# libunicycle-control-dev_<version>_all.deb: headers, CMake config, .pc, and the copyright file
# where Debian wants it (instead of share/doc/unicycle_control/LICENSE).
set(CPACK_PACKAGE_NAME libunicycle-control-dev)
set(CPACK_PACKAGE_VENDOR "unicycle_control developers")
set(CPACK_PACKAGE_DESCRIPTION "Kinematic and dynamic models of the unicycle, the transforms into the
nonholonomic integrator and its extended double integrator, the paper's
invariant-manifold and singularity controllers with the switch on eta, a
practical mode for limited sampled robots, RK4 and closed-loop simulation.
Needs only Eigen; ships a CMake package config and a pkg-config file.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "unicycle_control developers <unicycle-control@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
# Debian's copyright file and changelog, in the package's own doc directory: a component that a
# plain `cmake --install` leaves out and the package takes in.
set(debian_doc ${CMAKE_INSTALL_DATADIR}/doc/${CPACK_PACKAGE_NAME})
configure_file(cmake/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog @ONLY)
find_program(UNICYCLE_CONTROL_GZIP gzip)
if(UNICYCLE_CONTROL_GZIP)
  execute_process(COMMAND ${UNICYCLE_CONTROL_GZIP} -9nf ${PROJECT_BINARY_DIR}/debian/changelog)
  install(FILES ${PROJECT_BINARY_DIR}/debian/changelog.gz DESTINATION ${debian_doc}
    COMPONENT debian EXCLUDE_FROM_ALL)
endif()
install(FILES LICENSE DESTINATION ${debian_doc} RENAME copyright COMPONENT debian EXCLUDE_FROM_ALL)
set(CPACK_COMPONENTS_ALL Unspecified debian)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
include(CPack)

# The API reference: `docs` target where Doxygen is installed (any warning fails it).
if(PROJECT_IS_TOP_LEVEL)
  find_package(Doxygen QUIET)
  if(DOXYGEN_FOUND)
    set(UNICYCLE_CONTROL_HAVE_DOT NO)
    if(DOXYGEN_DOT_FOUND)
      set(UNICYCLE_CONTROL_HAVE_DOT YES)
    endif()
    configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
    add_custom_target(docs
      COMMAND ${DOXYGEN_EXECUTABLE} ${PROJECT_BINARY_DIR}/Doxyfile
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      COMMENT "API reference in ${PROJECT_BINARY_DIR}/docs/html/index.html"
      VERBATIM)
  endif()
endif()

if(UNICYCLE_CONTROL_BUILD_TESTS OR UNICYCLE_CONTROL_BUILD_EXAMPLES)
  include(cmake/dev_options.cmake)
endif()

# The studies (compare, sweep, robustness; their own CMake project) and the examples and
# tutorials, which share the studies' command-line and output helpers (studies/core).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  add_subdirectory(studies)
  add_subdirectory(examples)
endif()

if(UNICYCLE_CONTROL_BUILD_FUZZER)
  add_subdirectory(tests/fuzz)
endif()

if(UNICYCLE_CONTROL_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(UNICYCLE_CONTROL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Python module, for Debian's interpreter unless Python3_EXECUTABLE names another (the first
# python3 on PATH may be one without NumPy or headers). Not in sanitizer builds: an instrumented
# module cannot load into an uninstrumented interpreter.
if(UNICYCLE_CONTROL_BUILD_PYTHON AND NOT UNICYCLE_CONTROL_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter of the Python module")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    # Where `cmake --install` puts the module: dist-packages on Debian, site-packages elsewhere.
    set(python_packages site-packages)
    if(EXISTS /usr/lib/python3/dist-packages)
      set(python_packages dist-packages)
    endif()
    set(UNICYCLE_CONTROL_PYTHON_INSTALL_DIR
      ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${python_packages}
      CACHE PATH "Install directory of the Python module, relative to the prefix")
    add_subdirectory(python)
  else()
    message(STATUS "unicycle_control: no Python module (needs pybind11-dev and python3-dev)")
  endif()
endif()
