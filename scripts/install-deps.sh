#!/usr/bin/env bash
# Installs the Debian 12 packages ltlc needs (listed in DEVELOPERS.md).
# Idempotent and quiet when everything is already installed.
set -euo pipefail
# Usage: install-deps.sh [--test]   (--test adds what only the test suite needs)
packages=(cmake ninja-build g++ clang
          libeigen3-dev libboost-graph-dev libboost-dev libsuitesparse-dev
          nlohmann-json3-dev libbdd-dev libcli11-dev libgtest-dev libbenchmark-dev
          zlib1g-dev liblapack-dev libblas-dev libgfortran-12-dev
          pybind11-dev python3-dev python3-numpy
          libopenmpi-dev openmpi-bin libnlopt-cxx-dev)
if [ "${1:-}" = "--test" ]; then
  # chromium: the animation test takes a headless screenshot;
  # spin, lbt: peer translators for the opt-in language comparison tests;
  # valgrind: memcheck on the end-to-end run (tests/cli/CMakeLists.txt);
  # python3-pytest: the Python module's tests; graphviz: its notebook drawing (tests/python).
  packages+=(chromium spin lbt valgrind python3-pytest graphviz)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
