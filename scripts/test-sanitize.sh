#!/usr/bin/env bash
# Builds the headless engine and tests with AddressSanitizer and UndefinedBehaviorSanitizer
# and runs the whole suite there: every test of the normal build, the fuzzing, stability,
# energy, determinism, sweep, study and report suites included. (The render tests need the
# front end, which links GL drivers that ASan cannot see into; they run in the normal build.)
# ICEDEM_TEST_SHORT=1 makes the three longest run-based tests (the energy budget pair and the
# determinism test) simulate less time, with the same assertions, so the pass fits in CI;
# the normal build (scripts/test.sh) runs them at full length.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DICEDEM_FRONTEND=OFF -DICEDEM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
jobs=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)  # GNU nproc would honour those
cmake --build build-asan -j"$jobs"
cd build-asan
export OMP_NUM_THREADS=1
export ICEDEM_TEST_SHORT=1
ctest --output-on-failure -j"$jobs"
