#!/usr/bin/env bash
# Installs dependencies, builds ltlc (release, warnings as errors) and runs
# every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --test
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
