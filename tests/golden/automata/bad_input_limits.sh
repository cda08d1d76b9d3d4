#!/usr/bin/env bash
# Bad input for `ltlc translate` (docs/automata.md, "Work budget"): each case is run
# under a CPU-time and address-space limit (ulimit -t 20, -v 200 MiB) and must end with
# a located diagnostic and exit 2, never a crash, a hang or an automaton.  Prints
# the first line of each diagnostic (cut: the formulas are long) and the exit status.
# A sanitizer build reserves terabytes of address space for its shadow memory, so there
# the address-space limit cannot apply and the time limit is that of a slower binary.
set -u
limits=(-t 20 -v 204800)
if ldd "$(command -v ltlc)" 2>/dev/null | grep -q 'libasan'; then
  limits=(-t 120)
fi
run() {
  local name="$1" formula="$2"
  shift 2
  echo "== $name (${#formula} characters)"
  local err rc
  err=$(mktemp)
  (
    ulimit "${limits[@]}"
    exec ltlc translate -F - "$@" <<<"$formula" >/dev/null 2>"$err"
  )
  rc=$?
  head -n1 "$err" | cut -c1-100
  echo "code $(head -n1 "$err" | grep -o '\[[a-z-]*\]$')"
  rm -f "$err"
  echo "exit $rc"
}
# Nesting depth 10^4: parentheses, unary operators, binary operators to the right.
run "depth 10^4 parentheses" "$(printf '%.0s(' {1..10000})a$(printf '%.0s)' {1..10000})"
run "depth 10^4 X" "$(printf '%.0sX' {1..10000})a"
run "depth 10^4 !" "$(printf '%.0s!' {1..10000})a"
run "depth 10^4 U" "$(for i in {1..10000}; do printf 'a%d U (' $((i % 7)); done)b$(printf '%.0s)' {1..10000})"
# 200 distinct propositions, each an eventuality: 2^200 letter classes.
run "200 eventualities" "$(for i in {0..198}; do printf 'F p%d & ' $i; done)F p199"
# 200 invariants: a symbolic expansion of 2^200 BDD nodes.
run "200 invariants" "$(for i in {0..198}; do printf 'G p%d | ' $i; done)G p199"
# 13 eventualities: 2^13 states but 3^13 edges.
run "13 eventualities" "$(for i in {0..11}; do printf 'F p%d & ' $i; done)F p12"
# 10^5 characters over 200 propositions.
run "10^5 characters" "$(for i in {0..5999}; do printf '(p%d U p%d) & ' $((i % 200)) $(((i * 7 + 3) % 200)); done)p0"
# Bounded operators out of range.
run "X[1000000000]a" "X[1000000000]a"
run "G[0..1000000000]a" "G[0..1000000000]a"
run "F[5..2]a" "F[5..2]a"
# A smaller budget stops a formula the default translates.
run "--max-edges 10" "F p0 & F p1 & F p2" --max-edges 10
