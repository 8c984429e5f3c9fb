#!/usr/bin/env bash
# Runs the whole test suite (unit, scenario, end-to-end and browser tests).
# Expects tools/quickstart.sh to have installed the packages.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build-viewer.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
(cd tests/browser && { [ -d node_modules ] || npm ci --no-audit --no-fund; })
ctest --test-dir build --output-on-failure -j "$(nproc)"
