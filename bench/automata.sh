#!/usr/bin/env bash
# Automata benchmark (not part of CI): ltlc translate vs spin -f vs lbt on
# bench/formulas/*.ltl (bench/formulas/README.md), side by side in one run.  Writes the table
# into docs/benchmarks.md (automata section) and per-formula numbers into
# bench/results/automata.csv.
#
#   bench/automata.sh [--ltlc PATH] [--repeat N] [--timeout SECONDS]
#
# Installs spin and lbt from Debian when missing, and builds a Release ltlc
# (build/release, target ltlc only) unless --ltlc is given.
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
missing=()
command -v spin >/dev/null || missing+=(spin)
command -v lbt >/dev/null || missing+=(lbt)
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing ${missing[*]} (Debian packages)" >&2
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
if [ -z "$ltlc" ]; then
  ltlc="$root/build/release/cli/ltlc"
  cmake --preset release >/dev/null
  cmake --build --preset release --target ltlc >/dev/null
fi
formulas="${LTLC_BENCH_FORMULAS:-$root/bench/formulas}"
exec python3 "$root/bench/automata_bench.py" --ltlc "$ltlc" --formulas "$formulas" \
  --doc "$root/docs/benchmarks.md" --csv "$root/bench/results/automata.csv" \
  --command "bench/automata.sh" "${args[@]+"${args[@]}"}"
