#!/usr/bin/env bash
# `repose speed-study` as a user calls it: bad speeds exit 2 and leave nothing behind; a tiny
# study (2 speeds x 2 seeds, 120 pellets) writes speed.csv with its stable columns, the
# per-speed means, study.json with the spread, the plot with its script and every run's files
# in its sweep folder cases/<case>/<seed>/; the same command after a lost run folder runs only
# that run and gives the same tables; another study into the folder is refused; a scenario
# name with a quote is printed in the plot's title, never run by gnuplot; a study whose every
# run fails exits 3 and leaves nothing; one speed has no trend and no spread.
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
# A speed the scenario refuses (above 10 m/s) or one listed twice: exit 2 before any run.
for speeds in 0.3,12 0.3,0.4,0.3; do
  set +e
  "$repose" speed-study P-Steel --speeds "$speeds" --out "$dir/bad" > "$dir/log" 2> "$dir/err"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "--speeds $speeds: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
  grep -q -- "--speeds" "$dir/err" || { echo "--speeds $speeds: message:"; cat "$dir/err"; exit 1; }
  [ ! -e "$dir/bad" ] || { echo "--speeds $speeds left a folder"; exit 1; }
done
# A folder of the user's that holds no study is refused, its files untouched.
mkdir "$dir/mine"
echo precious > "$dir/mine/notes.txt"
set +e
"$repose" speed-study P-Steel --speeds 0.3 --out "$dir/mine" > "$dir/log" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "holds no sweep.json" "$dir/err" ||
  { echo "a folder of other files: exit $rc"; cat "$dir/err"; exit 1; }
[ "$(ls -A "$dir/mine")" = notes.txt ] && [ "$(cat "$dir/mine/notes.txt")" = precious ] ||
  { echo "a refused study touched the folder: $(ls -A "$dir/mine")"; exit 1; }
rm -r "$dir/mine" "$dir/log" "$dir/err"

# Every run fails (a fixed step of 97 % of the Rayleigh time blows up within a few hundred
# steps, as in output_folders.sh): exit 3, no folder, no empty picture.
set +e
"$repose" speed-study P-Steel --speeds 0.3 --seeds 1 --jobs 1 --set time_step=2.5e-4 \
  --set sample.count=100 --set container.inner_diameter=0.05 --set container.height=0.3 \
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

study=(--seeds 2 --jobs 2
  --set sample.count=120 --set container.kind=cylinder --set container.inner_diameter=0.08
  --set container.height=0.12 --set protocol.final_time=0.8 --set output.vtk=false
  --set "name=P+S_test.1" --out "$dir/study")
"$repose" speed-study P-Steel --speeds 0.3,0.6 "${study[@]}" > "$dir/log"
[ "$(head -1 "$dir/study/speed.csv")" = "speed,seed,angle_mean,angle_std,wall_seconds,image_angle_mean" ] ||
  { echo "speed.csv header:"; head -1 "$dir/study/speed.csv"; exit 1; }
