#!/usr/bin/env bash
# `repose speed-study` as a user calls it: bad speeds exit 2 and leave nothing behind; a tiny
# study (2 speeds x 2 seeds, 120 pellets) writes speed.csv with its stable columns, the
# per-speed means, study.json with the spread, the plot with its script and every run's files;
# a scenario name with a quote is printed in the plot's title, never run by gnuplot; a study
# whose every run fails exits 3 and leaves nothing; one speed has no trend and no spread.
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

# Every run fails (3000 pellets in a 2 cm tube rise above the domain's top, as in
# output_folders.sh): exit 3, no folder, no empty picture.
set +e
"$repose" speed-study P-Steel --speeds 0.3 --seeds 1 --jobs 1 --set sample.count=3000 \
  --set container.inner_diameter=0.02 --set container.height=0.05 \
  --set protocol.lift_distance=0.1 --out "$dir/failed" > "$dir/log" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 3 ] || { echo "all runs failed: exit $rc, expected 3"; cat "$dir/log" "$dir/err"; exit 1; }
grep -q "all 1 runs failed" "$dir/err" || { echo "all runs failed: message:"; cat "$dir/err"; exit 1; }
[ -z "$(ls -A "$dir" | grep -v -x -e log -e err)" ] ||
  { echo "failed study left files: $(ls -A "$dir")"; exit 1; }

# A scenario name that would close gnuplot's quoted title and run a command is refused as
# input (exit 2) before anything runs; gnuplot_quote, which guards every title, is tested
# in test_gnuplot_plot.cpp.
set +e
"$repose" speed-study P-Steel --speeds 0.3 --seeds 1 --jobs 1 --set sample.count=50 \
  --set "name=x' noenhanced; system('touch $dir/INJECTED'); set title 'y" \
  --out "$dir/injected" > "$dir/log" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "injecting name: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
grep -q "key 'name'" "$dir/err" || { echo "injecting name: message:"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/INJECTED" ] && [ ! -e "$dir/injected" ] || { echo "injecting name: files left"; exit 1; }

"$repose" speed-study P-Steel --speeds 0.3,0.6 --seeds 2 --jobs 2 \
  --set sample.count=120 --set container.kind=cylinder --set container.inner_diameter=0.08 \
  --set container.height=0.12 --set protocol.final_time=0.8 --set output.vtk=false \
  --set "name=P+S_test.1" --out "$dir/study" > "$dir/log"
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
grep -qF "set title 'P+S_test.1: angle against lift speed' noenhanced" "$dir/study/speed.gp" ||
  { echo "speed.gp title:"; grep title "$dir/study/speed.gp"; exit 1; }
# One speed: no trend and no spread, said in words and null in study.json (never a number
# like "+9.60 +- 4.6e15").
"$repose" speed-study P-Steel --speeds 0.4:0.4:0.1 --seeds 2 --jobs 2 \
  --set sample.count=120 --set container.inner_diameter=0.08 --set container.height=0.12 \
  --set protocol.rest_detection=false --set protocol.settle_time=0.2 \
  --set protocol.lift_distance=0.08 --set protocol.final_time=0.25 --set output.vtk=false \
  --out "$dir/one" > "$dir/log"
grep -q "trend: none, it needs three runs at two speeds" "$dir/log" || { cat "$dir/log"; exit 1; }
grep -q "spread: none, it needs two speeds" "$dir/log" || { cat "$dir/log"; exit 1; }
[ "$(jq -c '[.trend.change, .trend.standard_error, .spread, .image_trend.change]' "$dir/one/study.json")" = \
  "[null,null,null,null]" ] || { echo "one speed: $(jq -c '.trend, .spread' "$dir/one/study.json")"; exit 1; }
echo "speed-study ok"
