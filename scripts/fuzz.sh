#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan+UBSan) and runs one or all of
# them for a given time, with seed corpora from specs/, tests/ and the formula
# files (*.ltl) under bench/ and tests/. Crashes are saved in tests/fuzz/crashes/<harness>/ and must
# be turned into regression tests.
#   scripts/fuzz.sh [HARNESS|all] [SECONDS]      e.g. scripts/fuzz.sh fuzz_formula 900
set -euo pipefail
cd "$(dirname "$0")/.."
harness=${1:-all}
seconds=${2:-60}
./scripts/install-deps.sh
if ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "ok installed"; then
  apt-get install -y -qq libclang-rt-14-dev >/dev/null
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
build=build/fuzz/tests/fuzz
corpus_root=build/fuzz/corpus
mkdir -p "$corpus_root"
seed_corpus() {
  local name=$1 dir=$corpus_root/$1
  mkdir -p "$dir"
  case $name in
    fuzz_formula)
      local i=0
      while IFS= read -r f; do
        while IFS= read -r line; do
          i=$((i + 1)); printf '%s' "$line" > "$dir/formula_$i"
        done < "$f"
      done < <(find bench tests -name '*.ltl' | LC_ALL=C sort) ;;
    fuzz_spec) cp specs/*.ltlc "$dir/" 2>/dev/null || true ;;
    fuzz_hoa) find tests -name '*.hoa' -exec cp {} "$dir/" \; 2>/dev/null || true ;;
    fuzz_trace) find tests -name '*.csv' -o -name '*.jsonl' | xargs -r cp -t "$dir/" 2>/dev/null || true ;;
  esac
  if [ -d tests/fuzz/corpus/$name ]; then cp tests/fuzz/corpus/$name/* "$dir/" 2>/dev/null || true; fi
}
run_one() {
  local name=$1
  seed_corpus "$name"
  mkdir -p tests/fuzz/crashes/$name
  echo "== $name for ${seconds}s"
  "$build/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix=tests/fuzz/crashes/$name/ -print_final_stats=1 "$corpus_root/$name" 2>&1 |
      grep -E "^(stat::|#[0-9]+ +DONE|==|SUMMARY|artifact)" || true
}
if [ "$harness" = all ]; then
  for exe in "$build"/fuzz_*; do run_one "$(basename "$exe")"; done
else
  run_one "$harness"
fi
