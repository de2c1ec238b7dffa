#!/usr/bin/env bash
# `repose speed-study` as a user calls it: bad speeds exit 2 and leave nothing behind; a tiny
# study (2 speeds x 2 seeds, 120 pellets) writes speed.csv with its stable columns, the
# per-speed means, study.json with the spread, the plot with its script and every run's files;
# a scenario name with a quote is printed in the plot's title, never run by gnuplot; a study
# whose every run fails exits 3 and leaves nothing.
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

set +e
"$repose" speed-study P-Steel --speeds 0.1:0.7 --out "$dir/bad" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad speeds: exit $rc, expected 2"; exit 1; }
grep -q -- "--speeds" "$dir/err" || { echo "message does not name the flag:"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/bad" ] && [ ! -e "$dir/bad.partial" ] || { echo "bad input left files"; exit 1; }

# Every run fails (a funnel outlet gap that cannot be): exit 3, no folder, no empty picture.
set +e
"$repose" speed-study P-Steel --speeds 0.3 --seeds 1 --jobs 1 --set sample.count=50 \
  --set container.kind=funnel --set container.top_diameter=0.25 \
  --set container.outlet_diameter=0.06 --set container.cone_height=0.15 \
  --set container.outlet_gap=100 --out "$dir/failed" > "$dir/log" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 3 ] || { echo "all runs failed: exit $rc, expected 3"; cat "$dir/log" "$dir/err"; exit 1; }
grep -q "all 1 runs failed" "$dir/err" || { echo "all runs failed: message:"; cat "$dir/err"; exit 1; }
[ -z "$(ls -A "$dir" | grep -v -x -e log -e err)" ] ||
  { echo "failed study left files: $(ls -A "$dir")"; exit 1; }

"$repose" speed-study P-Steel --speeds 0.3,0.6 --seeds 2 --jobs 2 \
  --set sample.count=120 --set container.kind=cylinder --set container.inner_diameter=0.08 \
  --set container.height=0.12 --set protocol.final_time=0.8 --set output.vtk=false \
  --set "name=x' noenhanced; system('touch $dir/INJECTED'); set title 'y" \
  --out "$dir/study" > "$dir/log"
[ "$(head -1 "$dir/study/speed.csv")" = "speed,seed,angle_mean,angle_std,wall_seconds,image_angle_mean" ] ||
  { echo "speed.csv header:"; head -1 "$dir/study/speed.csv"; exit 1; }
[ "$(tail -n +2 "$dir/study/speed.csv" | wc -l)" -eq 4 ] || { echo "speed.csv rows"; exit 1; }
[ "$(tail -n +2 "$dir/study/speed-mean.csv" | wc -l)" -eq 2 ] || { echo "speed-mean.csv rows"; exit 1; }
for f in study.json speed.gp speed.png speed.svg; do
  [ -s "$dir/study/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q '"spread"' "$dir/study/study.json" || { echo "study.json lacks spread"; exit 1; }
[ "$(ls "$dir/study/runs" | wc -l)" -eq 4 ] || { echo "run folders"; exit 1; }
[ -s "$dir/study/runs/speed-0.300-seed-1/result.json" ] || { echo "run result"; exit 1; }
grep -q "spread" "$dir/log" || { echo "no spread printed"; cat "$dir/log"; exit 1; }
[ ! -e "$dir/INJECTED" ] || { echo "a quote in the scenario name ran a gnuplot command"; exit 1; }
grep -qF "set title 'x'' noenhanced; system(''touch" "$dir/study/speed.gp" ||
  { echo "speed.gp title not quoted:"; grep title "$dir/study/speed.gp"; exit 1; }
echo "speed-study ok"
