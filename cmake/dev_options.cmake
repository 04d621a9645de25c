# The project's own binaries (tests, examples, tutorials, studies): ISO C++17 (-std=c++17, not
# the compiler's gnu++ default, so clang-tidy and every compiler see the same language), and an
# INTERFACE target unicycle_control_dev_options with warnings as errors and, if
# UNICYCLE_CONTROL_SANITIZE is on, ASan + UBSan. Never applied to consumers. Included by the
# top-level CMakeLists.txt and by studies/CMakeLists.txt when the studies are built alone.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_library(unicycle_control_dev_options INTERFACE)
target_compile_options(unicycle_control_dev_options INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 reports Eigen 3.4.0's SSE packet loads on 3-float vectors as out of bounds after
  # inlining: a known false positive (Sophus #531, gtsam #1978), not a bug of this library.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
if(UNICYCLE_CONTROL_SANITIZE)
  # UBSan leaves 1.0 / 0.0 and out-of-range float-to-integer casts alone by default:
  # float-divide-by-zero and float-cast-overflow make them errors.
  set(sanitizers -fsanitize=address,undefined,float-divide-by-zero,float-cast-overflow
    -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_compile_options(unicycle_control_dev_options INTERFACE ${sanitizers})
  target_link_options(unicycle_control_dev_options INTERFACE ${sanitizers})
endif()
