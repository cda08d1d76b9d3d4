#!/usr/bin/env bash
# Golden-test runner (docs/cli.md, "Golden tests").
#
#   run_golden.sh LTLC CASE...      run the given cases (paths relative to tests/golden or absolute)
#   run_golden.sh LTLC              run every case under tests/golden
#   LTLC_UPDATE_GOLDEN=1 run_golden.sh LTLC [CASE...]   rewrite the .expected files instead
#
# A case is any file whose first line contains `RUN: <command>` after a
# comment marker (`# RUN:`, `// RUN:` or `/* RUN: ... */`).  The command is run
# by bash from tests/golden with `%s` replaced by the case's path relative to
# tests/golden and the directory of LTLC first on PATH (so `ltlc` is the
# binary under test).  The sibling `<case>.expected` holds
#   exit <code>
#   --- stdout
#   <stdout>
#   --- stderr
#   <stderr>
# and must match byte for byte.
set -uo pipefail
if [[ $# -lt 1 ]]; then
  echo "usage: run_golden.sh LTLC [CASE...]" >&2
  exit 2
fi
ltlc=$(realpath "$1")
shift
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
cases=()
if [[ $# -eq 0 ]]; then
  while IFS= read -r f; do
    head -n1 "$f" | grep -q 'RUN:' && cases+=("$f")
  done < <(find . -type f ! -name '*.expected' ! -name '*.sh' ! -name 'CMakeLists.txt' \
             ! -name '*.md' | sed 's|^\./||' | LC_ALL=C sort)
else
  for c in "$@"; do
    case "$c" in
      *.expected) continue ;;  # so that `spec/*` can be passed
      /*) cases+=("$(realpath --relative-to="$here" "$c")") ;;
      *) cases+=("$c") ;;
    esac
  done
fi
export NO_COLOR=1 LC_ALL=C.UTF-8
export PATH="$(dirname "$ltlc"):$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
for c in "${cases[@]}"; do
  line=$(head -n1 "$c")
  if [[ "$line" != *RUN:* ]]; then
    echo "FAIL $c: first line has no 'RUN:' command" >&2
    failed=$((failed + 1))
    continue
  fi
  cmd=${line#*RUN:}
  cmd=${cmd%\*/}
  cmd=${cmd//%s/$c}
  bash -c "$cmd" >"$tmp/out" 2>"$tmp/err" </dev/null
  rc=$?
  {
    echo "exit $rc"
    echo "--- stdout"
    cat "$tmp/out"
    echo "--- stderr"
    cat "$tmp/err"
  } >"$tmp/actual"
  expected="$c.expected"
  if [[ "${LTLC_UPDATE_GOLDEN:-0}" == 1 ]]; then
    if ! cmp -s "$tmp/actual" "$expected" 2>/dev/null; then
      cp "$tmp/actual" "$expected"
      echo "updated $expected"
    fi
    continue
  fi
  if [[ ! -f "$expected" ]]; then
    echo "FAIL $c: no $expected (run with LTLC_UPDATE_GOLDEN=1 to create it)" >&2
    failed=$((failed + 1))
    continue
  fi
  if ! diff -u "$expected" "$tmp/actual" >"$tmp/diff"; then
    echo "FAIL $c (command: $cmd)" >&2
    cat "$tmp/diff" >&2
    failed=$((failed + 1))
  fi
done
if [[ $failed -gt 0 ]]; then
  echo "$failed of ${#cases[@]} golden case(s) failed" >&2
  exit 1
fi
exit 0
