#!/usr/bin/env bash
# Whole-command timings of the closed loop (docs/benchmarks.md, "Sweep and simulate"):
# `ltlc simulate` of the paper's example as a whole process, and `ltlc sweep` runs per
# second per core (-j1) and on all cores, for one or more ltlc binaries measured in the
# same run, so that ratios compare like with like on a shared machine.
#
#   bench/sweep.sh [-n SAMPLES] [-r REPEATS] LTLC [LTLC...]
#
# Prints one CSV row per binary and measurement: binary, what, the median of REPEATS
# wall-clock seconds, the median CPU (user + system) seconds, and runs per wall-clock
# and per CPU second (the latter is the per-core rate on a shared machine).
set -euo pipefail
samples=40
repeats=5
while getopts "n:r:" opt; do
  case $opt in
    n) samples=$OPTARG ;;
    r) repeats=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-n SAMPLES] [-r REPEATS] LTLC [LTLC...]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
spec=$root/specs/loizou2004.ltlc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# median of the numbers on stdin
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# time_cmd OUT -- CMD...: appends "wall cpu" of one run of CMD to OUT
time_cmd() {
  local out=$1
  shift 2
  /usr/bin/env TIMEFORMAT='%R %U %S' bash -c 'time "$@" > /dev/null 2>&1' _ "$@" 2>> "$out.raw" || true
  tail -n 1 "$out.raw" | awk '{print $1, $2 + $3}' >> "$out"
}

echo "binary,what,wall_s,cpu_s,runs_per_wall_s,runs_per_cpu_s"
for bin in "$@"; do
  for what in simulate sweep-j1 sweep-jall; do
    f=$tmp/$what
    rm -f "$f" "$f.raw"
    for _ in $(seq "$repeats"); do
      case $what in
        simulate) time_cmd "$f" -- "$bin" simulate "$spec" -o "$tmp/out" -q ;;
        sweep-j1) time_cmd "$f" -- "$bin" sweep "$spec" -o "$tmp/sw" -q --samples "$samples" \
                    --seed 1 --min-separation 0.2 -j 1 ;;
        sweep-jall) time_cmd "$f" -- "$bin" sweep "$spec" -o "$tmp/sw" -q --samples "$samples" \
                      --seed 1 --min-separation 0.2 ;;
      esac
    done
    wall=$(cut -d' ' -f1 "$f" | median)
    cpu=$(cut -d' ' -f2 "$f" | median)
    runs=1
    [ "$what" = simulate ] || runs=$samples
    rate=$(awk -v n="$runs" -v w="$wall" 'BEGIN {printf "%.1f", n / w}')
    crate=$(awk -v n="$runs" -v c="$cpu" 'BEGIN {printf "%.1f", n / c}')
    echo "$bin,$what,$wall,$cpu,$rate,$crate"
  done
done