[ "$(tail -n +2 "$dir/study/speed.csv" | wc -l)" -eq 4 ] || { echo "speed.csv rows"; exit 1; }
[ "$(tail -n +2 "$dir/study/speed-mean.csv" | wc -l)" -eq 2 ] || { echo "speed-mean.csv rows"; exit 1; }
for f in study.json speed.gp speed.png speed.svg; do
  [ -s "$dir/study/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q '"spread"' "$dir/study/study.json" || { echo "study.json lacks spread"; exit 1; }
# The runs are the sweep's jobs: one case per speed in the order given, one folder per seed.
[ "$(cd "$dir/study/cases" && echo */*)" = "c0000/1 c0000/2 c0001/1 c0001/2" ] ||
  { echo "run folders: $(cd "$dir/study/cases" && echo */*)"; exit 1; }
for f in sweep.json cases/c0000/1/result.json cases/c0000/1/final.csv cases/c0001/2/result.json; do
  [ -s "$dir/study/$f" ] || { echo "missing $f"; exit 1; }
done
[ "$(jq -c '[.command, .speeds, .seeds]' "$dir/study/sweep.json")" = '["speed-study",[0.3,0.6],2]' ] ||
  { echo "sweep.json: $(jq -c . "$dir/study/sweep.json")"; exit 1; }
# study.json names each run's folder, and that folder holds the run of that speed and seed.
[ "$(jq -r '.runs[1] | "\(.speed) \(.seed) \(.folder)"' "$dir/study/study.json")" = "0.3 2 cases/c0000/2" ] ||
  { echo "study.json run folder: $(jq -c '.runs[1]' "$dir/study/study.json")"; exit 1; }
for run in $(jq -r '.runs[].folder' "$dir/study/study.json"); do
  [ "$(jq .scenario.protocol.lift_speed "$dir/study/$run/result.json")" = \
    "$(jq --arg f "$run" '.runs[] | select(.folder == $f) | .speed' "$dir/study/study.json")" ] ||
    { echo "$run: not the run of its speed"; exit 1; }
done
grep -q "spread" "$dir/log" || { echo "no spread printed"; cat "$dir/log"; exit 1; }
grep -qF "set title 'P+S_test.1: angle against lift speed' noenhanced" "$dir/study/speed.gp" ||
  { echo "speed.gp title:"; grep title "$dir/study/speed.gp"; exit 1; }

# Resume: one run folder lost, the same command runs that run alone; the kept runs are not
# touched and the tables come out the same (speed.csv and study.json but for the rerun's wall
# time, which is the only thing a rerun changes).
cp "$dir/study/speed.csv" "$dir/speed-before.csv"
cp "$dir/study/speed-mean.csv" "$dir/mean-before.csv"
cp "$dir/study/study.json" "$dir/study-before.json"
cp "$dir/study/cases/c0000/1/result.json" "$dir/kept-before.json"
rm -rf "$dir/study/cases/c0001/2"
"$repose" speed-study P-Steel --speeds 0.3,0.6 "${study[@]}" > "$dir/log2"
grep -q "resuming: 3 of 4 runs already done" "$dir/log2" || { echo "resume:"; cat "$dir/log2"; exit 1; }
[ "$(grep -c '^  \[' "$dir/log2")" -eq 1 ] && grep -q '^  \[4/4\] speed 0.600 m/s seed 2: ' "$dir/log2" ||
  { echo "resume ran other runs:"; cat "$dir/log2"; exit 1; }
cmp "$dir/study/cases/c0000/1/result.json" "$dir/kept-before.json" || { echo "a kept run ran again"; exit 1; }
[ -s "$dir/study/cases/c0001/2/result.json" ] || { echo "the lost run was not run again"; exit 1; }
cmp "$dir/study/speed-mean.csv" "$dir/mean-before.csv" || { echo "resumed speed-mean.csv differs"; exit 1; }
cmp <(cut -d, -f1-4,6 "$dir/study/speed.csv") <(cut -d, -f1-4,6 "$dir/speed-before.csv") ||
  { echo "resumed speed.csv differs"; exit 1; }
cmp <(jq 'del(.runs[].wall_seconds)' "$dir/study/study.json") \
  <(jq 'del(.runs[].wall_seconds)' "$dir/study-before.json") || { echo "resumed study.json differs"; exit 1; }
# Another study into the folder is refused (exit 2) naming what differs; nothing changes.
set +e
"$repose" speed-study P-Steel --speeds 0.3,0.5 "${study[@]}" > "$dir/log3" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -qF "holds a different speed study (sweep.json differs in 'speeds': [0.3,0.6] there, [0.3,0.5] now)" "$dir/err" ||
  { echo "another study into the folder: exit $rc"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/study/cases/c0002" ] && cmp -s "$dir/study/speed-mean.csv" "$dir/mean-before.csv" ||
  { echo "the refused study changed the folder"; exit 1; }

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
