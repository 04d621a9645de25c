foreach(example parallel_parking diff_drive_robot)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE
    unicycle_control::unicycle_control unicycle_control_dev_options)
endforeach()
