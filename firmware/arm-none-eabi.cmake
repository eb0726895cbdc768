# CMake toolchain file for Cortex-M7 with the double-precision FPU (Debian's gcc-arm-none-eabi and
# libstdc++-arm-none-eabi-newlib). Use: cmake -S firmware -B build-fw
#   -DCMAKE_TOOLCHAIN_FILE=firmware/arm-none-eabi.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# no host program can run: test the compiler by building a static library
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(OCPGEN_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "${OCPGEN_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti")
set(CMAKE_C_FLAGS_INIT "${OCPGEN_CPU_FLAGS} -ffunction-sections -fdata-sections")
# newlib-nano with semihosting; the startup code is the project's own (firmware/startup_*.cpp)
set(CMAKE_EXE_LINKER_FLAGS_INIT "${OCPGEN_CPU_FLAGS} --specs=nano.specs --specs=rdimon.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
