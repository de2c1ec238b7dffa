#!/usr/bin/env bash
# Cache lines per particle-step that a settled bed's step brings in from beyond a 1 MB cache
# (this machine's second level: 1 MB, 8-way, 64-byte lines), counted by cachegrind's cache
# simulation instead of timed. The count is the memory traffic that the cost per particle-step
# grows by once a bed no longer fits the caches (the growth of the cost with bed size), and
# unlike a timing it is the same on every run of the same binary, whatever else the machine
# is doing, so two builds compare to the line.
#
# usage: bench/cache-lines.sh [OUT_DIR=runs/cache-lines-<timestamp>]
#   BEDS=…     directory of settled beds (default build/beds), as `repose bench --beds`:
#              the missing ones are settled and saved first (natively, 2 threads)
#   SIZES=…    bed sizes (default "2000 20000 200000")
#   REPOSE=…   the repose binary (default build/repose)
#   CACHE=…    the simulated cache as bytes,ways,line bytes (default 1048576,8,64); a larger
#              one shows how many of the lines are re-reads that a bigger cache would keep
#
# Each size is run twice under cachegrind on one thread, with 5 and with 15 timed steps after
# the same 200 warm-up steps; the difference of the two runs' counts is 10 steps' worth, so
# loading the bed and the warm-up cancel out. The simulated cache is cachegrind's first level
# set to the second level's geometry (cachegrind models two levels, and the machine's
# third-level size reaches it wrongly from the virtual machine); the first level's own misses
# mostly hit the second level and are cheap, so they are not what this counts. Valgrind runs
# the AVX2 kernels (it has no AVX-512), which read and write the same data as the eight-lane
# ones. The bed of 2e5 takes about 2.5 minutes per run.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
OUT=${1:-$ROOT/runs/cache-lines-$(date +%Y%m%d-%H%M%S)}
BEDS=${BEDS:-$ROOT/build/beds}
SIZES=${SIZES:-"2000 20000 200000"}
REPOSE=${REPOSE:-$ROOT/build/repose}
STEPS_SHORT=5
STEPS_LONG=15
CACHE=${CACHE:-1048576,8,64}

install_missing valgrind:valgrind column:bsdextrautils
[[ -x $REPOSE ]] || { echo "no repose binary at $REPOSE (build it first: make)" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

# shellcheck disable=SC2086
settle_beds "$REPOSE" "$BEDS" "$OUT" $SIZES

# The misses (reads plus writes: cg_annotate's two columns, once the commas and the bracketed
# percentages are gone) on the lines that contain PATTERN.
misses() { # FILE PATTERN
  awk -v pat="$2" 'index($0, pat) { gsub(/,|\([^)]*\)/, ""); s += $1 + $2 } END { printf "%d", s }' "$1"
}

table=$OUT/cache-lines.tsv
printf 'particles\tlines_per_particle_step\tpair_pass\tforce_sum_and_drift\twalls\tother\n' >"$table"
for n in $SIZES; do
  for steps in $STEPS_SHORT $STEPS_LONG; do
    echo "[$(date +%H:%M:%S)] cachegrind, $n pellets, $steps steps" >&2
    valgrind --tool=cachegrind --cache-sim=yes --D1=$CACHE \
      --cachegrind-out-file="$OUT/cg-$n-$steps.out" \
      "$REPOSE" bench --beds "$BEDS" --sizes "$n" --threads 1 --steps "$steps" \
      --settle-time "$BED_SETTLE_TIME" --out "$OUT/bench-$n-$steps.json" >"$OUT/cg-$n-$steps.log" 2>&1
  done
  cg_diff "$OUT/cg-$n-$STEPS_SHORT.out" "$OUT/cg-$n-$STEPS_LONG.out" >"$OUT/cg-$n-diff.out"
  annotated=$OUT/cg-$n-diff.txt
  cg_annotate --show=D1mr,D1mw --sort=D1mr "$OUT/cg-$n-diff.out" >"$annotated"
  total=$(misses "$annotated" "PROGRAM TOTALS")
  pair=$(misses "$annotated" "World::compute_pair_forces")
  ghost=$(misses "$annotated" "World::compute_ghost_pairs")
  sum=$(misses "$annotated" "World::integrate_rows")
  walls=$(misses "$annotated" "World::compute_wall_forces")
  awk -v n="$n" -v k=$((STEPS_LONG - STEPS_SHORT)) -v t="$total" -v p=$((pair + ghost)) \
    -v s="$sum" -v w="$walls" 'BEGIN {
      d = n * k; printf "%d\t%.2f\t%.2f\t%.2f\t%.2f\t%.2f\n", n, t / d, p / d, s / d, w / d,
                                                        (t - p - s - w) / d }' >>"$table"
done
echo "cache lines per particle-step from beyond a cache of $CACHE (bytes,ways,line; cachegrind):"
column -t -s $'\t' "$table"
echo "rows: $table"
