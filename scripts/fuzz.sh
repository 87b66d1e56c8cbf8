#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang (ASan + UBSan) in build-fuzz/ and runs each
# for SECONDS (default 30) from its seed corpus in fuzz/corpus/<harness>/. Prints executions and
# crashes per harness; exits 1 if any harness crashed (the input is kept in build-fuzz/results/).
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
source "$(dirname "$0")/lib.sh"

seconds=${1:-30}
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]  (seconds per harness, a positive integer)" >&2
  exit 2
fi
naoxcs_ensure_packages
build="$NAOXCS_ROOT/build-fuzz"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
naoxcs_log "configuring $build (clang, NAOXCS_FUZZ=ON)"
CC=clang CXX=clang++ cmake -S "$NAOXCS_ROOT" -B "$build" -DNAOXCS_FUZZ=ON -DNAOXCS_BUILD_TESTS=OFF \
  -DNAOXCS_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >/dev/null
naoxcs_log "building the harnesses"
cmake --build "$build" -j"$(nproc)" --target fuzz

results="$build/results"
rm -rf "$results"
mkdir -p "$results"
status=0
for source in "$NAOXCS_ROOT"/fuzz/*_fuzz.cpp; do
  name=$(basename "$source" _fuzz.cpp)
  # The tree's seeds are only read; what the fuzzer adds goes to the build directory.
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  max_len=4096
  [ "$name" = population_loader ] && max_len=16384  # a saved population is about 9 KB
  log="$results/$name.log"
  naoxcs_log "fuzzing $name for $seconds s"
  rc=0
  "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$results/$name-" \
    "$corpus" "$NAOXCS_ROOT/fuzz/corpus/$name" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  crashes=$(find "$results" -maxdepth 1 -name "$name-*" -type f | wc -l)
  printf 'fuzz: %-18s %10s executions in %s s, %s crashes\n' "$name" "${runs:-?}" "$seconds" \
    "$crashes"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    status=1
    echo "fuzz: $name failed (exit $rc); the end of $log:" >&2
    tail -n 30 "$log" >&2
  fi
done
exit $status
