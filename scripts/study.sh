#!/usr/bin/env bash
# The whole critical-state study (examples/study/) on this machine: the eight samples, the
# shears, then the critical state line and the standard figures.
#   scripts/study.sh [-np N] [-seeds S] [-extend] [-var NAME VALUE ...]
# -np N: partitions run side by side under mpirun (default 2, one per core; 1 runs the decks in
# one process without MPI); -var is passed to polydem (e.g. -var strain 0.2 for a quick study).
# -seeds S: every sample and member on S independent samples (seed k uses seed + 1000 (k - 1);
# the names of k > 1 end in _sK); the tools average each member over its seeds (default 1).
# -extend: then continue the members still moving at the end of their shear to axial strain
# `more` (settings.in: 0.60; -var more S) with in.extend, and fit again.
# Resumable: run it again after an interruption and it finishes only what is missing (samples
# whose restart exists and members whose .done file exists are skipped).
# Output in examples/study/out/: samples/, members/ (thermo tables), study.jsonl (the manifest),
# csl.txt and csl.json (the critical state line), report.md (the reference study's claims with
# their verdicts), figures/*.png, and out/log.samples* and out/log.members* and out/log.extend*
# (one log per partition and phase).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
np=2
seeds=""
seeds_given=0
extend=0
vars=()
while [ $# -gt 0 ]; do
  case "$1" in
    -np) np="$2"; shift 2 ;;
    -seeds) seeds_given=1; seeds="${2-}"; shift $(($# > 1 ? 2 : 1)) ;;
    -extend) extend=1; shift ;;
    -var) vars+=(-var "$2" "$3"); shift 3 ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0"; exit 0 ;;  # the opening comment
    *) echo "study.sh: unknown option '$1' (see scripts/study.sh -h)" >&2; exit 1 ;;
  esac
done
# A setting of the study: its -var on the command line (the last one), else its index line in
# settings.in.
setting() {
  local name="$1" value k
  value=$(sed -n -E "s/^variable +$name +index +([^ #]+).*/\1/p" "$root/examples/study/settings.in")
  for ((k = 0; k < ${#vars[@]}; k += 3)); do
    [ "${vars[k+1]}" = "$name" ] && value="${vars[k+2]}"
  done
  echo "$value"
}
# Seeds per member: -seeds S, else the `seeds` setting (-var seeds S or settings.in).
if [ "$seeds_given" = 1 ]; then
  vars+=(-var seeds "$seeds")
else
  seeds=$(setting seeds)
fi
if ! [[ "$seeds" =~ ^[1-9][0-9]*$ ]]; then
  echo "study.sh: -seeds needs a whole number of samples per member, 1 or more (got '$seeds')" >&2
  exit 1
fi
# -extend continues the members from their final strain to `more`: checked before anything runs.
if [ "$extend" = 1 ]; then
  strain=$(setting strain)
  more=$(setting more)
  if ! awk -v s="$strain" -v m="$more" \
       'BEGIN { exit !(s ~ /^[0-9.eE+-]+$/ && m ~ /^[0-9.eE+-]+$/ && m + 0 > s + 0 && m + 0 < 1) }'; then
    echo "study.sh: -extend continues the members to axial strain more = $more, which must be a" \
         "number above their final strain, strain = $strain, and below 1 (-var more S)" >&2
    exit 1
  fi
fi
[ -x "$root/build/polydem" ] || "$root/scripts/setup.sh"
polydem="$root/build/polydem"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# MPI built in (one partition of one process runs an empty deck) and mpirun present?
if [ "$np" -gt 1 ] && ! { command -v mpirun >/dev/null &&
     (cd /tmp && timeout 60 "$polydem" -partition 1x1 -in /dev/null -log none -screen none) \
       >/dev/null 2>&1; }; then
  echo "study.sh: polydem is built without MPI or mpirun is missing: running one partition"
  np=1
fi
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"  # one core per partition
cd "$root/examples/study"
mkdir -p out/samples out/members

hms() { printf '%d:%02d:%02d' $(($1 / 3600)) $(($1 / 60 % 60)) $(($1 % 60)); }

# Runs one phase (deck, total count, the glob of finished items) over the partitions and prints
# the members done / total with an estimate of the time left every 30 s.
phase() {
  local deck="$1" total="$2" pattern="$3" name="$4"
  local before start now done_count
  before=$(compgen -G "$pattern" | wc -l || true)
  start=$(date +%s)
  if [ "$np" -gt 1 ]; then
    mpirun -np "$np" --oversubscribe "$polydem" -partition "${np}x1" -in "$deck" \
      -log "out/log.$name" -plog "out/log.$name" -pscreen none -screen none "${vars[@]}" &
  else
    "$polydem" -in "$deck" -log "out/log.$name" -screen none "${vars[@]}" &
  fi
  local pid=$! ticks=0
  while kill -0 "$pid" 2>/dev/null; do
    sleep 1  # checked every second, so that a phase ends when its run does
    kill -0 "$pid" 2>/dev/null || break
    ticks=$((ticks + 1))
    [ $((ticks % 30)) = 0 ] || continue
    done_count=$(compgen -G "$pattern" | wc -l || true)
    now=$(($(date +%s) - start))
    local line="study: $name $done_count/$total done, $(hms "$now") elapsed"
    if [ "$done_count" -gt "$before" ] && [ "$done_count" -lt "$total" ]; then
      local per=$((now / (done_count - before)))
      line="$line, about $(hms $((per * (total - done_count) / np))) left"
    fi
    echo "$line"
  done
  if ! wait "$pid"; then
    echo "study.sh: the $name phase failed: see examples/study/out/log.$name*" >&2
    exit 1
  fi
  done_count=$(compgen -G "$pattern" | wc -l || true)
  echo "study: $name $done_count/$total done in $(hms $(($(date +%s) - start)))"
}

phase in.samples $((8 * seeds)) 'out/samples/*.h5' samples
members=$(grep -c '' <(sed -n '/^variable *method *universe/,/^variable *density/p' members.in \
  | grep -o -w -E 'drained|constant_volume|cylinder'))
phase in.members $((members * seeds)) 'out/members/*.done' members

python=/usr/bin/python3
if [ "$extend" = 1 ]; then
  # The members still moving (NAME.more), and those continued before (NAME.extended).
  # (An unreadable member is reported by the fit at the end; the others are marked all the same.)
  "$python" "$root/tools/csl.py" out/study.jsonl --more out/members | tail -n 1 || true
  continued=$({ compgen -G 'out/members/*.more' || true; compgen -G 'out/members/*.extended' ||
    true; } | sed -E 's/\.(more|extended)$//' | sort -u | wc -l)
  phase in.extend "$continued" 'out/members/*.extended' extend
fi
"$python" "$root/tools/csl.py" out/study.jsonl --text out/csl.txt --json out/csl.json
"$python" "$root/tools/study_figures.py" out/study.jsonl --out out/figures
"$python" "$root/tools/report.py" out/study.jsonl --out out/report.md
echo "study: the critical state line is in examples/study/out/csl.txt, the claims' verdicts in" \
     "examples/study/out/report.md, the figures in examples/study/out/figures/"
