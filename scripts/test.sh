#!/usr/bin/env bash
# Set up, build and run the default test suite (everything but the long validation runs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j2 -LE validation
