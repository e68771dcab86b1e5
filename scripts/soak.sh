#!/usr/bin/env bash
# The soak: plans N random polylines with random command sequences (feed overrides, stops and
# resumes at any time from t = 0, inside transitions too) and checks each with the tests'
# independent checker (tests/planner/trajectory_check.hpp), unfiltered and, for one case in four,
# through an S-filter. Usage: scripts/soak.sh N [FIRST_SEED]  (default FIRST_SEED 1000000).
# The seeds are split across the machine's cores; a failure names its seed, which
# `MRTSLTP_SOAK_FIRST_SEED=SEED MRTSLTP_SOAK_CASES=1 build/bin/planner_soak` replays.
# Builds build/bin/planner_soak in ./build (configured as scripts/test.sh does, if it is not).
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/soak.sh N [FIRST_SEED]  (N, FIRST_SEED: whole numbers, N >= 1)" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
[[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -ge 1 ] || usage
cases=$1
first=${2:-1000000}
[[ "$first" =~ ^[0-9]+$ ]] || usage
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMRTSLTP_WERROR="${MRTSLTP_WERROR:-OFF}"
fi
cmake --build build -j2 --target planner_soak
# glibc's allocator hands freed memory back to the system after every case and page-faults it in
# again for the next: keeping it halves the soak's CPU time (docs/architecture.md, "The soak").
export MALLOC_TOP_PAD_=67108864 MALLOC_TRIM_THRESHOLD_=268435456
jobs=$(nproc)
[ "$jobs" -le "$cases" ] || jobs=$cases
per=$(( (cases + jobs - 1) / jobs ))
start=$(date +%s)
pids=()
for ((j = 0; j < jobs; ++j)); do
  from=$(( first + j * per ))
  count=$(( cases - j * per < per ? cases - j * per : per ))
  [ "$count" -gt 0 ] || break
  MRTSLTP_SOAK_FIRST_SEED=$from MRTSLTP_SOAK_CASES=$count \
    build/bin/planner_soak --gtest_brief=1 > "build/soak-$j.log" 2>&1 &
  pids+=($!)
done
status=0
for j in "${!pids[@]}"; do
  if ! wait "${pids[$j]}"; then
    status=1
    echo "soak: part $j failed:" >&2
    grep -v '^soak: ' "build/soak-$j.log" >&2 || true
  fi
done
elapsed=$(( $(date +%s) - start ))
if [ "$status" -eq 0 ]; then
  echo "soak: $cases cases (seeds $first to $(( first + cases - 1 ))) passed in ${elapsed} s on $jobs processes"
fi
exit "$status"
