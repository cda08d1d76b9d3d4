#!/usr/bin/env bash
# Runs the paper's example (Loizou & Kyriakopoulos 2004, Sec. IV-V) through
# the whole pipeline with an already built ltlc ($1): the spec is checked and
# compiled (automaton, non-blocking sub-automaton, Δ table), the closed loop
# is simulated, and the trace is checked against the spec.
set -euo pipefail
cd "$(dirname "$0")/.."
LTLC=${1:-build/release/cli/ltlc}
OUT=out/loizou2004
echo "== spec (specs/loizou2004.ltlc)"
"$LTLC" spec specs/loizou2004.ltlc
"$LTLC" run specs/loizou2004.ltlc -o "$OUT"
echo "== Δ table ($OUT/delta.md)"
cat "$OUT/delta.md"
echo
echo "Artifacts in $OUT/: automaton.hoa nonblocking.hoa automaton.dot delta.json delta.md"
echo "  trace.csv summary.json figure.svg animation.html junit.xml"
