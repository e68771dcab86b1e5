#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds the project, then plans the
# paper's section 4.3 arc (202 IK points at 2 ms, examples/paper-4.3-arc.csv) with the paper's limits
# (4 rad/s, 30 rad/s^2, look-ahead 100, 1 ms) and
# writes the sampled trajectory and its summary to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target mrtsltp
mkdir -p out
build/bin/mrtsltp plan examples/paper-4.3-arc.csv -o out/paper-4.3-arc-planned.csv \
  --vmax 4 --amax 30 --lookahead 100 --period 0.001 --json | tee out/paper-4.3-arc-plan.json
echo "wrote out/paper-4.3-arc-planned.csv and out/paper-4.3-arc-plan.json"
