#!/usr/bin/env bash
# Phase-chain benchmark (not part of CI; docs/benchmarks.md, "Phase chains"): the family
# of bench/chain_spec.py for n phases, timed as whole commands in one run:
#   * ltlc compile of the generated spec (automaton, game, Δ, the five artifacts), for
#     n <= 64 (Δ's vectors have 64 bits: n phases need n controllers);
#   * ltlc check --spec of the simulated trace (ltlc simulate, not timed), n <= 64;
#   * ltlc translate of the formula (the automaton compile uses), with --ins/--outs;
#   * Spot's ltl2tgba (default) and ltl2tgba -D on the same formula, when on PATH.
# Each cell: wall time, CPU time, peak memory, states/edges.  Prints a Markdown table.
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
  if /usr/bin/time -f "%e %U %S %M" -o "$tmp/time" timeout "$timeout" "$@" > "$tmp/out" 2> "$tmp/err"; then
    read -r t u sy m < "$tmp/time"
    # CPU time (user + system) next to the wall time: on a shared machine the wall time
    # measures the load as much as the command.
    printf '%s s (%s s CPU), %s MiB' "$t" "$(awk -v a="$u" -v b="$sy" 'BEGIN { printf "%.2f", a + b }')" "$((m / 1024))"
  else
    printf 'over %s s' "$timeout"
    : > "$tmp/out"
  fi
}

header="| n | ltlc compile | automaton | ltlc check --spec | ltlc translate |"
sep="|---|---|---|---|---|"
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
  if [ "$n" -le 64 ]; then
    row+=" $(run "$ltlc" compile "$tmp/s.ltlc" -o "$tmp/out_dir") |"
    row+=" $(sed -nE 's/^spec [^:]*: automaton ([0-9]+) states, ([0-9]+) edges.*/\1 states, \2 edges/p' "$tmp/out") |"
    if timeout "$timeout" "$ltlc" simulate -q "$tmp/s.ltlc" -o "$tmp/sim_dir" > /dev/null 2>&1; then
      row+=" $(run "$ltlc" check --spec "$tmp/s.ltlc" "$tmp/sim_dir/trace.csv")"
      row+="$(grep -q '0 violated' "$tmp/out" && echo ' (pass)' || echo ' (FAIL)') |"
    else
      row+=" simulate failed |"
    fi
  else
    row+=" — | — | — |"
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
