#!/usr/bin/env bash
# Scaling of `ltlc sweep` on the paper's example (docs/benchmarks.md, "Sweep scaling"):
# runs per second against the number of samples N (start-up and compile amortised),
# against -j, per isolation mode, and MPI strong scaling over 1 and 2 ranks (the same
# campaign, -j 1 per rank), all in one run of this script so that the ratios compare
# like with like on a shared machine.
#
#   bench/sweep_scaling.sh [-r REPEATS] [-n SAMPLES] LTLC
#
# One CSV row per measurement: what, N, median wall seconds, median CPU seconds (user +
# system of the whole process tree), runs per wall second, runs per CPU second.
set -euo pipefail
repeats=3
samples=40
while getopts "r:n:" opt; do
  case $opt in
    r) repeats=$OPTARG ;;
    n) samples=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: $0 [-r REPEATS] [-n SAMPLES] LTLC" >&2; exit 2; }
bin=$1
root=$(cd "$(dirname "$0")/.." && pwd)
spec=$root/specs/loizou2004.ltlc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# measure WHAT N -- CMD...: REPEATS runs of CMD, one CSV row
measure() {
  local what=$1 n=$2
  shift 3
  rm -f "$tmp/t"
  for _ in $(seq "$repeats"); do
    rm -rf "$tmp/out"
    /usr/bin/env TIMEFORMAT='%R %U %S' bash -c 'time "$@" > /dev/null 2>&1' _ "$@" 2> "$tmp/raw" || true
    tail -n 1 "$tmp/raw" | awk '{print $1, $2 + $3}' >> "$tmp/t"
  done
  local wall cpu
  wall=$(cut -d' ' -f1 "$tmp/t" | median)
  cpu=$(cut -d' ' -f2 "$tmp/t" | median)
  awk -v w="$what" -v n="$n" -v a="$wall" -v c="$cpu" \
    'BEGIN {printf "%s,%d,%s,%s,%.1f,%.1f\n", w, n, a, c, n / a, n / c}'
}

sweep=("$bin" sweep "$spec" -o "$tmp/out" -q --seed 1 --min-separation 0.2)
echo "what,samples,wall_s,cpu_s,runs_per_wall_s,runs_per_cpu_s"
for n in 5 10 "$samples"; do
  measure "threads -j1" "$n" -- "${sweep[@]}" --samples "$n" -j 1 --isolation threads
done
for iso in threads processes; do
  for j in 1 2; do
    measure "$iso -j$j" "$samples" -- "${sweep[@]}" --samples "$samples" -j "$j" --isolation "$iso"
  done
done
# Only an ltlc built with MPI accepts --mpi (without mpirun: one rank).
if command -v mpirun > /dev/null &&
  "$bin" sweep "$spec" -o "$tmp/probe" -q --samples 1 --set horizon=0.1 --mpi > /dev/null 2>&1 ||
  [ $? -ne 2 ]; then
  for np in 1 2; do
    measure "mpi np$np -j1" "$samples" -- mpirun -np "$np" --allow-run-as-root --oversubscribe \
      "${sweep[@]}" --samples "$samples" -j 1 --mpi
  done
fi
