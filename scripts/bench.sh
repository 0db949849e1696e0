#!/usr/bin/env bash
# The engine benchmark at 1,000 (one and two threads), 10,000 and 100,000 particles.
# The prepared 1000-polygon tile is kept in build/bench/tile_1000.h5 after the first run.
#   scripts/bench.sh [STEPS_1000] [STEPS_10000] [STEPS_100000]
# Each case splits its steps into timed segments and prints the best and median segment; the
# 2-thread cases then alternate 1- and 2-thread segments and print the median speed-up (both
# halves of a pair see the same machine: a shared VM's speed drifts over seconds).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench/polydem_bench ] || scripts/setup.sh
bench=build/bench/polydem_bench
tile=build/bench/tile_1000.h5
s1=${1:-20000}; s10=${2:-5000}; s100=${3:-2000}
echo "== 1000 particles, 1 thread"
OMP_NUM_THREADS=1 $bench --particles 1000 --steps "$s1" --repeat 8 --tile $tile
echo "== 1000 particles, 2 threads, and the speed-up against 1 thread"
OMP_NUM_THREADS=2 $bench --particles 1000 --steps "$s1" --repeat 8 --scaling 12 --tile $tile
echo "== 10000 particles, 1 thread"
OMP_NUM_THREADS=1 $bench --particles 10000 --steps "$s10" --repeat 5 --tile $tile
echo "== 10000 particles, 2 threads, and the speed-up against 1 thread"
OMP_NUM_THREADS=2 $bench --particles 10000 --steps "$s10" --repeat 5 --scaling 4 --tile $tile
echo "== 100000 particles, 1 thread"
OMP_NUM_THREADS=1 $bench --particles 100000 --steps "$s100" --repeat 2 --tile $tile
