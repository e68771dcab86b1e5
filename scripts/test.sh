#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs every test: installs the Debian packages, builds in
# Release (docs/cli.md: build/bin/mrtsltp) and runs ctest. MRTSLTP_WERROR=ON (as CI sets it)
# makes compiler warnings errors.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMRTSLTP_WERROR="${MRTSLTP_WERROR:-OFF}"
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
