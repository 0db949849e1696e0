#!/usr/bin/env bash
# Set up, build and run the default test suite (everything but the long validation runs),
# then a short fuzzing run of the deck interpreter (clang, libFuzzer, ASan + UBSan).
#   long validation runs: ctest --test-dir build -L validation
#   longer fuzzing:       scripts/fuzz.sh 600
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j2 -LE validation
scripts/fuzz.sh 20
