#!/usr/bin/env bash
# Side-by-side run of the lifting-cylinder test in repose and in LIGGGHTS 3.8 (Debian).
#
# usage: bench/compare-liggghts.sh [REPEATS=2] [OUT_DIR=runs/compare-<timestamp>]
#   SHORT=1   a smoke test with shorter phases (0.35 s, 0.10 m, 0.25 s: about a third of the
#             steps; a 10x cut would stop before the column has even fallen, and no pile forms)
#   IDLE_WAIT=…  before each run, wait up to this many seconds (default 1800) for the machine to
#             be idle (under 10 % busy over 3 s), since other work on it spoils the timing; the
#             CPU seconds used by other processes during each run are recorded in runs.tsv
#   MAX_RETRIES=…  a run during which other processes used over 5 % of a core is discarded
#             (discarded.tsv) and run again, up to this many times (default 3)
#   REPOSE=…  the repose binary (default build/repose; it is copied into OUT_DIR first so a
#             concurrent rebuild cannot change it half-way)
#   BIND=1|0  bind repose's threads to cores (OMP_PROC_BIND=true OMP_PLACES=cores; default 1),
#             as Open MPI binds LIGGGHTS' ranks to cores by default for up to two processes
#             (both bindings are recorded in machine.txt); 0: leave repose's threads unbound
#
# The test: 2000 pellets (d 10 mm, 2284 kg/m3, E 2.5e7, nu 0.25) on a steel plate at z = 0,
# in a steel cylinder (inner diameter 0.10 m, height 0.30 m, E 2e11, nu 0.30) lifted at
# 0.4 m/s; pellet-pellet e 0.42, mu_s 0.65, mu_r 0.24; pellet-steel e 0.62, mu_s 0.45,
# mu_r 0.20; Hertz + history tangential + epsd2 rolling; dt 1.5e-5 s; fixed phases
# 0.70 s insertion + settling, 0.35 m of lift, 1.20 s of rest (185 000 steps).
#
# Four configurations (repose 1 and 2 OpenMP threads, LIGGGHTS 1 and 2 MPI processes) are
# run one after the other, REPEATS times, the order flipped every other repeat. Wall time and
# peak memory come from GNU time (/usr/bin/time -v). Every LIGGGHTS final dump is measured by
# `repose measure` with the same four-direction profile method as our own runs.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
REPEATS=${1:-2}
OUT=${2:-$ROOT/runs/compare-$(date +%Y%m%d-%H%M%S)}
SHORT=${SHORT:-0}
REPOSE_SRC=${REPOSE:-$ROOT/build/repose}
BIND=${BIND:-1}
[[ $REPEATS =~ ^[1-9][0-9]*$ ]] || { echo "REPEATS must be a positive integer" >&2; exit 2; }
[[ $BIND == 0 || $BIND == 1 ]] || { echo "BIND must be 0 or 1, not '$BIND'" >&2; exit 2; }
OMP_BINDING=()
((BIND)) && OMP_BINDING=(OMP_PROC_BIND=true OMP_PLACES=cores)

# ---- tools ---------------------------------------------------------------------------------
install_missing liggghts:liggghts mpirun:openmpi-bin /usr/bin/time:time jq:jq
if [[ ! -x $REPOSE_SRC ]]; then
  echo "no repose binary at $REPOSE_SRC (build it first: make)" >&2
  exit 2
fi

# ---- the test ------------------------------------------------------------------------------
COUNT=2000
DIAMETER=0.010
DENSITY=2284
DT=1.5e-5
INNER_DIAMETER=0.10
HEIGHT=0.30
THICKNESS=0.002      # our cylinder wall; the STL tube gets the same
LIFT_SPEED=0.4
SETTLE_TIME=0.7
LIFT_DISTANCE=0.35
FINAL_TIME=1.2
if [[ $SHORT == 1 ]]; then
  SETTLE_TIME=0.35
  LIFT_DISTANCE=0.10
  FINAL_TIME=0.25
fi
steps() { awk -v t="$1" -v dt="$DT" 'BEGIN { printf "%d", t / dt + 0.5 }'; }
SETTLE_STEPS=$(steps "$SETTLE_TIME")
LIFT_STEPS=$(steps "$(awk -v l="$LIFT_DISTANCE" -v v="$LIFT_SPEED" 'BEGIN { print l / v }')")
FINAL_STEPS=$(steps "$FINAL_TIME")
TOTAL_STEPS=$((SETTLE_STEPS + LIFT_STEPS + FINAL_STEPS))

