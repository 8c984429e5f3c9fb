# Cross toolchain for a Cortex-M4F (a Crazyflie's STM32F405): Debian 12's arm-none-eabi-gcc 12 with
# newlib (packages gcc-arm-none-eabi, libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-dev for the
# C++ headers). ports/stm32f405 is configured with it (tools/firmware.sh, docs/firmware.md):
#   cmake -S ports/stm32f405 -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-cortex-m4f.cmake
#
# No libstdc++ is linked (Debian ships it only in the 1.5 GB libstdc++-arm-none-eabi-newlib, and the
# core needs none of it): link executables with the C driver (LINKER_LANGUAGE C), which adds
# libgcc and newlib's libc but not -lstdc++, so any use of the C++ runtime (operator new, an
# exception, RTTI) fails to link.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "")
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "")

# the compiler checks build a static library: a test executable would need a linker script
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Cortex-M4 with its single-precision FPU, hard-float ABI (doubles are software: libgcc's
# __aeabi_d*); no fused multiply-add contraction, so results are those of the source's operations
set(TRIFLOCK_M4F_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${TRIFLOCK_M4F_CPU_FLAGS} -ffp-contract=off -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${TRIFLOCK_M4F_CPU_FLAGS} -ffp-contract=off -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${TRIFLOCK_M4F_CPU_FLAGS}")
# our own start-up code (no crt0), newlib-nano, unused sections dropped
set(CMAKE_EXE_LINKER_FLAGS_INIT "${TRIFLOCK_M4F_CPU_FLAGS} -nostartfiles --specs=nano.specs -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
