#!/usr/bin/env bash
# Builds the planner-only configuration (Eigen only: the planner, the robot, io and the light
# command-line tool) with AddressSanitizer and UndefinedBehaviorSanitizer and runs their tests and
# the plan command's tests; any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRTSLTP_SANITIZE=ON -DMRTSLTP_WERROR="${MRTSLTP_WERROR:-OFF}" \
  -DMRTSLTP_BUILD_SIM=OFF -DMRTSLTP_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j2 --target planner_tests robot_tests io_tests alloc_tests cli_tests mrtsltp
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# PlanMemory measures the process's peak resident set: under AddressSanitizer that is its shadow
# memory and quarantine, not the planner's; the Release tests (scripts/test.sh) check it.
ctest --test-dir build-sanitize --output-on-failure -j2 -E '^PlanMemory\.'