# Insertion column as in repose (src/pile): radius = inner radius - 0.01 d, height =
# volume / (0.3 pi radius^2) + d, i.e. about 30 % solid fraction; centres inside by one radius.
read -r INS_RADIUS INS_HEIGHT < <(awk -v n="$COUNT" -v d="$DIAMETER" -v di="$INNER_DIAMETER" 'BEGIN {
  pi = atan2(0, -1); r = 0.5 * di - 0.01 * d; v = n * pi / 6 * d * d * d
  printf "%.6f %.6f\n", r, v / (0.3 * pi * r * r) + d }')

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

# ---- LIGGGHTS input and mesh ---------------------------------------------------------------
LIG=$OUT/liggghts-input
mkdir -p "$LIG"
bash "$ROOT/bench/liggghts/cylinder-stl.sh" "$INNER_DIAMETER" "$HEIGHT" "$THICKNESS" 64 1 >"$LIG/cylinder.stl"
sed -e "s|@DIAMETER@|$DIAMETER|g" \
    -e "s|@RADIUS@|$(awk -v d="$DIAMETER" 'BEGIN { print d / 2 }')|g" \
    -e "s|@DENSITY@|$DENSITY|g" \
    -e "s|@DT@|$DT|g" \
    -e "s|@SKIN@|0.002|g" \
    -e "s|@STL@|cylinder.stl|g" \
    -e "s|@INS_RADIUS@|$INS_RADIUS|g" \
    -e "s|@INS_HEIGHT@|$INS_HEIGHT|g" \
    -e "s|@SEED@|49979687|g" \
    -e "s|@COUNT@|$COUNT|g" \
    -e "s|@LIFT_SPEED@|$LIFT_SPEED|g" \
    -e "s|@SETTLE_STEPS@|$SETTLE_STEPS|g" \
    -e "s|@LIFT_STEPS@|$LIFT_STEPS|g" \
    -e "s|@FINAL_STEPS@|$FINAL_STEPS|g" \
    -e "s|@TOTAL_STEPS@|$TOTAL_STEPS|g" \
    -e "s|@THERMO@|5000|g" \
    -e "s|@DUMP@|final.dump|g" \
    "$ROOT/bench/liggghts/pile.in.template" >"$LIG/pile.in"
if grep -q '@[A-Z_]*@' "$LIG/pile.in"; then
  echo "unfilled placeholder in pile.in: $(grep -o '@[A-Z_]*@' "$LIG/pile.in" | sort -u | tr '\n' ' ')" >&2
  exit 1
fi

