#!/usr/bin/env bash
# The cost of the cylinder method against the drained and constant-volume shears of the same
# sample at the same time step: each shears the restart for STEPS steps at 1/s on one thread and
# prints polydem's own Performance line and section table (Pore = the pore network).
#   scripts/bench_cylinder.sh [RESTART] [STEPS]
# RESTART: a consolidated sample (default: the benchmark tile build/bench/tile_1000.h5, made by
# scripts/bench.sh; the study's dense sample examples/study/out/... is the realistic case).
set -euo pipefail
cd "$(dirname "$0")/.."
restart=$(realpath "${1:-build/bench/tile_1000.h5}")
steps=${2:-10000}
[ -f "$restart" ] || { echo "no restart $restart (run scripts/bench.sh first)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for mode in drained constant_volume cylinder; do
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
  echo "== $mode, $steps steps, 1 thread"
  (cd "$work" && OMP_NUM_THREADS=1 "$OLDPWD/build/polydem" -in "in.$mode" -log none) |
    grep -E "^(Loop time|Performance|Section|Neigh|Pair|Update|Pore|Stage|Output|Other)"
done
