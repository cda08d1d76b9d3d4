#!/usr/bin/env bash
# `ltlc simulate` of the paper's example against the independent NumPy reference of the
# same closed loop (tests/reference/closed_loop.py), both as whole processes, in one run
# (docs/benchmarks.md, "The Python reference").  CPU time (user + system), the median of
# REPEATS runs for ltlc and one run of the reference (it takes minutes).
#
#   bench/reference.sh [-r REPEATS] [-t TOL] LTLC
#
# TOL is the reference's absolute error per step (default 1e-7, about ltlc's default
# accuracy: rtol 1e-6 on coordinates of order 1).
set -euo pipefail
repeats=5
tol=1e-7
while getopts "r:t:" opt; do
  case $opt in
    r) repeats=$OPTARG ;;
    t) tol=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: $0 [-r REPEATS] [-t TOL] LTLC" >&2; exit 2; }
ltlc=$(realpath "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
spec=$here/specs/loizou2004.ltlc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python=${PYTHON:-/usr/bin/python3}

"$ltlc" spec "$spec" --json > "$tmp/spec.json"
"$ltlc" compile "$spec" -o "$tmp/c" > /dev/null

cpu() { awk '{print $1 + $2}' "$tmp/time"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

times=()
for _ in $(seq "$repeats"); do
  /usr/bin/time -f "%U %S" -o "$tmp/time" "$ltlc" simulate -q "$spec" -o "$tmp/s" > /dev/null
  times+=("$(cpu)")
done
ltlc_cpu=$(printf '%s\n' "${times[@]}" | median)
/usr/bin/time -f "%U %S" -o "$tmp/time" "$python" "$here/tests/reference/closed_loop.py" \
  "$tmp/spec.json" "$tmp/c/delta.json" --tol "$tol" > "$tmp/ref.txt"
ref_cpu=$(cpu)
echo "ltlc simulate: time_to_converge $("$python" -c 'import json, sys; print(json.load(open(sys.argv[1]))["time_to_converge"])' "$tmp/s/summary.json") s"
echo "reference:     $(cat "$tmp/ref.txt")"
awk -v a="$ltlc_cpu" -v b="$ref_cpu" -v r="$repeats" -v t="$tol" 'BEGIN {
  printf "ltlc simulate (median of %d) %.3f s CPU, reference (tol %s) %.1f s CPU, ratio %.0fx\n", r, a, t, b, b / a }'
