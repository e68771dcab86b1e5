#!/usr/bin/env bash
# Refreshes the CI baseline (docs/scale.md, "The CI baseline"): runs every bundled scenario without
# rendering and keeps the suite's runs.json as baselines/ci/runs.json, the figures that CI's run of
# scenarios/ is held against. Run it when a change is meant to move the figures (the plant, the
# drives, the controller, a scenario), and commit the file on its own, saying why.
# Expects a built tree (scripts/test.sh). Writes nothing when a scenario fails its thresholds.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf out/baseline-refresh
build/bin/mrtsltp run scenarios/ -o out/baseline-refresh --no-render
mkdir -p baselines/ci
cp out/baseline-refresh/runs.json baselines/ci/runs.json.tmp && mv baselines/ci/runs.json.tmp baselines/ci/runs.json
echo "refresh-baseline: baselines/ci/runs.json ($(grep -c '"scenario"' baselines/ci/runs.json) scenarios)"
