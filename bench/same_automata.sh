#!/usr/bin/env bash
# Checks that two ltlc builds translate every benchmark formula to the same
# automaton (not part of CI; for changes meant to make the translation faster
# without changing its result).  For each bench/formulas/*.ltl, both builds run
# `translate --stats --json -F FILE` and `translate -F FILE` (HOA); the
# statistics without their times and the HOA text must be equal formula by
# formula.  A file whose batch run fails (a formula over a budget makes the
# whole batch exit 2 with no output) is translated one process per formula
# instead, and a formula's error message is then its result.
#
#   bench/same_automata.sh BASE_LTLC NEW_LTLC [FILE.ltl ...]
#
# Exit status 0 if every formula got the same automaton, 1 otherwise.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 BASE_LTLC NEW_LTLC [FILE.ltl ...]" >&2
  exit 2
fi
base="$1"
new="$2"
shift 2
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -gt 0 ]; then files=("$@"); else files=("$root"/bench/formulas/*.ltl); fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
timeout_s="${LTLC_SAME_TIMEOUT:-300}"

# run LTLC FILE OUT: the per-formula statistics (times removed) and HOA of FILE.
run() {
  local ltlc="$1" file="$2" out="$3"
  if timeout "$timeout_s" "$ltlc" translate --stats --json -F "$file" >"$out.json" 2>/dev/null &&
    timeout "$timeout_s" "$ltlc" translate -F "$file" >"$out.hoa" 2>/dev/null; then
    jq -c '.[] | del(.time_ms)' "$out.json" >"$out.stats"
  else
    : >"$out.stats"
    : >"$out.hoa"
    grep -v '^[[:space:]]*\(#\|$\)' "$file" | while IFS= read -r f; do
      if timeout "$timeout_s" "$ltlc" translate --stats --json -f "$f" >"$out.one" 2>"$out.err"; then
        jq -c '.[] | del(.time_ms)' "$out.one" >>"$out.stats"
        timeout "$timeout_s" "$ltlc" translate -f "$f" >>"$out.hoa" 2>/dev/null || true
      else
        echo "error: $(head -c 200 "$out.err" | tr '\n' ' ')" >>"$out.stats"
      fi
    done
  fi
}

status=0
total=0
for file in "${files[@]}"; do
  name="$(basename "$file" .ltl)"
  run "$base" "$file" "$tmp/base"
  run "$new" "$file" "$tmp/new"
  n="$(wc -l <"$tmp/base.stats")"
  total=$((total + n))
  if cmp -s "$tmp/base.stats" "$tmp/new.stats" && cmp -s "$tmp/base.hoa" "$tmp/new.hoa"; then
    echo "$name: $n formulas, same automata"
  else
    status=1
    echo "$name: DIFFERENT"
    diff "$tmp/base.stats" "$tmp/new.stats" | head -20 || true
    diff "$tmp/base.hoa" "$tmp/new.hoa" | head -20 || true
  fi
done
echo "$total formulas in all"
exit "$status"
