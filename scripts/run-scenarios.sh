#!/usr/bin/env bash
# Runs every scenario in scenarios/ as a regression test (the simulation, its thresholds, and its
# figures against the CI baseline baselines/ci/runs.json; no rendering), then one with its full
# report so that the off-screen rendering is exercised too.
# Expects a built tree (scripts/test.sh). Exits non-zero when any of it fails.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf out/ci-scenarios
build/bin/mrtsltp check scenarios/
if ! build/bin/mrtsltp run scenarios/ -o out/ci-scenarios/all --no-render --baseline baselines/ci; then
  echo "run-scenarios: a threshold failed or a figure got worse than baselines/ci/runs.json." >&2
  echo "run-scenarios: if the change is meant to move the figures, refresh the baseline in its own" >&2
  echo "run-scenarios: commit, saying why: bash scripts/refresh-baseline.sh (docs/scale.md)" >&2
  exit 1
fi
build/bin/mrtsltp run scenarios/paper-4.3-arc-tuning.yaml -o out/ci-scenarios/report
test -s out/ci-scenarios/report/index.html
