#!/usr/bin/env bash
# Phase-chain benchmark (not part of CI; docs/benchmarks.md, "Phase chains"): the family
# of bench/chain_spec.py for n phases, timed as whole commands in one run:
#   * ltlc compile of the generated spec (automaton, game, Δ, the five artifacts);
#   * ltlc simulate (not timed) and the phases its trace walks through, read from the
#     trace's c_i columns: "in order" when every sample has exactly one c_i, i never
#     decreases nor skips a phase, and the last sample is in phase n - 1;
#   * ltlc check --spec of that trace;
#   * ltlc translate of the formula (the automaton compile uses), with --ins/--outs;
#   * Spot's ltl2tgba (default) and ltl2tgba -D on the same formula, when on PATH.
# Each cell: CPU time (user + system) and peak memory (/usr/bin/time), states/edges.
# Every command runs under a CPU-time limit (ulimit -t, default 60 s) rather than a
# wall-clock timeout, so that a loaded machine slows the benchmark down without changing
# which commands finish; --mem adds an address-space limit (ulimit -v, MiB).  Prints a
# Markdown table.
#
#   bench/chain.sh [--ltlc PATH] [--cpu SECONDS] [--mem MIB] [--variant "--op U"] [N...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ltlc="$root/build/release/cli/ltlc"
cpu=60
mem=""
variant=""
ns=()
while [ $# -gt 0 ]; do
  case "$1" in
    --ltlc) ltlc="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --mem) mem="$2"; shift 2 ;;
    --variant) variant="$2"; shift 2 ;;
    *) ns+=("$1"); shift ;;
  esac
done
[ ${#ns[@]} -gt 0 ] || ns=(4 8 16 32 64 96 128)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
have_spot=0
command -v ltl2tgba >/dev/null 2>&1 && have_spot=1

# limited CMD...: runs CMD under the limits, output in $tmp/out and $tmp/err, its
# /usr/bin/time record in $tmp/time; returns CMD's exit status.
limited() {
  (
    ulimit -t "$cpu"
    [ -z "$mem" ] || ulimit -v "$((mem * 1024))"
    exec /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$@"
  ) > "$tmp/out" 2> "$tmp/err"
}

# run CMD...: "CPU s, peak MiB", "over N s CPU" (killed by the limit), "out of memory"
# or "error `code`" (the diagnostic code of a failed ltlc command).
run() {
  local rc=0
  limited "$@" || rc=$?
  if grep -q 'terminated by signal' "$tmp/time"; then
    if grep -q 'signal \(24\|9\)' "$tmp/time" && [ "$(tail -1 "$tmp/time" | awk '{ printf "%d", $1 + $2 }')" -ge "$((cpu - 1))" ]; then
      printf 'over %s s CPU' "$cpu"
    elif grep -qi 'memory\|bad_alloc' "$tmp/err"; then
      printf 'out of memory'
    else
      printf 'killed (%s)' "$(grep -o 'signal [0-9]*' "$tmp/time")"
    fi
    : > "$tmp/out"
    return
  fi
  read -r u sy m < <(tail -1 "$tmp/time")
  local cell
  cell="$(awk -v a="$u" -v b="$sy" 'BEGIN { printf "%.2f", a + b }') s, $((m / 1024)) MiB"
  if [ "$rc" -ne 0 ]; then
    local code
    code=$(grep -oE '\[[a-z0-9-]+\]$' "$tmp/err" | head -1 | tr -d '[]')
    cell="error \`${code:-exit $rc}\` ($cell)"
  fi
  printf '%s' "$cell"
}

# phases TRACE N: "in order" or what went wrong (see the header).
phases() {
  awk -F, -v n="$2" '
    NR == 1 { for (k = 1; k <= NF; ++k) if ($k ~ /^c[0-9]+$/) col[substr($k, 2) + 0] = k; next }
    {
      active = -1; count = 0
      for (i = 0; i < n; ++i) if ($(col[i]) == "1") { active = i; ++count }
      if (count != 1) { printf "sample %d: %d controllers", NR - 2, count; bad = 1; exit }
      if (active != phase && active != phase + 1) {
        printf "sample %d: phase %d -> %d", NR - 2, phase, active; bad = 1; exit
      }
      phase = active
    }
    END {
      if (bad) exit
      if (phase == n - 1) printf "in order (%d phases)", n; else printf "stopped in phase %d", phase
    }' "$1"
}

header="| n | ltlc compile | automaton | simulate: phases | ltlc check --spec | ltlc translate |"
sep="|---|---|---|---|---|---|"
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
  rm -rf "$tmp/out_dir" "$tmp/sim_dir"
  row+=" $(run "$ltlc" compile "$tmp/s.ltlc" -o "$tmp/out_dir") |"
  automaton=$(sed -nE 's/^spec [^:]*: automaton ([0-9]+) states, ([0-9]+) edges.*/\1 states, \2 edges/p' "$tmp/out")
  if [ -n "$automaton" ]; then
    row+=" $automaton |"
    if limited "$ltlc" simulate -q "$tmp/s.ltlc" -o "$tmp/sim_dir"; then
      row+=" $(phases "$tmp/sim_dir/trace.csv" "$n") |"
      row+=" $(run "$ltlc" check --spec "$tmp/s.ltlc" "$tmp/sim_dir/trace.csv")"
      row+="$(grep -q ' 0 presumably violated, 0 violated, 0 inconclusive, 0 errors' "$tmp/out" && echo ', pass' || echo ', FAIL') |"
    else
      row+=" simulate failed | — |"
    fi
  else
    row+=" — | — | — |"
  fi
  row+=" $(run "$ltlc" translate -F "$tmp/f.ltl" --stats --ins "$ins" --outs "$outs" --nondeterministic)"
  stats=$(sed -nE 's/^ *states: ([0-9]+), edges: ([0-9]+).*/\1 states, \2 edges/p' "$tmp/out" | head -1)
  [ -z "$stats" ] || row+=" ($stats)"
  row+=" |"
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
