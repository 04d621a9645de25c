# The Python module `unicycle_control` (pybind11), for the interpreter Python3_EXECUTABLE names.
pybind11_add_module(unicycle_control_python
  module.cpp parameters.cpp models.cpp controllers.cpp simulation.cpp)
set_target_properties(unicycle_control_python PROPERTIES
  OUTPUT_NAME unicycle_control
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(unicycle_control_python PRIVATE unicycle_control::unicycle_control)
# The project's warnings, as errors; not its sanitizers (the interpreter is not instrumented).
target_compile_options(unicycle_control_python PRIVATE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)

install(TARGETS unicycle_control_python
  LIBRARY DESTINATION ${UNICYCLE_CONTROL_PYTHON_INSTALL_DIR} COMPONENT python)

if(UNICYCLE_CONTROL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
