#!/usr/bin/env bash
# Runs the paper's example with an already built ltlc ($1).
set -euo pipefail
cd "$(dirname "$0")/.."
LTLC=${1:-build/release/cli/ltlc}
echo "== the task formula (paper eq. 8)"
"$LTLC" parse -F bench/paper.ltl
