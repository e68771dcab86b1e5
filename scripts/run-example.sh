#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds the project, then plans the
# bundled 6-axis example with the paper's limits (4 rad/s, 30 rad/s^2, look-ahead 100, 1 ms) and
# writes the sampled trajectory and its summary to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target mrtsltp
mkdir -p out
build/bin/mrtsltp plan examples/sharp-6axis.csv -o out/sharp-6axis-planned.csv \
  --vmax 4 --amax 30 --lookahead 100 --period 0.001 --json | tee out/sharp-6axis-plan.json
echo "wrote out/sharp-6axis-planned.csv and out/sharp-6axis-plan.json"
