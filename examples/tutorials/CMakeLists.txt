# The tutorials: one idea each, about 50 lines, each mirrored in Python (NN_name.py beside it).
# They need only the library (no CLI11). tests/CMakeLists.txt runs each (it exits 1 when its
# outcome fails); python/tests/CMakeLists.txt runs each mirror and compares the two outputs.
set(UNICYCLE_CONTROL_TUTORIALS
  01_parking_kinematic 02_parking_dynamic 03_coordinates 04_control_loop
  05_practical_mode 06_differential_drive 07_noise_and_delay
  CACHE INTERNAL "The tutorials, in reading order")
file(GLOB sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.py)
list(TRANSFORM sources REPLACE "\\.(cpp|py)$" "")
list(REMOVE_DUPLICATES sources)
foreach(tutorial IN LISTS sources)
  if(NOT tutorial IN_LIST UNICYCLE_CONTROL_TUTORIALS)
    message(FATAL_ERROR "examples/tutorials/${tutorial}: not in UNICYCLE_CONTROL_TUTORIALS")
  endif()
endforeach()
foreach(tutorial IN LISTS UNICYCLE_CONTROL_TUTORIALS)
  foreach(ext cpp py)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tutorial}.${ext})
      message(FATAL_ERROR "examples/tutorials/${tutorial}.${ext} is missing: every tutorial "
        "is a C++ program and its Python mirror")
    endif()
  endforeach()
  add_executable(tutorial_${tutorial} ${tutorial}.cpp)
  set_target_properties(tutorial_${tutorial} PROPERTIES OUTPUT_NAME ${tutorial})
  target_link_libraries(tutorial_${tutorial} PRIVATE
    unicycle_control::unicycle_control unicycle_control_dev_options)
endforeach()

# Each tutorial again with exceptions and RTTI off, as firmware builds it (tests/no_exceptions).
foreach(tutorial IN LISTS UNICYCLE_CONTROL_TUTORIALS)
  add_executable(tutorial_${tutorial}_no_exceptions ${tutorial}.cpp)
  target_link_libraries(tutorial_${tutorial}_no_exceptions PRIVATE
    unicycle_control::unicycle_control unicycle_control_dev_options)
  target_compile_options(tutorial_${tutorial}_no_exceptions PRIVATE -fno-exceptions -fno-rtti)
endforeach()
