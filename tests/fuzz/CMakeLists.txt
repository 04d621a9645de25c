# The libFuzzer harness (clang only: -DUNICYCLE_CONTROL_BUILD_FUZZER=ON with clang++).
add_executable(fuzz_controllers fuzz_controllers.cpp)
target_link_libraries(fuzz_controllers PRIVATE unicycle_control::unicycle_control)
target_compile_options(fuzz_controllers PRIVATE -g -O1
  -fsanitize=fuzzer,address,undefined,float-divide-by-zero -fno-sanitize-recover=all)
target_link_options(fuzz_controllers PRIVATE
  -fsanitize=fuzzer,address,undefined,float-divide-by-zero -fno-sanitize-recover=all)
