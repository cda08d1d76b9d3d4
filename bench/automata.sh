#!/usr/bin/env bash
# Automata benchmark (not part of CI): ltlc translate side by side, in one
# run, with whichever of Spot's ltl2tgba, LTL2BA, spin and lbt are on PATH,
# on bench/formulas/*.ltl (bench/formulas/README.md says where each set
# comes from), then the start-up of each tool on small formulas.  Writes the
# automata section of docs/benchmarks.md and per-formula numbers into
# bench/results/automata.csv.
#
#   bench/automata.sh [--ltlc PATH] [--repeat N] [--timeout SECONDS]
#                     [--tools ltlc,ltlc_ba,spot,ltl2ba,spin,lbt] [--startup-runs N] [--startup-only]
#                     [--ltlcross] [--cpu] [--baseline OTHER_LTLC]
#
# --baseline adds another ltlc build (e.g. the one before a change) to the
# start-up table, timed in the same hyperfine runs as the others.
#
# --startup-only measures only the start-up, compile and batch tables and
# rewrites them alone in docs/benchmarks.md.
#
# --ltlcross (with Spot on PATH) also runs ltlcross with ltl2tgba and ltlc as
# its two translators on every formula and records its verdict.
#
# spin and lbt are Debian packages (apt-get install spin lbt); Spot and
# LTL2BA are not, and are used when their executables (ltl2tgba, ltl2ba)
# are on PATH.  Builds a Release ltlc (build/release, target ltlc only)
# unless --ltlc is given.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
ltlc=""
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ltlc) ltlc="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
if [ -z "$ltlc" ]; then
  ltlc="$root/build/release/cli/ltlc"
  cmake --preset release >/dev/null
  cmake --build --preset release --target ltlc >/dev/null
fi
formulas="${LTLC_BENCH_FORMULAS:-$root/bench/formulas}"
exec python3 "$root/bench/automata_bench.py" --ltlc "$ltlc" --formulas "$formulas" \
  --doc "$root/docs/benchmarks.md" --csv "$root/bench/results/automata.csv" \
  --command "bench/automata.sh${args[*]+ ${args[*]}}" "${args[@]+"${args[@]}"}"
