#!/usr/bin/env bash
# The cost of the cylinder method against the drained and constant-volume shears of the same
# sample at the same time step: each shears the restart for STEPS steps at 1/s and the script
# prints, for 1 and 2 threads, the fastest loop time of REPEAT runs of each method, its
# particle-steps/s and the ratios to the drained shear, the median over the repeats of each
# method's ratio to the drained run of the same repeat, then polydem's section table of the
# fastest cylinder run (Pore = the pore network).
#   scripts/bench_cylinder.sh [RESTART] [STEPS]
#   REPEAT=3 CPU=1 scripts/bench_cylinder.sh ...   (the defaults)
# RESTART: a consolidated sample (default: the benchmark tile build/bench/tile_1000.h5, made by
# scripts/bench.sh; the study's dense sample examples/study/out/samples/dense_200e3.h5 is the
# realistic case).
# Why the repeats and the pinning: on this VM the two cores do not run at the same speed (one
# was 18-28% slower than the other for the same run on 2026-12-16, and which one changes with the
# host's load), and a run's speed drifts by 10-20% from one minute to the next. The methods run
# in turn, each on the same core (CPU, 1-thread runs; taskset), and the fastest of the repeats
# is compared, so that a ratio compares the code and not the moment.
set -euo pipefail
cd "$(dirname "$0")/.."
restart=$(realpath "${1:-build/bench/tile_1000.h5}")
steps=${2:-10000}
repeat=${REPEAT:-3}
cpu=${CPU:-1}
[ -f "$restart" ] || { echo "no restart $restart (run scripts/bench.sh first)" >&2; exit 1; }
polydem="$PWD/build/polydem"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
modes="drained constant_volume cylinder"
for mode in $modes; do
  case $mode in
    drained) drain="drained"; extra="sigma3 \${pc}" ;;
    constant_volume) drain="undrained constant_volume"; extra="" ;;
    cylinder) drain="undrained cylinder kw 2.2e9 viscosity 1.0e-3 diameter 450e-6 u0 10e3"; extra="" ;;
  esac
  cat > "$work/in.$mode" <<DECK
read_restart $restart
variable pc equal pb
variable strain equal ${steps}*dt
thermo 0
$drain
shear axial rate 1.0 strain \${strain} $extra
DECK
done
for threads in 1 2; do
  pin=()
  [ "$threads" -eq 1 ] && command -v taskset >/dev/null && pin=(taskset -c "$cpu")
  for r in $(seq "$repeat"); do
    for mode in $modes; do
      (cd "$work" && OMP_NUM_THREADS=$threads "${pin[@]}" "$polydem" -in "in.$mode" -log none \
        > "out.$mode.$threads.$r")
    done
  done
  echo "== $threads thread(s), $steps steps, fastest of $repeat runs${pin:+ (pinned to CPU $cpu)}"
  fastest_cylinder=""
  for mode in $modes; do
    best=""
    for r in $(seq "$repeat"); do
      t=$(awk '/^Loop time/{print $4}' "$work/out.$mode.$threads.$r")
      if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN{exit !(a < b)}'; then
        best=$t
        [ "$mode" = cylinder ] && fastest_cylinder="$work/out.$mode.$threads.$r"
      fi
    done
    [ "$mode" = drained ] && reference=$best  # the first mode: the ratios' denominator
    particles=$(awk '/^Loop time/{print $(NF-1)}' "$work/out.$mode.$threads.1")
    awk -v m="$mode" -v t="$best" -v s="$steps" -v n="$particles" -v d="$reference" \
      'BEGIN{printf "%-16s %8.3f s  %.3e particle-steps/s  %.2fx drained\n", m, t, n*s/t, t/d}'
  done
  # Each repeat ran the methods one after the other: the median over the repeats of the ratio
  # within a repeat is less moved by the VM's slow minutes than the ratio of the fastest runs.
  for mode in $modes; do
    [ "$mode" = drained ] && continue
    for r in $(seq "$repeat"); do
      awk '/^Loop time/{t=$4} END{printf "%s ", t}' "$work/out.$mode.$threads.$r"
      awk '/^Loop time/{print $4}' "$work/out.drained.$threads.$r"
    done | awk '{printf "%.6f\n", $1 / $2}' | sort -g | awk -v m="$mode" '{ratio[NR] = $1}
      END {med = NR % 2 ? ratio[(NR + 1) / 2] : (ratio[NR / 2] + ratio[NR / 2 + 1]) / 2
           printf "%-16s median of %d ratios within a repeat %.2fx (%.2fx to %.2fx)\n", m, NR,
                  med, ratio[1], ratio[NR]}'
  done
  grep -E "^(Section|Neigh|Pair|Update|Pore|Stage|Output|Other)" "$fastest_cylinder"
done
