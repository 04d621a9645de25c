# Installs the python component into PREFIX and imports the module from PACKAGES (PYTHONPATH),
# checking that it is that copy and that it runs a controller.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --component python --prefix ${PREFIX}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed: ${status}")
endif()
execute_process(COMMAND ${PYTHON} -c
  "import os, unicycle_control as uc; f = os.path.realpath(uc.__file__); assert f.startswith(os.path.realpath('${PACKAGES}')), f; print(uc.__version__, uc.KinematicController().compute([0.0, 2.0, 0.0]).law)"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the installed module does not import: ${err}")
endif()
message(STATUS "installed module: ${out}")
