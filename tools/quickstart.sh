#!/usr/bin/env bash
# Fresh Debian 12 machine -> triflock built and the paper's five-UAV flight
# flown into runs/paper-five-uavs (open runs/paper-five-uavs/report.html).
# Installs the Debian packages (as root, or through sudo), builds the browser
# report viewer with npm, builds triflock with CMake (and its Python module, which
# tools/python-path.sh makes importable: docs/python.md) and runs the scenario.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake ninja-build g++ pkg-config libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libhdf5-dev
          libopenmpi-dev openmpi-bin procps libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox chromium valgrind
          python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib python3-pandas)
tools/install-packages.sh "${PACKAGES[@]}" npm

tools/build-viewer.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
tools/python-path.sh build
status=0
./build/triflock run scenarios/paper-five-uavs.yaml -o runs/paper-five-uavs || status=$?
echo "report: runs/paper-five-uavs/report.html"
exit $status
