add_subdirectory(tutorials)
# The examples' command lines are CLI11's (Debian: libcli11-dev), through the studies' core
# (studies/core/cli.hpp, streaming.hpp); the library does not use it.
foreach(example parallel_parking diff_drive_robot)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE unicycle_control_studies_core unicycle_control_dev_options)
endforeach()

# The Cortex-M4F firmware's parking runs on the host, in float and in double, with exceptions
# and RTTI off as on the target: tests/check_firmware.py compares the firmware's output with them.
foreach(scalar float double)
  add_executable(cortex_m4_host_runs_${scalar} cortex_m4/host_runs.cpp)
  target_link_libraries(cortex_m4_host_runs_${scalar} PRIVATE
    unicycle_control::unicycle_control unicycle_control_dev_options)
  target_compile_definitions(cortex_m4_host_runs_${scalar} PRIVATE PARKING_RUNS_SCALAR=${scalar})
  target_compile_options(cortex_m4_host_runs_${scalar} PRIVATE -fno-exceptions -fno-rtti)
endforeach()
