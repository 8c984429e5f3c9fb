cmake_minimum_required(VERSION 3.25)
project(triflock VERSION 0.1.0 LANGUAGES CXX C ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TRIFLOCK_BUILD_TESTS "Build the test suite" ON)
option(TRIFLOCK_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(TRIFLOCK_PYTHON "Build the Python module (docs/python.md; skipped when pybind11 is not found)" ON)
option(TRIFLOCK_MPI "Build sweeps over MPI ranks (docs/cluster.md; skipped when MPI is not found)" ON)

option(TRIFLOCK_FUZZ "Build the libFuzzer target fuzz/scenario_fuzz (needs clang; instruments every library)" OFF)
if(TRIFLOCK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRIFLOCK_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # vptr checks need RTTI, which the controller core is built without
  set(_triflock_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
      -fno-omit-frame-pointer -g)
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:${_triflock_fuzz_flags}>")
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# trajectory.h5 (docs/report-data.md): the HDF5 C library, Debian's libhdf5-dev
find_package(HDF5 COMPONENTS C)
if(NOT HDF5_FOUND)
  message(FATAL_ERROR "HDF5 not found: triflock writes and reads trajectory.h5 with the HDF5 C library. "
                      "Install Debian's libhdf5-dev (apt-get install libhdf5-dev; tools/quickstart.sh does).")
endif()

# the controller core's assertion tier (include/triflock/core/assert.hpp): on in
# every build type but Release (Debug, RelWithDebInfo, MinSizeRel, the sanitizer
# build of tools/sanitize.sh), for every target, so inline core code agrees
add_compile_definitions($<$<NOT:$<CONFIG:Release>>:TRIFLOCK_ASSERTS>)

set(TRIFLOCK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# --- controller core: freestanding (no heap, no exceptions, no RTTI, no I/O)
file(GLOB TRIFLOCK_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(triflock_core STATIC ${TRIFLOCK_CORE_SOURCES})
target_include_directories(triflock_core PUBLIC include)
# -ffp-contract=off: no fused multiply-adds, on a host with FMA as on the target (docs/onboard.md)
# the decision path's literals are written as floats (0.5f); -Wdouble-promotion warns of any
# promotion to double, and GCC's -fsingle-precision-constant makes a literal written without
# its f a float too (clang, which builds the fuzzer, has no such flag) (docs/architecture.md)
target_compile_options(triflock_core PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno
                       -ffp-contract=off)
# the decision path (all but the set-up: formation.cpp's slot offsets and rules.cpp's parameters,
# computed once in double)
set(TRIFLOCK_DECISION_SOURCES ${TRIFLOCK_CORE_SOURCES})
list(FILTER TRIFLOCK_DECISION_SOURCES EXCLUDE REGEX "/(formation|rules)\\.cpp$")
set_source_files_properties(${TRIFLOCK_DECISION_SOURCES} PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fsingle-precision-constant>;-Wdouble-promotion")

# --- controller traces' replayer: freestanding like the core (ports/stm32f405 builds it too)
file(GLOB TRIFLOCK_TRACE_SOURCES CONFIGURE_DEPENDS src/trace/*.cpp)
add_library(triflock_trace STATIC ${TRIFLOCK_TRACE_SOURCES})
target_link_libraries(triflock_trace PUBLIC triflock_core)
target_compile_options(triflock_trace PRIVATE ${TRIFLOCK_WARNINGS} -fno-exceptions -fno-rtti -fno-math-errno
                       -ffp-contract=off)

# --- simulator
file(GLOB TRIFLOCK_SIM_SOURCES CONFIGURE_DEPENDS src/sim/*.cpp)
add_library(triflock_sim STATIC ${TRIFLOCK_SIM_SOURCES})
target_link_libraries(triflock_sim PUBLIC triflock_core Threads::Threads)
# -fno-math-errno: a square root is one instruction, which loops can vectorise
# (the values are the same; nothing in the simulator reads errno)
target_compile_options(triflock_sim PRIVATE ${TRIFLOCK_WARNINGS} -fno-math-errno)

# --- scenario format 1
file(GLOB TRIFLOCK_SCENARIO_SOURCES CONFIGURE_DEPENDS src/scenario/*.cpp)
add_library(triflock_scenario STATIC ${TRIFLOCK_SCENARIO_SOURCES})
# public headers include the sim's and core's; yaml-cpp and fmt only the sources
target_link_libraries(triflock_scenario PUBLIC triflock_sim triflock_core PRIVATE yaml-cpp fmt::fmt)
target_compile_options(triflock_scenario PRIVATE ${TRIFLOCK_WARNINGS})

# --- output writers and the report
include(cmake/report_template.cmake OPTIONAL)
file(GLOB TRIFLOCK_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(triflock_io STATIC ${TRIFLOCK_IO_SOURCES} ${TRIFLOCK_REPORT_SOURCES})
# public headers include the sim's and nlohmann/json; the scenario loader and fmt only the sources
target_link_libraries(triflock_io PUBLIC triflock_sim nlohmann_json::nlohmann_json PRIVATE triflock_scenario fmt::fmt
                      HDF5::HDF5)
target_compile_options(triflock_io PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${TRIFLOCK_WARNINGS}>)

# --- command line
file(GLOB TRIFLOCK_APP_SOURCES CONFIGURE_DEPENDS apps/triflock/*.cpp)
add_executable(triflock ${TRIFLOCK_APP_SOURCES})
target_link_libraries(triflock PRIVATE triflock_io triflock_scenario triflock_sim triflock_trace CLI11::CLI11)
target_compile_options(triflock PRIVATE ${TRIFLOCK_WARNINGS})

# --- sweeps over MPI ranks (docs/cluster.md): Debian's libopenmpi-dev; without it the
# command line is the same and `sweep` is always local
if(TRIFLOCK_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    add_library(triflock_mpi STATIC src/mpi/sweep.cpp)
    target_link_libraries(triflock_mpi PUBLIC triflock_io PRIVATE fmt::fmt MPI::MPI_CXX)
    target_compile_options(triflock_mpi PRIVATE ${TRIFLOCK_WARNINGS})
    target_link_libraries(triflock PRIVATE triflock_mpi)
    target_compile_definitions(triflock PRIVATE TRIFLOCK_HAVE_MPI)
    find_program(TRIFLOCK_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
    message(STATUS "triflock MPI sweeps: built (${MPI_CXX_LIBRARIES})")
  else()
    message(STATUS "triflock MPI sweeps: skipped (MPI not found: apt-get install libopenmpi-dev openmpi-bin, "
                   "as tools/quickstart.sh does)")
  endif()
endif()

if(TRIFLOCK_PYTHON)
  add_subdirectory(python)
endif()
if(TRIFLOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRIFLOCK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TRIFLOCK_FUZZ)
  add_subdirectory(fuzz)
endif()
