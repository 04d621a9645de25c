add_subdirectory(tutorials)
# The examples' command lines are CLI11's (Debian: libcli11-dev), through the studies' core
# (studies/core/cli.hpp, streaming.hpp); the library does not use it.
foreach(example parallel_parking diff_drive_robot)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE unicycle_control_studies_core unicycle_control_dev_options)
endforeach()
