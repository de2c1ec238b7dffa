#!/usr/bin/env bash
# `repose sweep` as a user calls it: bad ranges and keys exit 2 before anything runs and leave
# no folder; a small sweep writes one folder per case and seed, sweep.json, sweep.csv and
# sweep-mean.csv and its plots; the same command again runs nothing more; another definition
# into the same folder is refused.
set -euo pipefail
source "$(dirname "$0")/expect_refused.sh"
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
tiny=(--set sample.count=150 --set container.inner_diameter=0.08 --set protocol.final_time=0.3
  --set output.vtk=false --jobs 2 --quiet)

expect_refused() {  # NAME FRAGMENT ARGS...
  expect_refused_run "$1" "$2" "$repose" sweep P-Steel "${@:3}" "${tiny[@]}"
}
expect_refused unknown-key "unknown scenario key 'pairs.pellet-steel.mu_z'" \
  --vary pairs.pellet-steel.mu_z=0.1:0.2:0.1
expect_refused text-key "is not a number" --vary contact.rolling=1:2:1
expect_refused reversed "reversed" --mu-s 0.6:0.1:0.1
expect_refused zero-step "STEP 0 must be > 0" --mu-r 0.1:0.2:0
expect_refused out-of-range "out of range" --mu-s -0.1:0.1:0.1
expect_refused no-axis "at least one varied key"
expect_refused replicates "--replicates" --mu-s 0.3:0.3:0.1 --replicates 0

"$repose" sweep P-Steel --mu-s 0.3:0.5:0.2 --replicates 2 "${tiny[@]}" --out "$dir/s" > "$dir/log"
for f in sweep.json sweep.csv sweep-mean.csv cases/c0000/1/result.json cases/c0001/2/final.csv \
  sweep.gp sweep.png sweep.svg sweep-curves.dat; do
  [ -s "$dir/s/$f" ] || { echo "sweep: missing $f"; exit 1; }
done
[ "$(wc -l < "$dir/s/sweep.csv")" -eq 5 ] || { echo "sweep.csv: expected 4 rows"; exit 1; }
[ "$(wc -l < "$dir/s/sweep-mean.csv")" -eq 3 ] || { echo "sweep-mean.csv: expected 2 cases"; exit 1; }
head -1 "$dir/s/sweep.csv" | grep -q "^pairs.pellet-steel.mu_s,seed,status,angle" ||
  { echo "sweep.csv header wrong"; exit 1; }
grep -q "4 jobs, 0 already done, 4 run, 0 failed" "$dir/log" || { echo "first run summary"; cat "$dir/log"; exit 1; }
cp "$dir/s/sweep-mean.csv" "$dir/mean-before.csv"

# Resume: a job folder removed runs again, the others are kept, the tables come out equal.
rm -rf "$dir/s/cases/c0001/2"
"$repose" sweep P-Steel --mu-s 0.3:0.5:0.2 --replicates 2 "${tiny[@]}" --out "$dir/s" > "$dir/log2"
grep -q "4 jobs, 3 already done, 1 run, 0 failed" "$dir/log2" || { echo "resume"; cat "$dir/log2"; exit 1; }
cmp "$dir/s/sweep-mean.csv" "$dir/mean-before.csv" || { echo "resumed sweep differs"; exit 1; }

# Two keys: the curves (the study's figure 6) and the map (figure 7).
"$repose" sweep P-Steel --mu-s 0.3:0.5:0.2 --mu-r 0.1:0.3:0.2 "${tiny[@]}" --out "$dir/grid" > /dev/null
for f in sweep-curves.png sweep-curves.svg sweep-map.png sweep-map.svg sweep-map.dat; do
  [ -s "$dir/grid/$f" ] || { echo "two-key sweep: missing $f"; exit 1; }
done
[ "$(grep -c . "$dir/grid/sweep-map.dat")" -eq 4 ] || { echo "sweep-map.dat: expected 4 cells"; exit 1; }

set +e
"$repose" sweep P-Steel --mu-s 0.3:0.5:0.1 --replicates 2 "${tiny[@]}" --out "$dir/s" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "holds a different sweep" "$dir/err" ||
  { echo "another definition into the folder: exit $rc"; cat "$dir/err"; exit 1; }
# A scenario file changed under the same name is another sweep: refused.
"$repose" presets --show P-Steel > "$dir/mine.toml"
mine=(--mu-s 0.3:0.3:0.1 "${tiny[@]}" --out "$dir/file")
"$repose" sweep "$dir/mine.toml" "${mine[@]}" > /dev/null
sed -i 's/^restitution = 0.62/restitution = 0.6/' "$dir/mine.toml"
set +e
"$repose" sweep "$dir/mine.toml" "${mine[@]}" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "holds a different sweep" "$dir/err" &&
  grep -qF "at key 'pairs.pellet-steel.restitution': 0.62 there, 0.6 now" "$dir/err" ||
  { echo "changed scenario file resumed: exit $rc"; cat "$dir/err"; exit 1; }

# Shards: each runs its share and leaves the tables to --collect, which says what is missing.
expect_refused shard "--shard 3/2: allowed 1 <= K <= N" --mu-s 0.3:0.5:0.2 --shard 3/2
shards=(--mu-s 0.3:0.5:0.2 --replicates 2 "${tiny[@]}" --out "$dir/sh")
"$repose" sweep P-Steel "${shards[@]}" --shard 1/2 > "$dir/log3"
[ ! -e "$dir/sh/sweep.csv" ] || { echo "a shard wrote the tables"; exit 1; }
"$repose" sweep --collect "$dir/sh" > "$dir/log4"
grep -q "2 of 4 jobs missing" "$dir/log4" || { echo "collect: missing jobs not named"; cat "$dir/log4"; exit 1; }
SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=2 \
  "$repose" sweep P-Steel "${shards[@]}" > "$dir/log5"
"$repose" sweep --collect "$dir/sh" > "$dir/log6"
! grep -q "missing" "$dir/log6" || { echo "collect after both shards"; cat "$dir/log6"; exit 1; }
cmp "$dir/sh/sweep-mean.csv" "$dir/mean-before.csv" ||
  { echo "two shards and one run differ"; exit 1; }
set +e
"$repose" sweep --collect "$dir/nothing" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "no sweep.json" "$dir/err" || { echo "collect of no sweep: exit $rc"; exit 1; }
echo "sweep: ok"
