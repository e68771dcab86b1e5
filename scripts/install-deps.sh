#!/usr/bin/env bash
# Installs every build, test and run dependency of the project from Debian 12 packages.
# Run as root (CI and a fresh machine); with sudo otherwise. Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev
  libcli11-dev
  libyaml-cpp-dev nlohmann-json3-dev
  libmujoco-dev libqhull-dev
  libosmesa6-dev
  libpng-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  chromium
  clang-format-14
  clang-14 libclang-rt-14-dev  # the fuzz targets: clang++-14, libFuzzer and the sanitizers' runtimes
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
