#!/usr/bin/env bash
# Set up, build and run the quickstart deck in examples/quickstart/ (output under out/ there).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd examples/quickstart
../../build/polydem -in in.quickstart
