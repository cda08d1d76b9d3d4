#!/usr/bin/env bash
# Phase-chain benchmark (not part of CI; docs/benchmarks.md, "Phase chains"): the family
# of bench/chain_spec.py for n phases, timed as whole commands in one run:
#   * ltlc compile of the generated spec (automaton, game, Δ, the five artifacts), for
#     n <= 32 (Δ's vectors have 32 bits: n phases need n controllers);
#   * ltlc translate of the formula (the automaton compile uses), with --ins/--outs;
#   * Spot's ltl2tgba (default) and ltl2tgba -D on the same formula, when on PATH.
# Each cell: wall time, peak memory, states/edges.  Prints a Markdown table.
#
#   bench/chain.sh [--ltlc PATH] [--timeout SECONDS] [--variant "--op U"] [N...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ltlc="$root/build/release/cli/ltlc"
timeout=60
variant=""
ns=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ltlc) ltlc="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --variant) variant="$2"; shift 2 ;;
    *) ns+=("$1"); shift ;;
  esac
done
[ ${#ns[@]} -gt 0 ] || ns=(4 8 12 16 32 64 128)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
have_spot=0
command -v ltl2tgba >/dev/null 2>&1 && have_spot=1

# run LABEL CMD...: "time s, mem MiB" or "timeout"; output in $tmp/out
run() {
  if /usr/bin/time -f "%e %M" -o "$tmp/time" timeout "$timeout" "$@" > "$tmp/out" 2> "$tmp/err"; then
    read -r t m < "$tmp/time"
    printf '%s s, %s MiB' "$t" "$((m / 1024))"
  else
    printf 'over %s s' "$timeout"
    : > "$tmp/out"
  fi
}

header="| n | ltlc compile | automaton | ltlc translate |"
sep="|---|---|---|---|"
if [ $have_spot = 1 ]; then
  header+=" ltl2tgba | ltl2tgba -D |"
  sep+="---|---|"
fi
echo "$header"
echo "$sep"
for n in "${ns[@]}"; do
  # shellcheck disable=SC2086
  python3 "$root/bench/chain_spec.py" "$n" $variant --formula > "$tmp/f.ltl"
  # shellcheck disable=SC2086
  python3 "$root/bench/chain_spec.py" "$n" $variant -o "$tmp/s.ltlc"
  ins=$(tr -c 'a-z0-9_\n' ' ' < "$tmp/f.ltl" | tr ' ' '\n' | grep -E '^o[0-9]' | sort -u | paste -sd, -)
  outs=$(tr -c 'a-z0-9_\n' ' ' < "$tmp/f.ltl" | tr ' ' '\n' | grep -E '^c[0-9]' | sort -u | paste -sd, -)
  row="| $n |"
  if [ "$n" -le 32 ]; then
    row+=" $(run "$ltlc" compile "$tmp/s.ltlc" -o "$tmp/out_dir") |"
    row+=" $(sed -nE 's/^spec [^:]*: automaton ([0-9]+) states, ([0-9]+) edges.*/\1 states, \2 edges/p' "$tmp/out") |"
  else
    row+=" — | — |"
  fi
  row+=" $(run "$ltlc" translate -F "$tmp/f.ltl" --stats --ins "$ins" --outs "$outs" --nondeterministic)"
  row+=" ($(sed -nE 's/^ *states: ([0-9]+), edges: ([0-9]+).*/\1 states, \2 edges/p' "$tmp/out" | head -1)) |"
  if [ $have_spot = 1 ]; then
    for opt in "" "-D"; do
      # shellcheck disable=SC2086
      cell=$(run ltl2tgba $opt --stats='%s states, %e edges' -F "$tmp/f.ltl")
      if [ -s "$tmp/out" ]; then cell+=" ($(cat "$tmp/out"))"; fi
      row+=" $cell |"
    done
  fi
  echo "$row"
done