# ---- helpers -------------------------------------------------------------------------------
# Seconds from GNU time's "Elapsed (wall clock) time (h:mm:ss or m:ss): 1:16.23".
elapsed_s() {
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0
    for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.2f", s }' "$1"
}
cpu_s() { awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' "$1"; }
maxrss_mb() { awk -F': ' '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$1"; }

# CPU seconds that other processes used during a run: machine busy time minus the run's own.
foreign() {
  awk -v d=$(($2 - $1)) -v hz="$HZ" -v own="$(cpu_s "$3")" 'BEGIN { f = d / hz - own; printf "%.1f", (f > 0 ? f : 0) }'
}

RAW=$OUT/runs.tsv
printf 'code\tcores\trepeat\twall_s\tpeak_mb\tsum_rank_peaks_mb\tangle_mean\tangle_std\tdirections\tcpu_s\tforeign_cpu_s\tdir\n' >"$RAW"

run_ours() {  # threads repeat
  local n=$1 rep=$2 dir="$OUT/repose-t$1-r$2"
  mkdir -p "$dir"
  wait_idle
  echo "[$(date +%T)] repose, $n thread(s), repeat $rep" >&2
  local j0 j1; j0=$(busy_jiffies)
  # The narrow-cylinder scenario (the presets use a squat cylinder instead), pinned in full.
  env "${OMP_BINDING[@]}" /usr/bin/time -v -o "$dir/time.txt" "$REPOSE_BIN" run "$ROOT/examples/narrow-cylinder.toml" \
    --set container.kind=cylinder \
    --set sample.count=$COUNT --set sample.diameter=$DIAMETER --set contact.rolling=epsd2 \
    --set pairs.pellet-steel.mu_s=0.45 --set pairs.pellet-steel.mu_r=0.20 \
    --set pairs.pellet-pellet.mu_s=0.65 --set pairs.pellet-pellet.mu_r=0.24 \
    --set time_step=$DT --set container.inner_diameter=$INNER_DIAMETER \
    --set container.height=$HEIGHT --set protocol.rest_detection=false \
    --set protocol.settle_time=$SETTLE_TIME --set protocol.lift_distance=$LIFT_DISTANCE \
    --set protocol.final_time=$FINAL_TIME --set output.vtk=false \
    --threads "$n" --quiet --out "$dir/out" >"$dir/stdout.txt" 2>"$dir/stderr.txt" || {
      echo "repose failed, see $dir" >&2; exit 1; }
  j1=$(busy_jiffies)
  local res=$dir/out/result.json steps
  steps=$(jq -r '.steps' "$res")
  [[ $steps == "$TOTAL_STEPS" ]] || echo "warning: repose ran $steps steps, LIGGGHTS $TOTAL_STEPS" >&2
  printf 'repose\t%s\t%s\t%s\t%s\t\t%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "$rep" "$(elapsed_s "$dir/time.txt")" \
    "$(maxrss_mb "$dir/time.txt")" \
    "$(jq -r '.angle.mean // "null"' "$res")" "$(jq -r '.angle.std // "null"' "$res")" \
    "$(jq -c '.angle.directions' "$res" | tr -d '\t')" "$(cpu_s "$dir/time.txt")" \
    "$(foreign "$j0" "$j1" "$dir/time.txt")" "$dir" >"$dir/row.tsv"
}

run_liggghts() {  # procs repeat
  local n=$1 rep=$2 dir="$OUT/liggghts-p$1-r$2"
  mkdir -p "$dir"
  cp "$LIG/pile.in" "$LIG/cylinder.stl" "$dir/"
  wait_idle
  echo "[$(date +%T)] LIGGGHTS, $n MPI process(es), repeat $rep" >&2
  local j0 j1; j0=$(busy_jiffies)
  # The outer time sees mpirun and everything under it (its max RSS is the largest single
  # process of the tree); each rank also runs under its own time for the sum of rank peaks.
  # (-screen none would crash: LIGGGHTS 3.8 prints the mesh read to a NULL screen.)
  (cd "$dir" && /usr/bin/time -v -o time.txt \
    mpirun --allow-run-as-root --oversubscribe -np "$n" \
      bash -c 'exec /usr/bin/time -v -o time.rank$OMPI_COMM_WORLD_RANK.txt liggghts -in pile.in -log log.liggghts -nocite' \
      >stdout.txt 2>stderr.txt) || { echo "LIGGGHTS failed, see $dir" >&2; exit 1; }
  j1=$(busy_jiffies)
  [[ -s $dir/final.dump ]] || { echo "LIGGGHTS wrote no final dump, see $dir" >&2; exit 1; }
  local natoms
  natoms=$(awk '/ITEM: NUMBER OF ATOMS/ { getline; print; exit }' "$dir/final.dump")
  [[ $natoms == "$COUNT" ]] || echo "warning: LIGGGHTS' final dump has $natoms particles, not $COUNT" >&2
  "$REPOSE_BIN" measure "$dir/final.dump" --axis 0,0 --base-z 0 --out "$dir/measure" \
    >"$dir/measure.txt" 2>&1 || { echo "repose measure failed, see $dir/measure.txt" >&2; exit 1; }
  local m=$dir/measure/measure.json sum=0 f
  for f in "$dir"/time.rank*.txt; do sum=$(awk -v a="$sum" -v b="$(maxrss_mb "$f")" 'BEGIN { print a + b }'); done
  printf 'liggghts\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "$rep" "$(elapsed_s "$dir/time.txt")" \
    "$(maxrss_mb "$dir/time.txt")" "$sum" \
    "$(jq -r '.angle.mean // "null"' "$m")" "$(jq -r '.angle.std // "null"' "$m")" \
    "$(jq -c '.angle.directions' "$m" | tr -d '\t')" "$(cpu_s "$dir/time.txt")" \
    "$(foreign "$j0" "$j1" "$dir/time.txt")" "$dir" >"$dir/row.tsv"
}

# ---- the runs, one after another -----------------------------------------------------------
# Our binary is copied first (after waiting for the machine to be idle, i.e. for no rebuild
# to be in progress), so that every run uses the same one.
wait_idle
cp "$REPOSE_SRC" "$OUT/repose"
REPOSE_BIN=$OUT/repose
"$REPOSE_BIN" --help >/dev/null || { echo "$REPOSE_SRC does not run" >&2; exit 2; }
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host: $(uname -srm), $(nproc) cores, $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
  echo "cpu: $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo)"
  echo "repose: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$ROOT" diff --quiet HEAD -- src 2>/dev/null || echo ' (+ local changes in src/)'), binary sha256 $(sha256sum "$REPOSE_BIN" | cut -c1-12)"
  echo "liggghts: $(dpkg-query -W -f '${Version}' liggghts 2>/dev/null || echo '?'), openmpi $(dpkg-query -W -f '${Version}' openmpi-bin 2>/dev/null || echo '?')"
  echo "binding: repose ${OMP_BINDING[*]:-unbound (BIND=0)}; LIGGGHTS ranks: $(mpirun --allow-run-as-root --oversubscribe -np 2 --report-bindings true 2>&1 | grep -o 'rank [0-9] bound to .*' | tr '\n' ';')"
  echo "steps: $SETTLE_STEPS + $LIFT_STEPS + $FINAL_STEPS = $TOTAL_STEPS (dt $DT s), SHORT=$SHORT, repeats $REPEATS"
} | tee "$OUT/machine.txt" >&2

