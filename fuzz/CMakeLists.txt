# libFuzzer target over the scenario loader: configure with clang and -DTRIFLOCK_FUZZ=ON
# (tools/fuzz-smoke.sh does); every library is then instrumented for coverage, ASan and UBSan.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE triflock_scenario)
target_compile_options(scenario_fuzz PRIVATE ${TRIFLOCK_WARNINGS})
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
