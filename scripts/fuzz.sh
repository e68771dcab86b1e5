#!/usr/bin/env bash
# scripts/fuzz.sh SECONDS [TARGET...]: builds the libFuzzer targets (tests/fuzz, docs/fuzzing.md)
# with clang 14 under AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/, then runs
# each (all by default), all at once, for SECONDS from its seed corpus tests/fuzz/corpus/NAME.
# Fails (exit 1) on any crash, broken invariant, sanitizer report, leak, input slower than the
# per-input timeout or larger than the memory limit; the input that did it is
# build-fuzz/fuzz/TARGET/crash-* (or leak-*, timeout-*, oom-*). Prints the executions each target
# reached.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]] || [ "$1" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh SECONDS [TARGET...]" >&2
  exit 2
fi
seconds=$1
shift
all_targets=(position_csv_fuzzer scenario_fuzzer plan_fuzzer)
targets=("${@:-${all_targets[@]}}")
# Per input: a timeout far above any input's normal cost (milliseconds), and a memory limit.
timeout_s=${MRTSLTP_FUZZ_TIMEOUT:-10}
rss_limit_mb=${MRTSLTP_FUZZ_RSS_MB:-2048}

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# Tests and benchmarks off: the fuzz tree builds only the targets and the libraries they link.
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DMRTSLTP_FUZZ=ON -DMRTSLTP_WERROR="${MRTSLTP_WERROR:-OFF}" -DMRTSLTP_BUILD_TESTS=OFF \
  -DMRTSLTP_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j2 --target "${targets[@]}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# One target: its log, and its exit status in $work/status.
run_target() {
  local target=$1 seeds=tests/fuzz/corpus/${1%_fuzzer} work=build-fuzz/fuzz/$1
  local name=${1%_fuzzer}
  mkdir -p "$work/corpus"
  local options=(-max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_limit_mb"
    -print_final_stats=1 -artifact_prefix="$work/")
  if [ -f "tests/fuzz/$name.dict" ]; then options+=(-dict="tests/fuzz/$name.dict"); fi
  if [ -f "tests/fuzz/$name.options" ]; then
    local extra
    read -r -a extra <"tests/fuzz/$name.options"
    options+=("${extra[@]}")
  fi
  # New inputs go to the first folder (the work corpus, kept between runs), never into the seeds.
  local status=0
  build-fuzz/bin/"$target" "${options[@]}" "$work/corpus" "$seeds" >"$work/log" 2>&1 || status=$?
  echo "$status" >"$work/status"
}

# The targets run at the same time, so the step takes SECONDS however many there are; each gets
# its share of the cores (the executions below say how much it did).
echo "fuzz: ${targets[*]} for ${seconds} s"
pids=()
for target in "${targets[@]}"; do
  rm -f "build-fuzz/fuzz/$target/status"
  run_target "$target" &
  pids+=($!)
done
wait "${pids[@]}" || true
failed=()
for target in "${targets[@]}"; do
  work=build-fuzz/fuzz/$target
  status=$(cat "$work/status" 2>/dev/null || echo "?")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -n 1)
  echo "fuzz: $target: ${execs:-?} executions in ${seconds} s, exit $status"
  if [ "$status" != 0 ]; then
    tail -n 60 "$work/log"
    failed+=("$target")
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (logs and inputs in build-fuzz/fuzz/TARGET/)" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran ${seconds} s each without a finding"
