#!/usr/bin/env bash
# `repose run --replicates` as a user calls it: bad counts and flags exit 2 and leave nothing;
# three replicates of a small fixed-phase pile write replicates/<seed>/ with each run's files
# and result.json with the mean, sem, seed std, 95 % interval and the values; a replicate is
# bit for bit the single run of its seed, whatever --jobs; a study whose every replicate fails
# exits 3 and leaves nothing.
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
small=(--set sample.count=150 --set container.inner_diameter=0.06 --set container.height=0.15
  --set protocol.rest_detection=false --set protocol.settle_time=0.2
  --set protocol.lift_distance=0.08 --set protocol.final_time=0.25 --set output.vtk=false)

expect_exit() {  # code what args...
  local code=$1 what=$2
  shift 2
  set +e
  "$repose" "$@" > "$dir/log" 2> "$dir/err"
  local rc=$?
  set -e
  [ "$rc" -eq "$code" ] || { echo "$what: exit $rc, expected $code"; cat "$dir/log" "$dir/err"; exit 1; }
}
expect_exit 2 "zero replicates" run P-Steel --replicates 0 --out "$dir/bad"
grep -q -- "--replicates = 0 is out of range; allowed \[1, 1000\]" "$dir/err" || { cat "$dir/err"; exit 1; }
expect_exit 2 "threads with replicates" run P-Steel --replicates 2 --threads 2 --out "$dir/bad"
grep -q -- "--threads" "$dir/err" || { cat "$dir/err"; exit 1; }
expect_exit 2 "jobs without replicates" run P-Steel --jobs 2 --out "$dir/bad"
grep -q -- "--replicates" "$dir/err" || { cat "$dir/err"; exit 1; }
[ -z "$(ls -A "$dir" | grep -v -x -e log -e err)" ] || { echo "bad input left files: $(ls -A "$dir")"; exit 1; }

"$repose" run P-Steel "${small[@]}" --set seed=5 --replicates 3 --jobs 2 --out "$dir/three" > "$dir/log"
grep -q "95 % interval" "$dir/log" || { echo "no interval printed:"; cat "$dir/log"; exit 1; }
res=$dir/three/result.json
for seed in 5 6 7; do
  for f in result.json profile.csv final.csv silhouette-+x.png; do
    [ -s "$dir/three/replicates/$seed/$f" ] || { echo "missing replicates/$seed/$f"; exit 1; }
  done
done
[ "$(jq -r '[.replicates[].seed] | join(",")' "$res")" = "5,6,7" ] || { echo "seeds"; exit 1; }
[ "$(jq -r '[.replicates[].folder] | join(",")' "$res")" = "replicates/5,replicates/6,replicates/7" ] ||
  { echo "folders"; exit 1; }
[ "$(jq -r '.angle.n, (.angle.values | length), .image.angle.n' "$res" | tr '\n' ' ')" = "3 3 3 " ] ||
  { echo "counts: $(jq -c '.angle' "$res")"; exit 1; }
# The statistics from the values: mean, sample std, sem = std / sqrt(3), t(95 %, 2) = 4.30265.
jq -e '.angle as $a | ($a.values | add / 3) as $m
       | ($a.values | map((. - $m) * (. - $m)) | add / 2 | sqrt) as $s
       | (($a.mean - $m) | fabs) < 1e-12 and (($a.seed_std - $s) | fabs) < 1e-12
         and (($a.sem - $s / (3 | sqrt)) | fabs) < 1e-12
         and (($a.ci95[1] - $a.mean - 4.30265 * $a.sem) | fabs) < 1e-9
         and (($a.mean - $a.ci95[0] - 4.30265 * $a.sem) | fabs) < 1e-9
         and ($a.seed_std > 0)' "$res" > /dev/null ||
  { echo "statistics: $(jq -c '.angle' "$res")"; exit 1; }
# Each replicate's angle is that of its own result.json.
[ "$(jq -r '.replicates[1].angle' "$res")" = "$(jq -r '.angle.mean' "$dir/three/replicates/6/result.json")" ] ||
  { echo "replicate 6's angle differs from its result.json"; exit 1; }

# The single run of seed 6 on one thread is replicate 6, bit for bit; so is one job at a time.
"$repose" run P-Steel "${small[@]}" --set seed=6 --threads 1 --quiet --out "$dir/single" > /dev/null
cmp "$dir/single/final.csv" "$dir/three/replicates/6/final.csv" || { echo "replicate != single run"; exit 1; }
cmp "$dir/single/profile.csv" "$dir/three/replicates/6/profile.csv" || { echo "profile differs"; exit 1; }
"$repose" run P-Steel "${small[@]}" --set seed=5 --replicates 3 --jobs 1 --quiet --out "$dir/serial" > /dev/null
[ "$(jq -c '.angle, .image.angle' "$dir/serial/result.json")" = "$(jq -c '.angle, .image.angle' "$res")" ] ||
  { echo "--jobs 1 and --jobs 2 differ"; exit 1; }

# Every replicate fails (a fixed step of 97 % of the Rayleigh time blows up within a few
# hundred steps): exit 3, nothing left.
expect_exit 3 "all replicates failed" run P-Steel --replicates 2 --jobs 1 --set time_step=2.5e-4 \
  --set sample.count=100 --set container.inner_diameter=0.05 --set container.height=0.3 \
  --set protocol.lift_distance=0.1 --out "$dir/failed"
grep -q "all 2 replicates failed" "$dir/err" || { cat "$dir/err"; exit 1; }
[ ! -e "$dir/failed" ] || { echo "failed replicates left a folder"; exit 1; }
[ -z "$(ls -A "$dir" | grep -v -x -e log -e err -e three -e single -e serial)" ] ||
  { echo "failed replicates left files: $(ls -A "$dir")"; exit 1; }
echo "replicates: all checks passed"
