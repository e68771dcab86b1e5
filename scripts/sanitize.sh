#!/usr/bin/env bash
# Builds the planner (Eigen only) with AddressSanitizer and UndefinedBehaviorSanitizer and runs
# its tests and the plan command's tests; any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRTSLTP_SANITIZE=ON \
  -DMRTSLTP_BUILD_SIM=OFF -DMRTSLTP_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j2 --target planner_tests cli_tests mrtsltp
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j2
