#!/usr/bin/env bash
# Runs every scenario in scenarios/ as a regression test (the simulation and its thresholds; no
# rendering), then one with its full report so that the off-screen rendering is exercised too.
# Expects a built tree (scripts/test.sh). Exit status: that of `mrtsltp run`.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf out/ci-scenarios
build/bin/mrtsltp check scenarios/
build/bin/mrtsltp run scenarios/ -o out/ci-scenarios/all --no-render
build/bin/mrtsltp run scenarios/paper-4.3-arc-tuning.yaml -o out/ci-scenarios/report
test -s out/ci-scenarios/report/index.html
