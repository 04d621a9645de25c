# pytest under ctest, with the interpreter the module was built for. conftest.py imports the
# module from this build tree only, and fails the run if a test file contributes no test (pytest
# itself exits 5 when it collects nothing). The parking tests compare with the C++ example.
set(parking_args)
if(TARGET parallel_parking)
  set(parking_args --parallel-parking $<TARGET_FILE:parallel_parking>)
endif()
add_test(NAME python_module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
    --module-dir $<TARGET_FILE_DIR:unicycle_control_python> ${parking_args}
    --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(python_module PROPERTIES TIMEOUT 300)

# `cmake --install --component python` into a staging prefix, then import from there alone.
set(python_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_test(NAME python_module_install
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${python_stage}/${UNICYCLE_CONTROL_PYTHON_INSTALL_DIR}
    ${CMAKE_COMMAND} -DPREFIX=${python_stage} -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DPYTHON=${Python3_EXECUTABLE} -DPACKAGES=${python_stage}/${UNICYCLE_CONTROL_PYTHON_INSTALL_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# Each tutorial's Python mirror runs from this build tree and prints what its C++ program prints.
foreach(tutorial IN LISTS UNICYCLE_CONTROL_TUTORIALS)
  if(TARGET tutorial_${tutorial})
    add_test(NAME tutorial_${tutorial}_python
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/check_tutorial.py
        --cpp $<TARGET_FILE:tutorial_${tutorial}>
        --python ${PROJECT_SOURCE_DIR}/examples/tutorials/${tutorial}.py
        --interpreter ${Python3_EXECUTABLE}
        --module-dir $<TARGET_FILE_DIR:unicycle_control_python>)
    set_tests_properties(tutorial_${tutorial}_python PROPERTIES
      PASS_REGULAR_EXPRESSION "tutorial and mirror agree")
  endif()
endforeach()

# The stubs are what generate_stubs.py makes of this build's module (a binding changed without
# them regenerated fails here), and the tests and tutorials are mypy --strict clean against them.
find_program(UNICYCLE_CONTROL_MYPY mypy)
if(UNICYCLE_CONTROL_MYPY)
  add_test(NAME python_stubs_current
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/generate_stubs.py
      $<TARGET_FILE_DIR:unicycle_control_python> ${PROJECT_SOURCE_DIR}/python/unicycle_control.pyi
      --check)
  set_tests_properties(python_stubs_current PROPERTIES PASS_REGULAR_EXPRESSION "the stubs are current")
  file(GLOB tutorial_mirrors ${PROJECT_SOURCE_DIR}/examples/tutorials/*.py)
  add_test(NAME python_mypy_strict
    COMMAND ${CMAKE_COMMAND} -E env MYPYPATH=${PROJECT_SOURCE_DIR}/python
      ${Python3_EXECUTABLE} -m mypy --config-file ${PROJECT_SOURCE_DIR}/pyproject.toml
        --no-incremental ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/python/example.py
        ${tutorial_mirrors})
  set_tests_properties(python_mypy_strict PROPERTIES PASS_REGULAR_EXPRESSION "^Success: no issues")

  # The wheel: built from a copy of the tree, installed into a fresh venv, tested there.
  add_test(NAME python_wheel
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/check_wheel.py ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/wheel ${parking_args})
  set_tests_properties(python_wheel PROPERTIES TIMEOUT 900
    PASS_REGULAR_EXPRESSION "wheel built, installed and tested")
else()
  message(STATUS "mypy not found: the stub, mypy and wheel checks are not run")
endif()
