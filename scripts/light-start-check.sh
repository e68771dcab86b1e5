#!/usr/bin/env bash
# Fails when the executable given loads MuJoCo, OSMesa, GL, LLVM or libpng, directly or through
# another library (ldd lists what the dynamic loader would load): `mrtsltp` must start light
# (docs/architecture.md, "Two executables"). ctest runs it on mrtsltp, and on mrtsltp-sim
# expecting it to fail, so the check is seen to catch what it looks for.
set -euo pipefail
program="$1"
libraries="$(ldd "$program")"
if heavy="$(grep -Eio 'libmujoco[^ ]*|libOSMesa[^ ]*|libGL[^ ]*|libEGL[^ ]*|libLLVM[^ ]*|libpng[^ ]*' <<<"$libraries" | sort -u)"; then
  echo "light-start-check: $program loads $(tr '\n' ' ' <<<"$heavy")" >&2
  exit 1
fi
echo "light-start-check: $program loads $(wc -l <<<"$libraries") libraries, none of the simulation's"
