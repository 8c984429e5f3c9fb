#!/usr/bin/env bash
# Fuzzes the scenario loader for a short while: builds fuzz/scenario_fuzz with clang, libFuzzer, ASan and
# UBSan in build-fuzz/ and runs it from the seed corpus fuzz/corpus/ (plus scenarios/ and
# tests/data/invalid/) for FUZZ_SECONDS (default 60) or FUZZ_RUNS executions. Fails on any finding; the
# input that caused it is left in build-fuzz/findings/ (minimise it with -minimize_crash=1, fix the bug,
# and check it in under fuzz/corpus/).
# Installs clang and libclang-rt-14-dev (as root, or through sudo) when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(clang libclang-rt-14-dev cmake ninja-build libyaml-cpp-dev libfmt-dev nlohmann-json3-dev libcli11-dev libhdf5-dev)
tools/install-packages.sh "${PACKAGES[@]}"

build="${FUZZ_BUILD_DIR:-build-fuzz}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DTRIFLOCK_FUZZ=ON -DTRIFLOCK_BUILD_TESTS=OFF -DTRIFLOCK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target scenario_fuzz

# new inputs go to a scratch folder, so the checked-in corpus only changes on purpose
work="$build/corpus-work"
findings="$build/findings"
mkdir -p "$work" "$findings"
if [ -n "${FUZZ_RUNS:-}" ]; then limit=(-runs="$FUZZ_RUNS"); else limit=(-max_total_time="${FUZZ_SECONDS:-60}"); fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
log="$build/fuzz.log"
set +e
"$build/fuzz/scenario_fuzz" "${limit[@]}" -dict=fuzz/scenario.dict -timeout=30 -rss_limit_mb=4096 \
  -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" \
  "$work" fuzz/corpus scenarios tests/data/invalid 2>&1 | tee "$log" | grep --line-buffered -E "INITED|DONE|ERROR|SUMMARY|stat::"
status=${PIPESTATUS[0]}
set -e
runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
if [ "$status" -ne 0 ]; then
  echo "fuzz-smoke: FAILED (exit $status) after ${runs:-?} executions; the input is in $findings/, the log in $log" >&2
  tail -40 "$log" >&2
  exit 1
fi
echo "fuzz-smoke: ${runs:-?} executions, no finding"
