#!/bin/sh
# Throughput and memory of `ltlc check` on generated traces (docs/benchmarks.md,
# section "check").  Not part of CI.
#
#   bench/check.sh [ROWS...]        default: 1000000 10000000
#   LTLC=path/to/ltlc               default: build/release/cli/ltlc
#   BENCH_DIR=dir                   where the traces go (default: a temp dir, removed)
#
# Two traces per size, both with the paper's example (eq. 8) as the formula,
# the monitor kept undecided to the end (the run stays in the W part, then
# G pf2): predicate-only CSV (t + 5 predicates), and CSV with 4 robots
# (8 coordinates) checked for collisions between samples (--radius 0.05).
# Reports wall time, steps/s, MB/s and the maximum resident set size
# (/usr/bin/time -v), so a flat RSS across sizes shows constant memory.
set -eu
LTLC=${LTLC:-build/release/cli/ltlc}
SIZES=${*:-1000000 10000000}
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

measure() {  # label file rows args...
  label=$1 file=$2 rows=$3
  shift 3
  bytes=$(wc -c < "$file")
  /usr/bin/time -v "$LTLC" check "$file" -f "$FORMULA" "$@" > "$DIR/out.txt" 2> "$DIR/time.txt" || true
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s }' "$DIR/time.txt")
  user=$(awk -F': ' '/User time/ { print $2 }' "$DIR/time.txt")
  rss=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$DIR/time.txt")
  verdict=$(awk '$1 == "ltl" { print $2 }' "$DIR/out.txt")
  awk -v l="$label" -v r="$rows" -v b="$bytes" -v w="$wall" -v u="$user" -v m="$rss" -v v="$verdict" 'BEGIN {
    printf "| %s | %d | %.0f | %.2f | %.2f | %.1f M | %.0f | %.1f | %s |\n", l, r, b / 1e6, w, u, r / w / 1e6, b / w / 1e6, m / 1024, v
  }'
}

echo "| trace | rows | MB | wall s | user s | steps/s | MB/s | max RSS MiB | ltl verdict |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in $SIZES; do
  gen_predicates "$n" "$DIR/pred_$n.csv"
  measure "predicates only" "$DIR/pred_$n.csv" "$n"
  rm -f "$DIR/pred_$n.csv"
  gen_coordinates "$n" "$DIR/coord_$n.csv"
  measure "8 coordinates + no_collision" "$DIR/coord_$n.csv" "$n" --radius 0.05
  rm -f "$DIR/coord_$n.csv"
done
