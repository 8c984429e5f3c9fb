#!/usr/bin/env bash
# Runs the whole test suite (unit, scenario, end-to-end, browser and Python tests), then the controller
# core on its Cortex-M4F target under qemu: the smoke flight and the shipped flights' traces
# replayed bit for bit (tools/firmware.sh, which installs the cross toolchain and qemu when
# missing, about 0.9 GB). Expects tools/quickstart.sh to have installed the other packages.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build-viewer.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
(cd tests/browser && { [ -d node_modules ] || npm ci --no-audit --no-fund; })
ctest --test-dir build --output-on-failure -j "$(nproc)"
tools/firmware.sh
