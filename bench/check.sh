#!/bin/sh
# Throughput and memory of `ltlc check` on generated traces (docs/benchmarks.md,
# section "Check").  Not part of CI.
#
#   bench/check.sh [ROWS...]        default: 1000000 10000000
#   LTLC=path/to/ltlc               default: build/release/cli/ltlc
#   BENCH_DIR=dir                   where the traces go (default: a temp dir, removed)
#   REPEAT=n                        runs per measurement, the fastest is kept (default 3)
#
# Two traces per size, both with the paper's example (eq. 8) as the formula,
# the monitor kept undecided to the end (the run stays in the W part, then
# G pf2): predicate-only CSV (t + 5 predicates), and CSV with 4 robots
# (8 coordinates) checked for collisions between samples (--radius 0.05).
# Each whole process is timed (/usr/bin/time: wall, user and system CPU,
# maximum resident set size, so a flat RSS across sizes shows constant
# memory).  The baseline, measured in the same run on the same file, is
# `wc -l`: reading the file and finding its lines, the floor of any
# line-based reader; the last column is ltlc's CPU time over wc's.
set -eu
LTLC=${LTLC:-build/release/cli/ltlc}
SIZES=${*:-1000000 10000000}
REPEAT=${REPEAT:-3}
if [ -z "${BENCH_DIR:-}" ]; then
  DIR=$(mktemp -d)
  trap 'rm -rf "$DIR"' EXIT
else
  DIR=$BENCH_DIR
  mkdir -p "$DIR"
fi
FORMULA='G g & ((pf1 & pst4) W (pd14 & X G pf2))'

gen_predicates() {  # rows file
  awk -v n="$1" 'BEGIN {
    print "t,g,pf1,pst4,pd14,pf2"
    h = int(n / 2)
    for (k = 0; k < n; k++) {
      if (k < h) printf "%d,1,1,1,0,0\n", k
      else if (k == h) printf "%d,1,0,0,1,0\n", k
      else printf "%d,1,0,0,%d,1\n", k, (k % 7 == 0)
    }
  }' > "$2"
}

gen_coordinates() {  # rows file: 4 robots on concentric circles, never touching
  awk -v n="$1" 'BEGIN {
    print "t,x_r1,y_r1,x_r2,y_r2,x_r3,y_r3,x_r4,y_r4,state,g,pf1,pst4,pd14,pf2,phi,beta,u_norm"
    h = int(n / 2)
    for (k = 0; k < n; k++) {
      a = k * 1e-4
      if (k < h) p = "0,1,1,1,0,0"; else if (k == h) p = "0,1,0,0,1,0"; else p = "1,1,0,0,1,1"
      printf "%.4f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%s,0.5,0,1\n", k * 1e-3,
        0.2 * cos(a), 0.2 * sin(a), 0.4 * cos(-a), 0.4 * sin(-a),
        0.6 * cos(a + 1), 0.6 * sin(a + 1), 0.8 * cos(2 - a), 0.8 * sin(2 - a), p
    }
  }' > "$2"
}

# Runs "$@" REPEAT times; prints "wall user sys rss" of the run with the least CPU.
timed() {
  best=""
  i=0
  while [ "$i" -lt "$REPEAT" ]; do
    /usr/bin/time -f "%e %U %S %M" -o "$DIR/time.txt" "$@" > "$DIR/out.txt" 2>/dev/null || true
    line=$(cat "$DIR/time.txt")
    if [ -z "$best" ] || [ "$(echo "$line $best" | awk '{ print ($2 + $3 < $6 + $7) }')" = 1 ]; then
      best=$line
      cp "$DIR/out.txt" "$DIR/best.txt"
    fi
    i=$((i + 1))
  done
  echo "$best"
}

measure() {  # label file rows args...
  label=$1 file=$2 rows=$3
  shift 3
  bytes=$(wc -c < "$file")
  base=$(timed wc -l "$file")
  run=$(timed "$LTLC" check "$file" -f "$FORMULA" "$@")
  verdict=$(awk '$1 == "ltl" { print $2 }' "$DIR/best.txt")
  echo "$run $base" | awk -v l="$label" -v r="$rows" -v b="$bytes" -v v="$verdict" '{
    cpu = $2 + $3; base = $6 + $7
    printf "| %s | %d | %.0f | %.2f | %.2f | %.2f | %.1f M | %.1f M | %.1f | %.2f | %.1fx | %s |\n",
      l, r, b / 1e6, $1, $2, $3, r / $1 / 1e6, r / cpu / 1e6, $4 / 1024, base, cpu / (base > 0 ? base : 0.01), v
  }'
}

echo "| trace | rows | MB | wall s | user s | sys s | steps/s (wall) | steps/s (CPU) | max RSS MiB | wc -l CPU s | CPU / wc -l | ltl verdict |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in $SIZES; do
  gen_predicates "$n" "$DIR/pred_$n.csv"
  measure "predicates only" "$DIR/pred_$n.csv" "$n"
  rm -f "$DIR/pred_$n.csv"
  gen_coordinates "$n" "$DIR/coord_$n.csv"
  measure "8 coordinates + no_collision" "$DIR/coord_$n.csv" "$n" --radius 0.05
  rm -f "$DIR/coord_$n.csv"
done
