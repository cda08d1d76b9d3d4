#!/usr/bin/env bash
# Installs dependencies, builds ltlc (release, warnings as errors) and runs
# every test with ctest; then builds the ASan+UBSan preset and runs the suite
# again under the sanitizers (leak detection on), except the generated-code
# compile matrix and the install test, which exercise compilers, not ltlc.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --test
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -LE "codegen-compile|install"
