# The examples' command lines are CLI11's (Debian: libcli11-dev); the library does not use it.
add_subdirectory(tutorials)
find_package(CLI11 2.1 REQUIRED)
foreach(example parallel_parking diff_drive_robot robustness sweep compare)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE
    unicycle_control::unicycle_control CLI11::CLI11 unicycle_control_dev_options)
endforeach()
find_package(Threads REQUIRED)
target_link_libraries(robustness PRIVATE Threads::Threads)
target_link_libraries(sweep PRIVATE Threads::Threads)
target_link_libraries(compare PRIVATE Threads::Threads)
