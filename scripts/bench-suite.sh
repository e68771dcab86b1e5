#!/usr/bin/env bash
# The throughput of a suite (docs/scale.md, "Throughput"): runs the bundled suite (or the folder
# given) at -j 1 and -j 2, with and without rendering, and each of its scenarios alone, and prints
# wall and CPU (user + sys, this process and its children) seconds of each, with the prediction
# (sum of single runs) / N + start-up, start-up being `mrtsltp check` of the folder (the suite
# loads and checks every file before it runs any). On a shared machine the wall times are upper
# bounds; the CPU times are what the work costs.
# Usage: scripts/bench-suite.sh [SCENARIO_DIR]   (a built tree: build/bin/mrtsltp)
set -euo pipefail
cd "$(dirname "$0")/.."
suite=${1:-scenarios}
tool=build/bin/mrtsltp
out=out/bench-suite
test -x "$tool" || { echo "bench-suite: build first ($tool is missing)" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
TIMEFORMAT='%R %U %S'

# measure NAME COMMAND...: runs it (output to $out/NAME.log) and prints "wall cpu".
measure() {
  local name=$1 t
  shift
  t=$({ time "$@" >"$out/$name.log" 2>&1; } 2>&1) || {
    echo "bench-suite: $name failed (see $out/$name.log)" >&2
    exit 1
  }
  awk -v t="$t" 'BEGIN { split(t, v, " "); printf "%.2f %.2f\n", v[1], v[2] + v[3] }'
}

files=("$suite"/*.yaml)
n=${#files[@]}
read -r check_wall check_cpu < <(measure check "$tool" check "$suite")
echo "machine: $(nproc) processors, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "suite: $suite, $n files; start-up (mrtsltp check $suite): ${check_wall} s wall, ${check_cpu} s CPU"
echo
printf '| rendering | sum of single runs, wall / CPU [s] | -j | suite wall [s] | suite CPU [s] | predicted wall: sum / j + start-up [s] |\n'
printf '|---|---|---|---|---|---|\n'
for render in no yes; do
  flag=()
  [[ $render == no ]] && flag=(--no-render)
  sum_wall=0 sum_cpu=0
  for f in "${files[@]}"; do
    name=$(basename "$f" .yaml)
    read -r w c < <(measure "single-$render-$name" "$tool" run "$f" -o "$out/single-$render/$name" "${flag[@]}")
    sum_wall=$(awk -v a="$sum_wall" -v b="$w" 'BEGIN { print a + b }')
    sum_cpu=$(awk -v a="$sum_cpu" -v b="$c" 'BEGIN { print a + b }')
  done
  for j in 1 2; do
    read -r w c < <(measure "suite-$render-j$j" "$tool" run "$suite" -o "$out/suite-$render-j$j" -j "$j" "${flag[@]}")
    predicted=$(awk -v s="$sum_wall" -v j="$j" -v u="$check_wall" 'BEGIN { printf "%.2f", s / j + u }')
    printf '| %s | %.2f / %.2f | %d | %s | %s | %s |\n' "$render" "$sum_wall" "$sum_cpu" "$j" "$w" "$c" "$predicted"
  done
done
echo
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
