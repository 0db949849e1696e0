#!/usr/bin/env bash
# Fuzzes the deck interpreter (tests/fuzz/fuzz_deck.cpp) with libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer for SECONDS (default 30).
#   scripts/fuzz.sh [SECONDS]
# Builds build-fuzz/ with clang (-DPOLYDEM_FUZZ=ON). Inputs that find new code go to
# build-fuzz/fuzz-corpus/ (the seed corpus tests/fuzz/corpus/ is only read); a failing input is
# saved as build-fuzz/fuzz-artifacts/crash-* (or leak-*, timeout-*, oom-*) and the script exits
# non-zero. Reproduce one with: build-fuzz/polydem_fuzz_deck build-fuzz/fuzz-artifacts/crash-...
# Environment: POLYDEM_FUZZ_BUILD_DIR (default build-fuzz), POLYDEM_FUZZ_JOBS (ninja -j, default 2).
set -euo pipefail

seconds="${1:-30}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYDEM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${POLYDEM_FUZZ_JOBS:-2}"

cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOLYDEM_FUZZ=ON -DPOLYDEM_TESTS=OFF -DPOLYDEM_BENCH=OFF >/dev/null
ninja -C "$build" -j "$jobs" polydem_fuzz_deck

mkdir -p "$build/fuzz-corpus" "$build/fuzz-artifacts"
# -timeout: one input taking more than 10 s is a hang; -rss_limit_mb: more memory is a bug.
"$build/polydem_fuzz_deck" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -dict="$root/tests/fuzz/deck.dict" -artifact_prefix="$build/fuzz-artifacts/" \
  "$build/fuzz-corpus" "$root/tests/fuzz/corpus"
