#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds the project, then runs the
# paper's section 4.3 case with velocity tuning (the arc of 202 IK points at 2 ms, look-ahead 100,
# 1 ms interpolation, feed override 0.1 at 0.4 s and back at 1.5 s) through the simulated
# controller, EtherCAT drives and MuJoCo robot, and writes its report to out/paper-4.3-arc-tuning/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target mrtsltp
build/bin/mrtsltp run scenarios/paper-4.3-arc-tuning.yaml -o out/paper-4.3-arc-tuning
echo "report: out/paper-4.3-arc-tuning/index.html (summary.json, trajectory.csv, junit.xml, plots/, frames/)"
