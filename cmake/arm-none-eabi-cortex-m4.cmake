# A toolchain file for a Cortex-M4F (hard-float, single-precision FPU) with Debian's
# gcc-arm-none-eabi and libnewlib-arm-none-eabi, as examples/cortex_m4 builds its firmware:
#   cmake -S examples/cortex_m4 -B build/cortex-m4 \
#     -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi-cortex-m4.cmake
# The library itself needs nothing of it: any C++17 cross compiler that has Eigen's headers will
# do. Exceptions and RTTI are off, as most firmware builds have them.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# Without a board's startup code and linker script a test executable cannot link.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(cortex_m4_flags "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
set(CMAKE_C_FLAGS_INIT "${cortex_m4_flags}")
set(CMAKE_CXX_FLAGS_INIT "${cortex_m4_flags} -fno-exceptions -fno-rtti")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${cortex_m4_flags}")
