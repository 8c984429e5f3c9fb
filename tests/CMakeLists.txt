find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB TRIFLOCK_TEST_SOURCES CONFIGURE_DEPENDS core/*.cpp sim/*.cpp scenario/*.cpp io/*.cpp e2e/*.cpp trace/*.cpp)
add_executable(triflock_tests ${TRIFLOCK_TEST_SOURCES})
target_link_libraries(triflock_tests PRIVATE triflock_io triflock_scenario triflock_sim triflock_trace fmt::fmt nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
# the tests of internal pieces reach their private headers (src/io/number_format.hpp)
target_include_directories(triflock_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
# the firmware's smoke flight, flown on the host too (tests/core/firmware_smoke_test.cpp)
target_sources(triflock_tests PRIVATE ${PROJECT_SOURCE_DIR}/ports/stm32f405/smoke_checks.cpp)
target_include_directories(triflock_tests PRIVATE ${PROJECT_SOURCE_DIR}/ports/stm32f405)
target_compile_definitions(triflock_tests PRIVATE
  TRIFLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRIFLOCK_BINARY="$<TARGET_FILE:triflock>")
add_dependencies(triflock_tests triflock)
gtest_discover_tests(triflock_tests DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/browser/CMakeLists.txt)
  add_subdirectory(browser)
endif()

# the golden determinism check: every shipped scenario and test flight at 1, 2 and 3 threads
# against the checked-in hashes (tools/golden.sh --refresh after an intended change of behaviour)
add_test(NAME golden_hashes COMMAND ${PROJECT_SOURCE_DIR}/tools/golden.sh $<TARGET_FILE:triflock>)
set_tests_properties(golden_hashes PROPERTIES TIMEOUT 600)
# the same flights with the paper's memoryless rules (planner.memory_kib: 0, docs/algorithm.md §12)
add_test(NAME golden_hashes_memoryless COMMAND ${PROJECT_SOURCE_DIR}/tools/golden.sh --set planner.memory_kib=0
         --hashes ${PROJECT_SOURCE_DIR}/tests/golden/hashes-memoryless.txt $<TARGET_FILE:triflock>)
set_tests_properties(golden_hashes_memoryless PROPERTIES TIMEOUT 600)

# tools/sweep-diff.py, the comparison of two sweeps (docs/worlds.md, "Comparing two controllers"),
# on small sweeps the test writes itself (the standard library only)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME sweep_diff COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/sweep_diff_test.py)
  set_tests_properties(sweep_diff PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# the Python module's tests (tests/python, docs/python.md), when the module is built and
# Debian's pytest is found (python3-pytest; the quick start installs it)
if(TARGET _triflock)
  execute_process(COMMAND ${TRIFLOCK_PYTHON_EXECUTABLE} -c "import pytest, pandas"
                  RESULT_VARIABLE _triflock_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_triflock_no_pytest)
    message(STATUS "triflock Python tests: skipped (pytest or pandas not found: apt-get install python3-pytest "
                   "python3-pandas, as tools/quickstart.sh does)")
  else()
    add_test(NAME python COMMAND ${TRIFLOCK_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python PROPERTIES TIMEOUT 600
                         ENVIRONMENT "PYTHONPATH=${TRIFLOCK_PYTHON_PATH};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()

# sweeps over MPI ranks (docs/cluster.md), when they are built: `mpirun -np 3` against a local
# `-j 2` sweep of the same 60 runs
if(TARGET triflock_mpi AND TRIFLOCK_MPIEXEC)
  add_test(NAME mpi_sweep COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/sweep_test.sh ${TRIFLOCK_MPIEXEC}
           $<TARGET_FILE:triflock>)
  set_tests_properties(mpi_sweep PROPERTIES TIMEOUT 600)
endif()
