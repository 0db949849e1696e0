#!/usr/bin/env bash
# The default test suite (ctest -LE validation) built with AddressSanitizer and
# UndefinedBehaviorSanitizer: the first report of a memory error, a leak or undefined behaviour
# (a NaN converted to an integer included) fails the test that made it.
#   scripts/sanitize.sh
# Builds in build-fuzz/ (clang, RelWithDebInfo, -DPOLYDEM_FUZZ=ON, which implies
# -DPOLYDEM_SANITIZE=ON), the build the fuzzers use, so that one sanitized build serves both.
# For a sanitized build without the fuzzers (gcc or clang): cmake -DPOLYDEM_SANITIZE=ON.
# Environment: POLYDEM_FUZZ_BUILD_DIR (default build-fuzz), POLYDEM_FUZZ_JOBS (ninja -j and
# ctest -j, default 2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYDEM_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${POLYDEM_FUZZ_JOBS:-2}"

cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOLYDEM_FUZZ=ON -DPOLYDEM_BENCH=OFF >/dev/null
ninja -C "$build" -j "$jobs"
# halt_on_error: the first report fails the test.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# The sweep decks run polydem under mpirun: OpenMPI keeps allocations of its own (and of the
# components it loads and unloads) at MPI_Finalize, which LeakSanitizer reports as leaks that
# are not polydem's. Those tests run with the leak check off; memory errors and undefined
# behaviour are still fatal in them.
mpi_tests='^SweepDeck\.(TwoPartitions|AnErrorStops|PartitionsWithout)'
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE "validation|fuzz-short" -E "$mpi_tests"
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE "validation|fuzz-short" -R "$mpi_tests"

