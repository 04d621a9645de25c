# A Cortex-M4F firmware running the practical controllers through ControlLoop in float, for the
# MPS2 AN386 board that Debian's qemu-system-arm emulates (README.md here). Its own project,
# cross-compiled:
#   cmake -S examples/cortex_m4 -B build/cortex-m4 \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-cortex-m4.cmake -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/cortex-m4
# tests/check_firmware.py builds it, runs it in QEMU and compares it with host_runs.cpp.
cmake_minimum_required(VERSION 3.21)
project(unicycle_control_cortex_m4 LANGUAGES C CXX)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "examples/cortex_m4 is a firmware: configure it with "
    "-DCMAKE_TOOLCHAIN_FILE=<repository>/cmake/arm-none-eabi-cortex-m4.cmake")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The library from this checkout, as a subproject (its tests and examples stay off); an
# installed copy works the same through find_package(unicycle_control).
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. unicycle_control EXCLUDE_FROM_ALL)

# firmware: the runs; firmware_harness: the same without the controllers, so that the
# difference of their sizes is the library's part.
foreach(variant firmware firmware_harness)
  add_executable(${variant} firmware.cpp startup.c)
  set_target_properties(${variant} PROPERTIES SUFFIX .elf)
  target_link_libraries(${variant} PRIVATE unicycle_control::unicycle_control)
  target_compile_options(${variant} PRIVATE -ffunction-sections -fdata-sections
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror>)
  target_link_options(${variant} PRIVATE --specs=rdimon.specs
    -T${CMAKE_CURRENT_SOURCE_DIR}/link.ld -Wl,--gc-sections -Wl,--wrap=malloc
    -Wl,-Map=${variant}.map)
  target_link_libraries(${variant} PRIVATE rdimon)
  set_property(TARGET ${variant} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/link.ld)
endforeach()
target_compile_definitions(firmware_harness PRIVATE FIRMWARE_HARNESS_ONLY=1)
