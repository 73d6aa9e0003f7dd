#!/usr/bin/env bash
# Builds everything and runs the whole test suite (GoogleTest through CTest). The window
# tests run under Xvfb when it is installed (scripts/install-deps.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
jobs=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)  # GNU nproc would honour those
cmake --build build -j"$jobs"
cd build
# Tests run side by side; each simulation takes one thread unless a test asks for more.
export OMP_NUM_THREADS=1
ctest --output-on-failure -j"$jobs"
