#!/usr/bin/env bash
# The planner as a package, from outside: a planner-only build (-DMRTSLTP_BUILD_SIM=OFF, with
# MuJoCo, yaml-cpp, CLI11 and nlohmann-json hidden from CMake) and its tests, `cmake --install`
# into a fresh prefix, then examples/embed built against that prefix with find_package(mrtsltp)
# and once more with pkg-config, run, and its link checked: no MuJoCo, OSMesa or GL.
set -euo pipefail
cd "$(dirname "$0")/.."
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
hidden=(-DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON
        -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
cmake -S . -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DMRTSLTP_BUILD_SIM=OFF -DMRTSLTP_BUILD_BENCHMARKS=OFF \
  -DMRTSLTP_WERROR="${MRTSLTP_WERROR:-OFF}" "${hidden[@]}"
cmake --build "$work/build" -j2
ctest --test-dir "$work/build" --output-on-failure -j2
cmake --install "$work/build" --prefix "$work/prefix"

echo "package-test: installed files"
(cd "$work/prefix" && find . -type f | sort)
if find "$work/prefix" -type f | grep -Eqv '/include/mrtsltp/planner/[a-z_]+\.hpp$|/libmrtsltp_planner\.a$|/cmake/mrtsltp/mrtsltp[A-Za-z-]*\.cmake$|/pkgconfig/mrtsltp-planner\.pc$'; then
  echo "package-test: the install holds more than the planner" >&2
  exit 1
fi

cmake -S examples/embed -B "$work/embed" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/embed"
pc_dir="$(dirname "$(find "$work/prefix" -name mrtsltp-planner.pc)")"
# shellcheck disable=SC2046
c++ -std=c++17 -O2 examples/embed/main.cpp -o "$work/embed-pc" \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs mrtsltp-planner)

for program in "$work/embed/embed" "$work/embed-pc"; do
  "$program" > "$work/samples.csv"
  rows=$(wc -l < "$work/samples.csv")
  last=$(tail -1 "$work/samples.csv")
  echo "package-test: $(basename "$program"): $rows rows, last $last"
  test "$rows" -gt 1000
  # The helix ends at its last point (cos(2 pi) - 1, sin(2 pi), 0.4 pi), at rest.
  python3 - "$work/samples.csv" <<'PY'
import math, sys
rows = [list(map(float, l.split(","))) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
end = [math.cos(2 * math.pi) - 1, math.sin(2 * math.pi), 0.2 * 2 * math.pi]
assert all(abs(a - b) < 1e-8 for a, b in zip(rows[-1][1:], end)), rows[-1]
assert rows[-1][1:] == rows[-2][1:], "not at rest at the end"
PY
  if readelf -d "$program" | grep NEEDED | grep -Eio 'mujoco|osmesa|libgl|libegl|yaml|png'; then
    echo "package-test: $program links more than the planner needs" >&2
    exit 1
  fi
done
echo "package-test: ok"
