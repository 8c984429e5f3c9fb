find_package(benchmark REQUIRED)
# Google Benchmark microbenchmarks of the hot paths (docs/benchmarks.md)
add_executable(triflock_microbench microbench.cpp)
target_link_libraries(triflock_microbench PRIVATE triflock_io triflock_sim benchmark::benchmark)
# the obstacle index it measures is an internal of the simulator (src/sim/obstacle_index.hpp)
target_include_directories(triflock_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src)
# replays every controller decision of the given scenarios, for callgrind
# (tools/controller-instructions.sh); needs valgrind's client-request header
find_path(TRIFLOCK_VALGRIND_INCLUDE valgrind/callgrind.h)
if(TRIFLOCK_VALGRIND_INCLUDE)
  add_executable(triflock_decision_replay decision_replay.cpp)
  target_include_directories(triflock_decision_replay PRIVATE ${TRIFLOCK_VALGRIND_INCLUDE})
  target_link_libraries(triflock_decision_replay PRIVATE triflock_scenario triflock_sim triflock_core)
endif()
