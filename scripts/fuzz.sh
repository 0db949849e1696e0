#!/usr/bin/env bash
# Fuzzes polydem with libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, SECONDS per mode
# (default 30):
#   scripts/fuzz.sh [deck|run|all] [SECONDS]      (default all; `scripts/fuzz.sh 20` is all, 20 s)
# Modes: deck (tests/fuzz/fuzz_deck.cpp) runs the deck language alone; run (fuzz_run.cpp) runs
# decks with every command on tiny samples, a few thousand steps at most, so that the geometry,
# the value checks, the motion guards and the restarts are fuzzed as well.
# Builds build-fuzz/ with clang (-DPOLYDEM_FUZZ=ON). Inputs that find new code go to
# build-fuzz/fuzz-corpus-MODE/ (the seed corpora tests/fuzz/corpus*/ are only read); a failing
# input is saved as build-fuzz/fuzz-artifacts/MODE-crash-* (or leak-, timeout-, oom-) and the
# script exits non-zero. Reproduce one with: build-fuzz/polydem_fuzz_MODE build-fuzz/fuzz-artifacts/...
# Environment: POLYDEM_FUZZ_BUILD_DIR (default build-fuzz), POLYDEM_FUZZ_JOBS (ninja -j, default 2).
set -euo pipefail

modes="all"
if [[ $# -gt 0 && ! "$1" =~ ^[0-9]+$ ]]; then
  modes="$1"
  shift
fi
seconds="${1:-30}"
case "$modes" in
  all) modes="deck run" ;;
  deck | run) ;;
  *) echo "usage: scripts/fuzz.sh [deck|run|all] [SECONDS]" >&2; exit 2 ;;
esac
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYDEM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${POLYDEM_FUZZ_JOBS:-2}"

cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOLYDEM_FUZZ=ON -DPOLYDEM_BENCH=OFF >/dev/null
targets=""
for mode in $modes; do targets="$targets polydem_fuzz_$mode"; done
# shellcheck disable=SC2086
ninja -C "$build" -j "$jobs" $targets

mkdir -p "$build/fuzz-artifacts"
for mode in $modes; do
  seeds="$root/tests/fuzz/corpus"
  dict="$root/tests/fuzz/deck.dict"
  if [[ $mode == run ]]; then
    seeds="$root/tests/fuzz/corpus_run"
    dict="$root/tests/fuzz/run.dict"
  fi
  mkdir -p "$build/fuzz-corpus-$mode"
  echo "fuzzing mode $mode for $seconds s"
  # -timeout: one input taking more than 10 s is a hang; -rss_limit_mb: more memory is a bug.
  "$build/polydem_fuzz_$mode" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="$dict" -artifact_prefix="$build/fuzz-artifacts/$mode-" \
    "$build/fuzz-corpus-$mode" "$seeds"
done
