#!/usr/bin/env bash
# Two or more repose builds timed in turn on one saved bed, so that a change is measured
# against its base in the same minutes: this machine's speed moves by up to 40 % within an
# hour, and its two vCPUs differ, so figures from different runs do not compare.
#
# usage: bench/alternate.sh BINARY BINARY... [> summary]
#   BEDS=…     directory of settled beds (default build/beds; missing ones are settled and
#              saved first, as by bench/liggghts-scaling.sh)
#   SIZE=…     bed size (default 2000)
#   THREADS=…  thread count (default 1)
#   STEPS=…    timed steps per run (default 4e6 / SIZE, at least 100)
#   ROUNDS=…   rounds (default 6); the binaries' order flips every other round
#   OUT=…      directory for the runs' JSON and runs.tsv (default runs/alternate-<timestamp>)
#   ARGS=…     more options for every run, e.g. ARGS="--strays 0 10" (a bed alone and with a
#              stray pellet 10 m above it: two cases per run)
#   SETTLE=…   settle each run's bed this long (s) instead of loading a saved one, e.g. 0.05
#              for a bed still collapsing, whose lists are rebuilt every ~100 steps
#
# Each run is `repose bench --beds BEDS --sizes SIZE --threads THREADS --steps STEPS ARGS`
# (200 untimed steps, then the timed ones, from the saved state; with SETTLE, the bed is
# settled in the run instead). Prints each case of each
# run, then per binary and case the minimum and median ns per particle-step. Every binary is
# copied into OUT first, so a rebuild during the rounds cannot change it.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
(($# >= 2)) || { echo "usage: bench/alternate.sh BINARY BINARY... (see --help)" >&2; exit 2; }
BEDS=${BEDS:-$ROOT/build/beds}
SIZE=${SIZE:-2000}
THREADS=${THREADS:-1}
ROUNDS=${ROUNDS:-6}
OUT=${OUT:-$ROOT/runs/alternate-$(date +%Y%m%d-%H%M%S)}
for v in SIZE THREADS ROUNDS; do
  [[ ${!v} =~ ^[1-9][0-9]*$ ]] || { echo "$v must be a positive integer, not '${!v}'" >&2; exit 2; }
done
STEPS=${STEPS:-$((4000000 / SIZE > 100 ? 4000000 / SIZE : 100))}
[[ $STEPS =~ ^[1-9][0-9]*$ ]] || { echo "STEPS must be a positive integer, not '$STEPS'" >&2; exit 2; }
install_missing jq:jq

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
names=()
for ((b = 1; b <= $#; ++b)); do
  bin=${!b}
  [[ -x $bin ]] || { echo "not an executable: $bin" >&2; exit 2; }
  cp "$bin" "$OUT/repose-$b"
  names+=("$b:$bin")
done
if [[ -n ${SETTLE:-} ]]; then
  bed_args=(--settle-time "$SETTLE")
else
  mkdir -p "$BEDS"
  [[ -f $BEDS/bed-$SIZE.csv ]] || settle_beds "$OUT/repose-1" "$BEDS" "$OUT" "$SIZE"
  bed_args=(--beds "$BEDS" --settle-time "$BED_SETTLE_TIME")
fi

printf 'round\tbinary\tpath\tcase\tns_per_particle_step\n' >"$OUT/runs.tsv"
for ((r = 1; r <= ROUNDS; ++r)); do
  order=$(seq 1 $#)
  ((r % 2 == 0)) && order=$(seq $# -1 1)
  for b in $order; do
    wait_idle
    json="$OUT/round$r-binary$b.json"
    # shellcheck disable=SC2086  # ARGS is a list of options
    "$OUT/repose-$b" bench "${bed_args[@]}" --sizes "$SIZE" --threads "$THREADS" --steps "$STEPS" \
      ${ARGS:-} --out "$json" >/dev/null
    jq -r '.runs[] | "stray \(.stray_m // 0) m\t\(.ns_per_particle_step)"' "$json" |
      while IFS=$'\t' read -r case ns; do
        printf '%s\t%s\t%s\t%s\t%.1f\n' "$r" "$b" "${names[b - 1]#*:}" "$case" "$ns"
      done | tee -a "$OUT/runs.tsv"
  done
done

echo "# bed $SIZE, $THREADS thread(s), $STEPS steps, $ROUNDS rounds: min / median ns per particle-step"
for ((b = 1; b <= $#; ++b)); do
  awk -F'\t' -v b="$b" -v p="${names[b - 1]#*:}" "$AWK_MEDIAN"'
    NR > 1 && $2 == b {
      if (!($4 in n)) order[++cases] = $4
      list[$4] = list[$4] " " $5; if (n[$4]++ == 0 || $5 + 0 < min[$4]) min[$4] = $5 + 0
    }
    END { for (c = 1; c <= cases; ++c) printf "%s\t%s\t%.1f / %.1f\n", p, order[c], min[order[c]], median(list[order[c]]) }' "$OUT/runs.tsv"
done