# A run during which other processes used more than 5 % of one core is discarded (kept in
# discarded.tsv) and run again, up to MAX_RETRIES times.
MAX_RETRIES=${MAX_RETRIES:-3}
DISCARDED=$OUT/discarded.tsv
head -1 "$RAW" >"$DISCARDED"
run_clean() {  # ours|liggghts cores repeat
  local kind=$1 n=$2 rep=$3 try row wall foreign_s dir
  for ((try = 0; ; try++)); do
    "run_$kind" "$n" "$rep"
    [[ $kind == ours ]] && dir=$OUT/repose-t$n-r$rep || dir=$OUT/liggghts-p$n-r$rep
    row=$(cat "$dir/row.tsv")
    wall=$(cut -f4 <<<"$row"); foreign_s=$(cut -f11 <<<"$row")
    if awk -v f="$foreign_s" -v w="$wall" 'BEGIN { exit !(f <= 0.05 * w) }' || ((try >= MAX_RETRIES)); then
      ((try >= MAX_RETRIES)) && echo "warning: kept a run with ${foreign_s} CPU s of other work in it" >&2
      echo "$row" >>"$RAW"
      return
    fi
    echo "  other processes used ${foreign_s} CPU s during it (wall ${wall} s): discarded, again" >&2
    mv "$dir" "$dir-discarded$try"
    printf '%s\t%s\n' "${row%$'\t'*}" "$dir-discarded$try" >>"$DISCARDED"
  done
}
for ((rep = 1; rep <= REPEATS; rep++)); do
  if ((rep % 2 == 1)); then
    run_clean liggghts 1 "$rep"; run_clean ours 1 "$rep"; run_clean liggghts 2 "$rep"; run_clean ours 2 "$rep"
  else
    run_clean ours 1 "$rep"; run_clean liggghts 1 "$rep"; run_clean ours 2 "$rep"; run_clean liggghts 2 "$rep"
  fi
done

# ---- the table -----------------------------------------------------------------------------
# Medians over the repeats of wall time and peak memory; particle-steps/s = COUNT * steps /
# median wall (the same formula for both codes: whole-process wall time, start-up included);
# the speed ratio is that of the medians, then per repeat (the two runs of a repeat were made
# within the same minutes, which is the fairer ratio on a machine whose speed drifts); the
# angles are mean +- std over the four directions, listed for every repeat.
awk -F'\t' -v np="$COUNT" -v steps="$TOTAL_STEPS" "$AWK_MEDIAN"'
function angle(m, s) { return m == "null" ? "none" : sprintf("%.2f ± %.2f", m, s) }
NR > 1 {
  k = $1 SUBSEP $2
  wall[k] = wall[k] " " $4; mem[k] = mem[k] " " $5; sum[k] = sum[k] " " $6
  ang[k] = ang[k] (ang[k] == "" ? "" : ", ") angle($7, $8)
  rep_wall[k SUBSEP $3] = $4; if ($3 + 0 > repeats) repeats = $3 + 0
}
function per_repeat(c,    r, out, l, o) {
  out = ""
  for (r = 1; r <= repeats; r++) {
    l = rep_wall["liggghts" SUBSEP c SUBSEP r]; o = rep_wall["repose" SUBSEP c SUBSEP r]
    if (l != "" && o != "") out = out (out == "" ? "" : ", ") sprintf("%.2f", l / o)
  }
  return out
}
END {
  print "| code | cores | wall s (median) | particle-steps/s | peak MB (largest process; Σ ranks) | ours/LIGGGHTS speed (of medians; per repeat) | final angle ° (mean ± std of 4 directions, per repeat) |"
  print "|---|---|---|---|---|---|---|"
  for (c = 1; c <= 2; c++) {
    lw = median(wall["liggghts" SUBSEP c]); ow = median(wall["repose" SUBSEP c])
    printf "| LIGGGHTS 3.8 | %d MPI proc | %.1f | %.2e | %.0f (Σ %.0f) | | %s |\n", c, lw, np * steps / lw,
      median(mem["liggghts" SUBSEP c]), median(sum["liggghts" SUBSEP c]), ang["liggghts" SUBSEP c]
    printf "| repose | %d thread%s | %.1f | %.2e | %.0f | %.2f; %s | %s |\n", c, (c > 1 ? "s" : ""), ow,
      np * steps / ow, median(mem["repose" SUBSEP c]), lw / ow, per_repeat(c), ang["repose" SUBSEP c]
  }
}' "$RAW" | tee "$OUT/table.md"
echo >&2
echo "raw figures: $RAW; machine: $OUT/machine.txt" >&2
