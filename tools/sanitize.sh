#!/usr/bin/env bash
# Builds triflock and its test suite with AddressSanitizer and UndefinedBehaviorSanitizer (Debug) in
# build-sanitize/ and runs every test but the browser ones; any sanitizer report fails the run.
# Expects tools/quickstart.sh to have installed the packages (and built the report viewer); installs
# the compiler's sanitizer runtimes (libasan, libubsan come with g++) when missing.
# Without the MPI sweep (TRIFLOCK_MPI=OFF): Open MPI's own allocations still held at exit would be
# reported as leaks of every rank; the release build's ctest runs its test (docs/cluster.md).
# Without the Python module (TRIFLOCK_PYTHON=OFF): an instrumented extension cannot be loaded into
# Debian's uninstrumented python3 (the sanitizer runtime must come first); the release build's
# ctest runs the pytest suite (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake ninja-build g++ libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libhdf5-dev libgtest-dev libgmock-dev)
tools/install-packages.sh "${PACKAGES[@]}"

build="${SANITIZE_BUILD_DIR:-build-sanitize}"
# vptr checks need RTTI, which the controller core is built without (-fno-rtti)
flags="-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DTRIFLOCK_BUILD_BENCH=OFF -DTRIFLOCK_MPI=OFF -DTRIFLOCK_PYTHON=OFF >/dev/null
cmake --build "$build"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build" --output-on-failure -LE browser -j "$(nproc)" --timeout 900
