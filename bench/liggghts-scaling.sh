#!/usr/bin/env bash
# Cost per particle-step of repose and of LIGGGHTS 3.8 (Debian) on the same settled beds of
# 2e3, 2e4 and 2e5 pellets, so that the growth of the cost with bed size is measured beside
# the peer's own growth, from one state for both codes.
#
# usage: bench/liggghts-scaling.sh [REPEATS=3] [OUT_DIR=runs/scaling-<timestamp>]
#   BEDS=…     directory of settled beds (default build/beds): `repose bench --beds` settles
#              and saves the missing ones first (0.3 s; the bed of 2e5 takes about 5 minutes)
#   SIZES=…    bed sizes (default "2000 20000 200000")
#   BUDGET=…   particle-steps per timed run (default 4e7): steps = BUDGET / size
#   REPOSE=…   the repose binary (default build/repose; copied into OUT_DIR first)
#   IDLE_WAIT=…  seconds to wait for an idle machine before each run (default 1800)
#
# Each bed is timed for 200 untimed warm-up steps (the contact history forms: a saved bed has
# none) and then the timed steps, by repose with 1 and 2 OpenMP threads (`repose bench`) and
# by LIGGGHTS with 1 and 2 MPI processes (its "Loop time" of the timed run), in alternation,
# REPEATS times. Both codes: Hertz + history tangential + epsd rolling, pellet-pellet e 0.42,
# mu_s 0.65, mu_r 0.24; pellet-steel (floor and four walls) e 0.62, mu_s 0.36, mu_r 0.16;
# dt 1.5e-5 s; skin 2 mm.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
REPEATS=${1:-3}
OUT=${2:-$ROOT/runs/scaling-$(date +%Y%m%d-%H%M%S)}
BEDS=${BEDS:-$ROOT/build/beds}
SIZES=${SIZES:-"2000 20000 200000"}
BUDGET=${BUDGET:-4e7}
REPOSE_SRC=${REPOSE:-$ROOT/build/repose}
DT=1.5e-5
WARMUP=200  # as repose's BenchOptions::kWarmUpSteps
[[ $REPEATS =~ ^[1-9][0-9]*$ ]] || { echo "REPEATS must be a positive integer" >&2; exit 2; }

install_missing liggghts:liggghts mpirun:openmpi-bin jq:jq
[[ -x $REPOSE_SRC ]] || { echo "no repose binary at $REPOSE_SRC (build it first: make)" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
wait_idle
cp "$REPOSE_SRC" "$OUT/repose"
REPOSE_BIN=$OUT/repose

# ---- the beds --------------------------------------------------------------------------------
# shellcheck disable=SC2086
settle_beds "$REPOSE_BIN" "$BEDS" "$OUT" $SIZES
steps_for() { awk -v b="$BUDGET" -v n="$1" 'BEGIN { printf "%d", b / n + 0.5 }'; }

# LIGGGHTS input of bed N: the data file from the bed file, the input from the template.
for n in $SIZES; do
  dir=$OUT/liggghts-input-$n
  mkdir -p "$dir"
  bed=$BEDS/bed-$n.csv
  width=$(head -1 "$bed" | tr ',' '\n' | awk -F= '$1 == "box_width_m" { print $2 }')
  [[ -n $width ]] || { echo "$bed: no box_width_m in its first line" >&2; exit 1; }
  # The box of repose's bed domain; every pellet d 10 mm, 2284 kg/m3 (read_data: id type
  # diameter density x y z; velocities: id vx vy vz wx wy wz).
  awk -F, -v w="$width" 'NR <= 2 { next } { n++; x[n] = $1 " " $2 " " $3; v[n] = $4 " " $5 " " $6 " " $7 " " $8 " " $9 }
    END {
      printf "LIGGGHTS data file: a repose settled bed\n\n%d atoms\n2 atom types\n\n", n
      printf "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", -w, 2 * w, -w, 2 * w, -0.1, 4 * w + 1
      for (i = 1; i <= n; i++) printf "%d 1 0.01 2284 %s\n", i, x[i]
      printf "\nVelocities\n\n"
      for (i = 1; i <= n; i++) printf "%d %s\n", i, v[i]
    }' "$bed" >"$dir/bed.data"
  sed -e "s|@WIDTH@|$width|g" -e "s|@SKIN@|0.002|g" -e "s|@DT@|$DT|g" -e "s|@THERMO@|100000|g" \
      -e "s|@WARMUP@|$WARMUP|g" -e "s|@STEPS@|$(steps_for "$n")|g" \
      "$ROOT/bench/liggghts/bed.in.template" >"$dir/bed.in"
  if grep -q '@[A-Z_]*@' "$dir/bed.in"; then
    echo "unfilled placeholder in $dir/bed.in" >&2; exit 1
  fi
done

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host: $(uname -srm), $(nproc) cores, $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
  echo "cpu: $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)"
  echo "repose: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$ROOT" diff --quiet HEAD -- src 2>/dev/null || echo ' (+ local changes in src/)')"
  echo "liggghts: $(dpkg-query -W -f '${Version}' liggghts 2>/dev/null || echo '?')"
  echo "beds: $BEDS (settled $BED_SETTLE_TIME s), sizes $SIZES, budget $BUDGET particle-steps, repeats $REPEATS"
} | tee "$OUT/machine.txt" >&2

