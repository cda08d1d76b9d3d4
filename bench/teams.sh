#!/usr/bin/env bash
# Closed-loop cost by team size (docs/benchmarks.md, "Teams"): `ltlc simulate` of a
# generated team of m robots (a k×k block, spacing 0.5, radius 0.1, translated by twice
# its width, the workspace radius scaled to the team), for m = 4, 8, 16, 32, 64 with the
# default form (pairwise beyond four robots) and, for m ≤ 6, both exact and pairwise
# forms (the crossover of docs/navigation.md, "The default form by team size").
#
#   bench/teams.sh [-r REPEATS] [-t HORIZON] LTLC
#
# One CSV row per case: m, form, median CPU seconds (user + system) of REPEATS runs,
# simulated seconds, CPU seconds per simulated second, the stop reason and the time to
# converge.  CPU time, not wall time, because the machine is shared.
set -euo pipefail
repeats=3
horizon=20
while getopts "r:t:" opt; do
  case $opt in
    r) repeats=$OPTARG ;;
    t) horizon=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: $0 [-r REPEATS] [-t HORIZON] LTLC" >&2; exit 2; }
ltlc=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

# team M NAVIGATION > spec: a block of ceil(sqrt(M)) columns.
team() {
  python3 - "$1" "$2" "$horizon" <<'EOF'
import math, sys
m, nav, horizon = int(sys.argv[1]), sys.argv[2], sys.argv[3]
cols = math.ceil(math.sqrt(m)); rows = math.ceil(m / cols)
width = 0.5 * (cols - 1); height = 0.5 * (rows - 1)
shift = max(2.0, 2 * width)
R = math.hypot(shift / 2 + width / 2, height / 2) + 1.0
print(f"task team{m}\nworkspace disk center (0, 0) radius {R:.3f}")
for i in range(m):
    c, r = i % cols, i // cols
    x = -shift / 2 - width / 2 + 0.5 * c; y = -height / 2 + 0.5 * r
    print(f"robot R{i+1} radius 0.1 start ({x:.3f}, {y:.3f}) goal ({x + shift:.3f}, {y:.3f})")
print("global g\n  saturation_distance 0.3")
if nav != "default": print(f"  navigation {nav}")
print(f"simulation\n  horizon {horizon}\nformula G g")
EOF
}

echo "m,form,cpu_s,simulated_s,cpu_per_simulated_s,stop,time_to_converge"
run_case() {
  local m=$1 nav=$2
  team "$m" "$nav" > "$tmp/team.ltlc"
  local times=()
  for _ in $(seq "$repeats"); do
    local t0 t1
    /usr/bin/time -f "%U %S" -o "$tmp/time" "$ltlc" simulate -q "$tmp/team.ltlc" -o "$tmp/out" \
      > /dev/null 2>&1 || true
    times+=("$(awk '{print $1 + $2}' "$tmp/time")")
  done
  local cpu sim stop ttc
  cpu=$(printf '%s\n' "${times[@]}" | median)
  sim=$(python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['final_time'])")
  stop=$(python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['stop_reason'])")
  ttc=$(python3 -c "import json;print(json.load(open('$tmp/out/summary.json'))['time_to_converge'])")
  echo "$m,$nav,$cpu,$sim,$(python3 -c "print(f'{$cpu / max($sim, 1e-9):.4g}')"),$stop,$ttc"
}
for m in 2 3 4 5 6; do
  run_case "$m" normalized
  run_case "$m" pairwise
done
for m in 4 8 16 32 64; do run_case "$m" default; done
