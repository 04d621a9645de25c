find_package(Catch2 2.13 REQUIRED)
include(Catch)

# The Catch2 main in its own object library: compiled once, linked into every test binary.
add_library(unicycle_control_catch_main OBJECT main.cpp)
target_link_libraries(unicycle_control_catch_main PUBLIC Catch2::Catch2)

add_executable(unicycle_control_tests
  test_models.cpp
  test_transforms.cpp
  test_laws.cpp
  test_rk4.cpp
  test_closed_loop.cpp
  test_heading_trig.cpp
  test_validation.cpp
  test_goal_frame.cpp
  test_differential_drive.cpp
  test_input_limits.cpp
  test_sampled_simulation.cpp
  test_simulation.cpp
  test_instantiation.cpp
  test_switching.cpp
  test_tagged_vector.cpp
  test_controllers.cpp
  test_control_loop.cpp
  test_practical.cpp
  test_practical_rest.cpp
  test_slips.cpp
  test_loop_parts.cpp
  test_goal_updates.cpp
  test_docking.cpp
  test_identification.cpp
  test_disturbance_observer.cpp
  test_autodiff.cpp)
target_link_libraries(unicycle_control_tests PRIVATE
  unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
catch_discover_tests(unicycle_control_tests EXTRA_ARGS --warn NoTests)

# Every public template's d/f aliases, generated from the headers by tests/compile/check.py and
# compiled into the unit tests: a missing alias is a build error here (and for the mutation tool).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  file(GLOB alias_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/unicycle_control/*.hpp)
  set(alias_source ${CMAKE_CURRENT_BINARY_DIR}/generated/test_aliases.cpp)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(OUTPUT ${alias_source}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/compile/check.py emit-aliases
      ${PROJECT_SOURCE_DIR} ${alias_source}
    DEPENDS ${alias_headers} ${CMAKE_CURRENT_SOURCE_DIR}/compile/check.py
    COMMENT "Generating the alias instantiations")
  target_sources(unicycle_control_tests PRIVATE ${alias_source})
endif()

# The comparison's baselines (studies/baselines): not library code, tested on their own.
add_executable(unicycle_control_baseline_tests test_baselines.cpp)
target_include_directories(unicycle_control_baseline_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/studies/baselines)
target_link_libraries(unicycle_control_baseline_tests PRIVATE
  unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
catch_discover_tests(unicycle_control_baseline_tests EXTRA_ARGS --warn NoTests)

# The studies' core (studies/core): start families, "reached", hooks, time bound, registry.
if(TARGET unicycle_control_studies_core)
  add_executable(unicycle_control_studies_tests test_studies_core.cpp)
  target_link_libraries(unicycle_control_studies_tests PRIVATE unicycle_control_studies_core
    unicycle_control_catch_main unicycle_control_dev_options)
  catch_discover_tests(unicycle_control_studies_tests EXTRA_ARGS --warn NoTests)
endif()

# The studies' MuJoCo plant (studies/mujoco), where libmujoco-dev is installed.
if(TARGET unicycle_control_studies_mujoco)
  add_executable(unicycle_control_mujoco_tests test_mujoco_plant.cpp)
  target_link_libraries(unicycle_control_mujoco_tests PRIVATE unicycle_control_studies_mujoco
    unicycle_control_catch_main unicycle_control_dev_options)
  catch_discover_tests(unicycle_control_mujoco_tests EXTRA_ARGS --warn NoTests)
endif()

# Counting malloc needs a binary of its own (it replaces malloc) and no sanitizer, which
# replaces malloc itself.
if(NOT UNICYCLE_CONTROL_SANITIZE)
  add_executable(unicycle_control_allocation_tests test_allocation.cpp)
  target_link_libraries(unicycle_control_allocation_tests PRIVATE
    unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
  catch_discover_tests(unicycle_control_allocation_tests EXTRA_ARGS --warn NoTests)
endif()

# The library under -ffast-math: its own NaN and Inf checks must keep working.
add_executable(unicycle_control_fast_math_tests test_fast_math.cpp)
target_link_libraries(unicycle_control_fast_math_tests PRIVATE
  unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
target_compile_options(unicycle_control_fast_math_tests PRIVATE -ffast-math)
catch_discover_tests(unicycle_control_fast_math_tests EXTRA_ARGS --warn NoTests)

# The refusal handler of a build without exceptions, in Catch2 (UNICYCLE_CONTROL_NO_EXCEPTIONS=1
# with the compiler's exceptions on, so that a test handler can throw): its own binary, as the
# macro changes inline functions every unit would otherwise share.
add_executable(unicycle_control_refusal_handler_tests test_refusal_handler.cpp)
target_link_libraries(unicycle_control_refusal_handler_tests PRIVATE
  unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
target_compile_definitions(unicycle_control_refusal_handler_tests PRIVATE
  UNICYCLE_CONTROL_NO_EXCEPTIONS=1)
catch_discover_tests(unicycle_control_refusal_handler_tests EXTRA_ARGS --warn NoTests)

# Reads the floating-point exception flags: nothing else may run in its process.
# Clang, without FENV_ACCESS, may evaluate both sides of a branch and raise flags the program
# never would (it did, on the practical laws in float at -O2); maytrap forbids that, as GCC's
# default -ftrapping-math does, so the flags read are the program's own.
add_executable(unicycle_control_finite_sweep test_finite_sweep.cpp)
target_link_libraries(unicycle_control_finite_sweep PRIVATE
  unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options)
target_compile_options(unicycle_control_finite_sweep PRIVATE
  $<$<CXX_COMPILER_ID:Clang>:-ffp-exception-behavior=maytrap>)
catch_discover_tests(unicycle_control_finite_sweep EXTRA_ARGS --warn NoTests)

# Property-based tests (RapidCheck, Debian librapidcheck-dev), seeded for reproducible CI runs.
find_package(rapidcheck QUIET)
if(rapidcheck_FOUND)
  add_executable(unicycle_control_properties test_properties.cpp)
  target_link_libraries(unicycle_control_properties PRIVATE
    unicycle_control::unicycle_control unicycle_control_catch_main unicycle_control_dev_options
    rapidcheck rapidcheck_catch)
  catch_discover_tests(unicycle_control_properties EXTRA_ARGS --warn NoTests
    PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=10000 seed=42")
else()
  message(WARNING "rapidcheck not found (apt-get install librapidcheck-dev): property tests skipped")
endif()

# The fuzz corpus, replayed through the harness by the ordinary compiler.
add_executable(unicycle_control_fuzz_replay
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_controllers.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
target_link_libraries(unicycle_control_fuzz_replay PRIVATE
  unicycle_control::unicycle_control unicycle_control_dev_options)
add_test(NAME fuzz_corpus_replay
  COMMAND unicycle_control_fuzz_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
set_tests_properties(fuzz_corpus_replay PROPERTIES
  PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs without a trap")

# Every public header compiles on its own.
file(GLOB_RECURSE public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
  CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/unicycle_control/*.hpp)
set(header_sources "")
foreach(header IN LISTS public_headers)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(unicycle_control_header_check OBJECT ${header_sources})
target_link_libraries(unicycle_control_header_check PRIVATE
  unicycle_control::unicycle_control unicycle_control_dev_options)
add_test(NAME headers_compile_alone
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target unicycle_control_header_check)

# ... and with exceptions and RTTI off, as firmware builds them (error.hpp: the handler path).
add_library(unicycle_control_header_check_no_exceptions OBJECT ${header_sources})
target_link_libraries(unicycle_control_header_check_no_exceptions PRIVATE
  unicycle_control::unicycle_control unicycle_control_dev_options)
target_compile_options(unicycle_control_header_check_no_exceptions PRIVATE
  -fno-exceptions -fno-rtti)
add_test(NAME headers_compile_no_exceptions
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
    --target unicycle_control_header_check_no_exceptions)

# Refusals without exceptions reach the handler with what the exception carries; the tutorials
# run the same built without exceptions (tests/no_exceptions/check.py).
foreach(variant exceptions no_exceptions forced)
  add_executable(unicycle_control_refusals_${variant} no_exceptions/refusals.cpp)
  target_link_libraries(unicycle_control_refusals_${variant} PRIVATE
    unicycle_control::unicycle_control unicycle_control_dev_options)
endforeach()
target_compile_options(unicycle_control_refusals_no_exceptions PRIVATE -fno-exceptions -fno-rtti)
target_compile_definitions(unicycle_control_refusals_forced PRIVATE
  UNICYCLE_CONTROL_NO_EXCEPTIONS=1)

# Compile-time checks (tests/compile/check.py) with this build's compiler: the headers with
# `-I include` alone; every header, class template and function template clean under a strict
# consumer's warnings; distinct quantities that must not convert; every template's d/f aliases.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  foreach(check IN ITEMS include-only strict type-errors aliases readme)
    add_test(NAME compile_${check}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/compile/check.py ${check}
        ${CMAKE_CXX_COMPILER} "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
        ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/compile-${check})
  endforeach()
  set_tests_properties(compile_readme PROPERTIES
    PASS_REGULAR_EXPRESSION "builds clean and runs")
  set_tests_properties(compile_include-only PROPERTIES
    PASS_REGULAR_EXPRESSION "from -I include: ok")
  set_tests_properties(compile_strict PROPERTIES
    PASS_REGULAR_EXPRESSION "files clean under the strict flags" FAIL_REGULAR_EXPRESSION "not clean")
  set_tests_properties(compile_type-errors PROPERTIES
    PASS_REGULAR_EXPRESSION "11 of 11 type-error cases hold")
  set_tests_properties(compile_aliases PROPERTIES
    PASS_REGULAR_EXPRESSION "each with its d and f aliases")
endif()

# Install into a staging prefix, then build and run a consumer that uses find_package.
set(staging ${CMAKE_CURRENT_BINARY_DIR}/staging)
add_test(NAME install_to_staging
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${staging})
set_tests_properties(install_to_staging PROPERTIES FIXTURES_SETUP staged_install)
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${staging} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DCMAKE_BUILD_TYPE=Release
    --test-command consumer)
set_tests_properties(consumer_find_package PROPERTIES
  FIXTURES_REQUIRED staged_install
  PASS_REGULAR_EXPRESSION "unicycle_control ${PROJECT_VERSION}: parked with 1 switch")
# The studies are a CMake project of their own: configured alone against the installed library
# (compare, which includes all of studies/core, built and run).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  add_test(NAME studies_standalone
    COMMAND ${CMAKE_CTEST_COMMAND}
      --build-and-test ${PROJECT_SOURCE_DIR}/studies ${CMAKE_CURRENT_BINARY_DIR}/studies_standalone
      --build-generator ${CMAKE_GENERATOR}
      --build-target compare
      --build-options -DCMAKE_PREFIX_PATH=${staging} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DCMAKE_BUILD_TYPE=Release
      --test-command compare --samples 4 --progress off --controllers practical)
  set_tests_properties(studies_standalone PROPERTIES
    FIXTURES_REQUIRED staged_install TIMEOUT 600
    PASS_REGULAR_EXPRESSION "practical +100.0%")
endif()
# 0.x minor versions may break the API (CHANGELOG.md): a request for an older minor is refused.
math(EXPR older_minor "${PROJECT_VERSION_MINOR} - 1")
add_test(NAME consumer_refuses_older_minor
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer_old
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${staging} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DUNICYCLE_CONTROL_REQUEST=${PROJECT_VERSION_MAJOR}.${older_minor})
set_tests_properties(consumer_refuses_older_minor PROPERTIES
  FIXTURES_REQUIRED staged_install
  PASS_REGULAR_EXPRESSION "compatible with requested version")
# The Debian package (`cpack -G DEB`), unpacked, and the consumer built against it; lintian.
find_program(UNICYCLE_CONTROL_DPKG_DEB dpkg-deb)
if(UNICYCLE_CONTROL_DPKG_DEB AND Python3_FOUND)
  add_test(NAME debian_package
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.py ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_VERSION} ${CMAKE_CXX_COMPILER}
      ${CMAKE_GENERATOR})
  set_tests_properties(debian_package PROPERTIES PASS_REGULAR_EXPRESSION "all package checks passed")
endif()

# The same consumer built with nothing but the compiler and `pkg-config --cflags`.
find_program(UNICYCLE_CONTROL_PKG_CONFIG pkg-config)
if(UNICYCLE_CONTROL_PKG_CONFIG)
  add_test(NAME consumer_pkg_config
    COMMAND sh -c "PKG_CONFIG_PATH='${staging}/share/pkgconfig' && export PKG_CONFIG_PATH && \
${CMAKE_CXX_COMPILER} -std=c++17 $(${UNICYCLE_CONTROL_PKG_CONFIG} --cflags unicycle_control) \
${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp -o '${CMAKE_CURRENT_BINARY_DIR}/pkg_config_consumer' && \
'${CMAKE_CURRENT_BINARY_DIR}/pkg_config_consumer' && \
${UNICYCLE_CONTROL_PKG_CONFIG} --modversion unicycle_control")
  set_tests_properties(consumer_pkg_config PROPERTIES
    FIXTURES_REQUIRED staged_install
    PASS_REGULAR_EXPRESSION "unicycle_control ${PROJECT_VERSION}: parked with 1 switch\n${PROJECT_VERSION}")
endif()

# The parallel-parking example, run as a user would, and its figures.
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME parallel_parking_example
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_parallel_parking.py
        $<TARGET_FILE:parallel_parking> ${CMAKE_CURRENT_BINARY_DIR}/parallel_parking)
    set_tests_properties(parallel_parking_example PROPERTIES
      FIXTURES_SETUP parking_csv PASS_REGULAR_EXPRESSION "all parallel_parking checks passed")
    add_test(NAME sweep_shards_and_merge
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py
        $<TARGET_FILE:sweep> ${CMAKE_CURRENT_BINARY_DIR}/sweep)
    set_tests_properties(sweep_shards_and_merge PROPERTIES
      PASS_REGULAR_EXPRESSION "all sweep checks passed")
  endif()
  # The figures need Debian's python3-matplotlib (README's quick start installs it).
  find_program(UNICYCLE_CONTROL_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(UNICYCLE_CONTROL_SYSTEM_PYTHON)
    add_test(NAME parallel_parking_figures
      COMMAND ${UNICYCLE_CONTROL_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py
        ${PROJECT_SOURCE_DIR}/examples/plot_parallel_parking.py
        ${CMAKE_CURRENT_BINARY_DIR}/parallel_parking/parking.csv
        ${CMAKE_CURRENT_BINARY_DIR}/parallel_parking/figures)
    set_tests_properties(parallel_parking_figures PROPERTIES
      FIXTURES_REQUIRED parking_csv PASS_REGULAR_EXPRESSION "all figure checks passed")
  endif()
endif()

# The tutorials, each checking its own outcome (exit 1 if it fails); their Python mirrors are
# compared with them in python/tests/CMakeLists.txt.
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  foreach(tutorial IN LISTS UNICYCLE_CONTROL_TUTORIALS)
    add_test(NAME tutorial_${tutorial} COMMAND tutorial_${tutorial})
  endforeach()
  if(Python3_FOUND)
    add_test(NAME tutorial_comparison_self_test
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial.py --self-test)
    set_tests_properties(tutorial_comparison_self_test PROPERTIES
      PASS_REGULAR_EXPRESSION "all tutorial comparison self-tests passed")
  endif()
endif()

if(Python3_FOUND)
  set(no_exceptions_tutorials "")
  if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
    foreach(tutorial IN LISTS UNICYCLE_CONTROL_TUTORIALS)
      list(APPEND no_exceptions_tutorials $<TARGET_FILE:tutorial_${tutorial}>
        $<TARGET_FILE:tutorial_${tutorial}_no_exceptions>)
    endforeach()
  endif()
  add_test(NAME no_exceptions_handler_and_tutorials
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/no_exceptions/check.py
      $<TARGET_FILE:unicycle_control_refusals_exceptions>
      $<TARGET_FILE:unicycle_control_refusals_no_exceptions>
      $<TARGET_FILE:unicycle_control_refusals_forced> ${no_exceptions_tutorials})
  set_tests_properties(no_exceptions_handler_and_tutorials PROPERTIES
    PASS_REGULAR_EXPRESSION "7 refusals reach the handler as the exception")
endif()

# The Cortex-M4F firmware (examples/cortex_m4) in QEMU against the host's float runs, where
# Debian's gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm are installed (.ci/run
# installs them and requires this test).
find_program(UNICYCLE_CONTROL_ARM_GXX arm-none-eabi-g++)
find_program(UNICYCLE_CONTROL_QEMU_ARM qemu-system-arm)
if(UNICYCLE_CONTROL_BUILD_EXAMPLES AND Python3_FOUND AND UNICYCLE_CONTROL_ARM_GXX
   AND UNICYCLE_CONTROL_QEMU_ARM)
  add_test(NAME firmware_cortex_m4_qemu
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cortex-m4
      $<TARGET_FILE:cortex_m4_host_runs_float> $<TARGET_FILE:cortex_m4_host_runs_double>)
  set_tests_properties(firmware_cortex_m4_qemu PROPERTIES
    PASS_REGULAR_EXPRESSION "the firmware's runs in QEMU match the host's float runs"
    TIMEOUT 900)
endif()

# The differential-drive example parks at a goal given on the command line and rejects bad flags.
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  add_test(NAME diff_drive_robot_parks
    COMMAND diff_drive_robot --goal 3,-2,3.1 --start 0,0,-3.1 --rate 20 --max-wheel-torque 0.5
      --noise-position 0.001 --duration 60)
  set_tests_properties(diff_drive_robot_parks PROPERTIES
    PASS_REGULAR_EXPRESSION "goal reached      at t = [0-9.]+ s")
  add_test(NAME diff_drive_robot_rejects_bad_rate COMMAND diff_drive_robot --goal 1,1,0 --rate 0)
  set_tests_properties(diff_drive_robot_rejects_bad_rate PROPERTIES
    PASS_REGULAR_EXPRESSION "diff_drive_robot: --rate: must be within 1..1000 Hz, got 0")
  add_test(NAME diff_drive_robot_requires_goal COMMAND diff_drive_robot --rate 50)
  set_tests_properties(diff_drive_robot_requires_goal PROPERTIES
    PASS_REGULAR_EXPRESSION "diff_drive_robot: --goal is required")
endif()

# The head-to-head comparison: summary columns, shard merge, bad flags (tests/check_compare.py).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES AND Python3_FOUND)
  add_test(NAME compare_summary_shards_and_flags
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py
      $<TARGET_FILE:compare> $<TARGET_FILE:sweep> ${CMAKE_CURRENT_BINARY_DIR}/compare)
  set_tests_properties(compare_summary_shards_and_flags PROPERTIES
    PASS_REGULAR_EXPRESSION "all compare checks passed")
  # The practical mode's targets against graceful, on robots drawn from the tuner's range and
  # every start family (tests/check_practical_targets.py).
  add_test(NAME practical_targets_on_robots_from_the_range
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_practical_targets.py
      ${PROJECT_SOURCE_DIR}/studies/compare_grid.py $<TARGET_FILE:compare> --robots 8
      --samples 40)
  set_tests_properties(practical_targets_on_robots_from_the_range PROPERTIES
    PASS_REGULAR_EXPRESSION "all practical targets met")
  # Docking from staging starts against opennav_docking (tests/check_docking.py).
  add_test(NAME docking_from_staging_starts
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_docking.py
      $<TARGET_FILE:dock>)
  set_tests_properties(docking_from_staging_starts PROPERTIES
    PASS_REGULAR_EXPRESSION "all docking checks passed")
  # The comparison on the MuJoCo robot (tests/check_mujoco_compare.py).
  if(TARGET unicycle_control_studies_mujoco)
    add_test(NAME compare_on_mujoco
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_mujoco_compare.py
        $<TARGET_FILE:compare>)
    set_tests_properties(compare_on_mujoco PROPERTIES
      PASS_REGULAR_EXPRESSION "all mujoco compare checks passed")
    add_test(NAME dock_on_mujoco
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_mujoco_dock.py
        $<TARGET_FILE:dock>)
    set_tests_properties(dock_on_mujoco PROPERTIES
      PASS_REGULAR_EXPRESSION "all mujoco dock checks passed")
  endif()
endif()

# Every example has --version, and takes --flag=value as well as --flag value (CLI11).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES)
  foreach(example parallel_parking diff_drive_robot robustness sweep compare)
    add_test(NAME ${example}_version COMMAND ${example} --version)
    set_tests_properties(${example}_version PROPERTIES
      PASS_REGULAR_EXPRESSION "^${example} \\(unicycle_control ${PROJECT_VERSION}\\)")
  endforeach()
  add_test(NAME diff_drive_robot_flag_equals_value
    COMMAND diff_drive_robot --goal=1,1,0 --rate=50 --duration=30 --controller=dynamic)
  set_tests_properties(diff_drive_robot_flag_equals_value PROPERTIES
    PASS_REGULAR_EXPRESSION "goal reached      at t = [0-9.]+ s")
endif()

# The robustness study's nominal scenario as a property (tests/check_robustness.py): on 1000
# seeded starts per seed each controller reaches the goal in at least 97 % of the runs, and every
# miss started in the switching set D_eta_bar (its eta computed by the script from the start pose).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES AND Python3_FOUND)
  add_test(NAME robustness_nominal
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_robustness.py
      $<TARGET_FILE:robustness> ${CMAKE_CURRENT_BINARY_DIR}/robustness 1 2)
  set_tests_properties(robustness_nominal PROPERTIES
    PASS_REGULAR_EXPRESSION "all robustness checks passed")
endif()

# The studies' memory does not grow with the number of runs (tests/check_memory.py); not under
# the sanitizers, whose allocator holds freed memory in quarantine.
if(UNICYCLE_CONTROL_BUILD_EXAMPLES AND Python3_FOUND AND NOT UNICYCLE_CONTROL_SANITIZE)
  add_test(NAME studies_memory_flat
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_memory.py
      $<TARGET_FILE:sweep> $<TARGET_FILE:compare> $<TARGET_FILE:robustness>
      ${CMAKE_CURRENT_BINARY_DIR}/memory)
  set_tests_properties(studies_memory_flat PROPERTIES
    PASS_REGULAR_EXPRESSION "all memory checks passed" RUN_SERIAL TRUE)
endif()

# Any argv: every tool exits 0 or 2 with a message, never a signal, an uncaught exception or a
# half-written output (tests/check_argv.py; seeded random argv from each tool's --help).
if(UNICYCLE_CONTROL_BUILD_EXAMPLES AND Python3_FOUND)
  add_test(NAME examples_any_argv
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_argv.py
      ${CMAKE_CURRENT_BINARY_DIR}/argv 1 60 $<TARGET_FILE:parallel_parking>
      $<TARGET_FILE:diff_drive_robot> $<TARGET_FILE:robustness> $<TARGET_FILE:sweep>
      $<TARGET_FILE:compare>)
  set_tests_properties(examples_any_argv PROPERTIES
    PASS_REGULAR_EXPRESSION "all argv checks passed" TIMEOUT 600)
endif()

# Every citation of docs/derivations.md resolves; every header README names exists.
if(Python3_FOUND)
  add_test(NAME docs_citations_resolve
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_citations_resolve PROPERTIES PASS_REGULAR_EXPRESSION " 0 problems")
  # Every figure in README and in the headers' comments has its home on a docs/ page.
  add_test(NAME docs_figures_traceable
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_figures.py
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_figures_traceable PROPERTIES PASS_REGULAR_EXPRESSION " 0 problems")
endif()

# The mutation tool's generator (tests/mutation), on snippets whose mutants are known by hand.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME mutation_generator
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/mutation/test_mutants.py)
  set_tests_properties(mutation_generator PROPERTIES PASS_REGULAR_EXPRESSION "OK")
endif()