# ---- the runs ----------------------------------------------------------------------------------
RAW=$OUT/runs.tsv
printf 'code\tcores\tparticles\trepeat\tsteps\tseconds\tns_per_particle_step\n' >"$RAW"

run_ours() {  # size repeat: both thread counts, in the order `repose bench` alternates them
  local n=$1 rep=$2 dir="$OUT/repose-$1-r$2" steps
  steps=$(steps_for "$n")
  mkdir -p "$dir"
  wait_idle
  echo "[$(date +%T)] repose, $n pellets, 1 and 2 threads, repeat $rep" >&2
  "$REPOSE_BIN" bench --beds "$BEDS" --sizes "$n" --threads 1 2 --steps "$steps" \
    --settle-time "$BED_SETTLE_TIME" --out "$dir/bench.json" >"$dir/stdout.txt" 2>&1 ||
    { echo "repose bench failed, see $dir" >&2; exit 1; }
  jq -r --arg rep "$rep" '.runs[] | ["repose", .threads, .particles, $rep, .steps, .wall_seconds,
    .ns_per_particle_step] | @tsv' "$dir/bench.json" >>"$RAW"
}

run_liggghts() {  # size procs repeat
  local n=$1 p=$2 rep=$3 dir="$OUT/liggghts-$1-p$2-r$3" steps loop atoms
  steps=$(steps_for "$n")
  mkdir -p "$dir"
  cp "$OUT/liggghts-input-$n/bed.data" "$OUT/liggghts-input-$n/bed.in" "$dir/"
  wait_idle
  echo "[$(date +%T)] LIGGGHTS, $n pellets, $p MPI process(es), repeat $rep" >&2
  (cd "$dir" && mpirun --allow-run-as-root --oversubscribe -np "$p" \
    liggghts -in bed.in -log log.liggghts -nocite >stdout.txt 2>stderr.txt) ||
    { echo "LIGGGHTS failed, see $dir" >&2; exit 1; }
  # "Loop time of T on P procs for S steps with N atoms": the last is the timed run.
  read -r loop atoms < <(awk '/^Loop time of/ { t = $4; a = $12 } END { print t, a }' "$dir/stdout.txt")
  [[ $atoms == "$n" ]] || echo "warning: LIGGGHTS ended the run with $atoms of $n pellets" >&2
  awk -v OFS='\t' -v p="$p" -v n="$n" -v r="$rep" -v s="$steps" -v t="$loop" \
    'BEGIN { print "liggghts", p, n, r, s, t, t * 1e9 / (n * s) }' >>"$RAW"
}

for ((rep = 1; rep <= REPEATS; rep++)); do
  for n in $SIZES; do
    if ((rep % 2 == 1)); then
      run_liggghts "$n" 1 "$rep"; run_ours "$n" "$rep"; run_liggghts "$n" 2 "$rep"
    else
      run_liggghts "$n" 2 "$rep"; run_ours "$n" "$rep"; run_liggghts "$n" 1 "$rep"
    fi
  done
done

# ---- the table ---------------------------------------------------------------------------------
# Medians over the repeats of ns per particle-step; the growth is against the first size (the
# smallest by default) of the same code and cores; the speed ratio is LIGGGHTS' median over ours.
awk -F'\t' "$AWK_MEDIAN"'
NR > 1 {
  k = $1 SUBSEP $2 SUBSEP $3; ns[k] = ns[k] " " $7; runs[k] = runs[k] (runs[k] == "" ? "" : ", ") sprintf("%.1f", $7)
  if (!($3 in seen)) { seen[$3] = 1; sizes[++nsizes] = $3 }
}
END {
  print "| particles | cores | LIGGGHTS ns/particle-step (runs) | growth | repose ns/particle-step (runs) | growth | LIGGGHTS / repose |"
  print "|---|---|---|---|---|---|---|"
  for (c = 1; c <= 2; c++)
    for (s = 1; s <= nsizes; s++) {
      n = sizes[s]; l = median(ns["liggghts" SUBSEP c SUBSEP n]); o = median(ns["repose" SUBSEP c SUBSEP n])
      if (s == 1) { l0 = l; o0 = o }
      printf "| %d | %d | %.1f (%s) | %+.0f %% | %.1f (%s) | %+.0f %% | %.2f |\n", n, c, l, runs["liggghts" SUBSEP c SUBSEP n],
        100 * (l / l0 - 1), o, runs["repose" SUBSEP c SUBSEP n], 100 * (o / o0 - 1), l / o
    }
}' "$RAW" | tee "$OUT/table.md"
echo >&2
echo "raw figures: $RAW; machine: $OUT/machine.txt" >&2
