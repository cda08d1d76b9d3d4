#!/bin/sh
# BuDDy's node table starts small and grows (automata/automaton.cpp,
# ensure_bdd_initialized).  From a 131-node table nearly every operation
# runs garbage collections and table resizes, which is where a BDD kept
# without a reference, or a memo keyed by a dead node's number, would show:
# the automata (and diagnostics) of a formula corpus translated in one
# process must be byte-identical to those from the default table.  The
# corpus includes a formula that exceeds the edge budget in the middle of
# BDD work (an exception out of a translation), followed by more formulas.
# And from a table already larger than the simulations' node budgets (as
# after a long batch): a node cap at or below the table's size is an error in
# BuDDy, which once made every backward simulation give up there.
#   small_bdd_table.sh LTLC SOURCE_DIR WORK_DIR
set -eu
ltlc="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
corpus="$work/corpus.ltl"
cat "$src/bench/formulas/paper.ltl" "$src/bench/formulas/dac.ltl" "$src/bench/formulas/eh.ltl" \
  "$src/bench/formulas/sb.ltl" > "$corpus"
head -n 30 "$src/bench/formulas/random.ltl" >> "$corpus"
head -n 3 "$src/bench/formulas/fam_and-f.ltl" >> "$corpus"
# A translation that stops over its edge budget, between two that finish
# (`translate -F` then writes no automaton, only the diagnostic, exit 2).
budget="$work/budget.ltl"
{ echo 'G(a -> F b)'; echo 'F p0 & F p1 & F p2 & F p3 & F p4 & F p5 & F p6 & F p7 & F p8'; \
  echo 'GF a & GF b'; } > "$budget"
run() {  # run NAME EXPECTED-STATUS ARGS...: stdout and stderr into NAME.hoa, NAME.err
  name="$1"; expected="$2"; shift 2
  rc=0
  "$@" > "$work/$name.hoa" 2> "$work/$name.err" || rc=$?
  [ "$rc" -eq "$expected" ] || { echo "$name: exit status $rc, not $expected"; cat "$work/$name.err"; exit 1; }
}
run default 0 "$ltlc" translate -F "$corpus"
LTLC_BDD_INITIAL_NODES=131 run small 0 "$ltlc" translate -F "$corpus"
LTLC_BDD_INITIAL_NODES=262139 run large 0 "$ltlc" translate -F "$corpus"
run budget-default 2 "$ltlc" translate --max-edges 3000 -F "$budget"
LTLC_BDD_INITIAL_NODES=131 run budget-small 2 "$ltlc" translate --max-edges 3000 -F "$budget"
n=$(grep -c '^--END--' "$work/default.hoa")
[ "$n" -ge 120 ] || { echo "only $n automata from the default table"; exit 1; }
cmp "$work/default.hoa" "$work/small.hoa" || { echo "automata differ with a 131-node table"; exit 1; }
cmp "$work/default.err" "$work/small.err" || { echo "diagnostics differ with a 131-node table"; exit 1; }
cmp "$work/default.hoa" "$work/large.hoa" || { echo "automata differ with a 262139-node table"; exit 1; }
grep -q 'too-many-states' "$work/budget-default.err" || { echo "the budget formula did not stop"; exit 1; }
cmp "$work/budget-default.err" "$work/budget-small.err" || { echo "budget diagnostics differ"; exit 1; }
echo "$n automata identical from a 131-node, a 262139-node and the default table"
