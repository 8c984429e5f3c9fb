# The STM32F405 port (docs/firmware.md): the controller core's own sources, unchanged, built for a
# Cortex-M4F, and the smoke firmware that flies them under qemu. A separate CMake project,
# configured with the cross toolchain:
#   cmake -S ports/stm32f405 -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-cortex-m4f.cmake
#   cmake --build build-fw
# (tools/firmware.sh does this, checks the result and runs build-fw/smoke.elf under qemu).
cmake_minimum_required(VERSION 3.25)
project(triflock_stm32f405 LANGUAGES C CXX ASM)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "ports/stm32f405 builds for the target: configure with -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-cortex-m4f.cmake")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -Os, the size a flight build would ship; TRIFLOCK_ASSERTS follows the project's rule (on in
# every build type but Release), so the smoke run checks the core's invariants on the target too
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "" FORCE)
endif()
# (TRIFLOCK_PORT_ASSERTS=OFF leaves them out of a MinSizeRel build too: the size a flight ships)
option(TRIFLOCK_PORT_ASSERTS "the core's assertions in build types other than Release" ON)
if(TRIFLOCK_PORT_ASSERTS)
  add_compile_definitions($<$<NOT:$<CONFIG:Release>>:TRIFLOCK_ASSERTS>)
endif()

# TRIFLOCK_PORT_LTO=ON links with link-time optimisation: the core's files inlined into one
# another (the size a flight ships: tools/firmware.sh's build-fw-size)
option(TRIFLOCK_PORT_LTO "link-time optimisation" OFF)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ${TRIFLOCK_PORT_LTO})
# ... and, built for size so, none of GCC's "expensive" second passes (common-subexpression elimination
# again and the like: 368 bytes), no interprocedural constant propagation or argument splitting (their
# clones of the core's rules cost more flash than they save), no loop-header copying, no hoisting
# of loop invariants or common code, no value-range or dominator-based jump threading, no partial
# redundancy elimination (each duplicates code to save a few cycles), no block reordering, no
# second scheduling pass and no saving of registers around calls (they lengthen the code), no
# bit-level constant propagation and no pure-function discovery between files (28 bytes): about
# 860 bytes of the flight path's flash (docs/firmware.md, "Sizes"; without link-time optimisation
# they save nothing there). Given to the link too, where link-time optimisation compiles.
if(TRIFLOCK_PORT_LTO)
  set(TRIFLOCK_SIZE_FLAGS -fno-expensive-optimizations -fno-ipa-cp -fno-ipa-sra -fno-tree-ch -fno-move-loop-invariants -fno-code-hoisting
                          -fno-tree-vrp -fno-tree-dominator-opts -fno-tree-pre -fno-reorder-blocks
                          -fno-schedule-insns2 -fno-caller-saves -fno-tree-bit-ccp -fno-ipa-pure-const)
  add_compile_options("$<$<CONFIG:MinSizeRel>:${TRIFLOCK_SIZE_FLAGS}>")
  add_link_options("$<$<CONFIG:MinSizeRel>:${TRIFLOCK_SIZE_FLAGS}>")
endif()

set(TRIFLOCK_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(TRIFLOCK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# --- the controller core: the same sources and flags as the host's triflock_core (CMakeLists.txt)
file(GLOB TRIFLOCK_CORE_SOURCES CONFIGURE_DEPENDS ${TRIFLOCK_ROOT}/src/core/*.cpp)
set(TRIFLOCK_DECISION_SOURCES ${TRIFLOCK_CORE_SOURCES})
list(FILTER TRIFLOCK_DECISION_SOURCES EXCLUDE REGEX "/(formation|rules)\\.cpp$")
set(TRIFLOCK_SETUP_SOURCES ${TRIFLOCK_CORE_SOURCES})
list(FILTER TRIFLOCK_SETUP_SOURCES INCLUDE REGEX "/(formation|rules)\\.cpp$")
# the decision path, in single-precision constants; in Release (the build for time) compiled as
# one unit, where a function of it with one caller in another file (TRIFLOCK_ONCE,
# src/core/controller_internal.hpp) is inlined into that caller: about 80 instructions off a
# follower's decision (docs/onboard.md). (Not in the build for size: 500 bytes more flash.)
add_library(triflock_decision OBJECT ${TRIFLOCK_DECISION_SOURCES})
target_include_directories(triflock_decision PUBLIC ${TRIFLOCK_ROOT}/include)
target_compile_options(triflock_decision PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno
                       -fsingle-precision-constant -Wdouble-promotion)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_definitions(triflock_decision PRIVATE TRIFLOCK_CORE_ONE_UNIT)
  set_target_properties(triflock_decision PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
add_library(triflock_core STATIC ${TRIFLOCK_SETUP_SOURCES} $<TARGET_OBJECTS:triflock_decision>)
target_include_directories(triflock_core PUBLIC ${TRIFLOCK_ROOT}/include)
target_compile_options(triflock_core PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno)

# --- the smoke firmware
add_executable(smoke smoke.cpp smoke_checks.cpp semihosting.cpp startup.S)
target_link_libraries(smoke PRIVATE triflock_core m)
target_compile_options(smoke PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${TRIFLOCK_WARNINGS}>)
target_link_options(smoke PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld -Wl,-Map=$<TARGET_FILE_DIR:smoke>/smoke.map
                    -Wl,--print-memory-usage)
set_target_properties(smoke PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld
                      # the C driver links libgcc and newlib, no libstdc++ (cmake/toolchain-cortex-m4f.cmake)
                      LINKER_LANGUAGE C)

# --- the trace replayer (docs/onboard.md): the host's replayer sources, unchanged
file(GLOB TRIFLOCK_TRACE_SOURCES CONFIGURE_DEPENDS ${TRIFLOCK_ROOT}/src/trace/*.cpp)
add_library(triflock_trace STATIC ${TRIFLOCK_TRACE_SOURCES})
target_link_libraries(triflock_trace PUBLIC triflock_core)
target_compile_options(triflock_trace PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno)
add_executable(replay replay.cpp semihosting.cpp startup.S)
target_link_libraries(replay PRIVATE triflock_trace triflock_core m)
target_compile_options(replay PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${TRIFLOCK_WARNINGS}>)
target_link_options(replay PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld -Wl,--print-memory-usage)
set_target_properties(replay PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld
                      LINKER_LANGUAGE C)

# --- the size probes (core_probe.cpp): the same firmware with the core's flight path and without
foreach(probe core_probe empty_probe)
  add_executable(${probe} core_probe.cpp semihosting.cpp startup.S)
  target_link_libraries(${probe} PRIVATE triflock_core)
  target_compile_options(${probe} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${TRIFLOCK_WARNINGS}>)
  target_link_options(${probe} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld)
  set_target_properties(${probe} PROPERTIES SUFFIX .elf LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stm32f405.ld
                        LINKER_LANGUAGE C)
endforeach()
target_compile_definitions(core_probe PRIVATE TRIFLOCK_PROBE_CORE)
