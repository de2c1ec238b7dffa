#!/usr/bin/env bash
# A sweep killed with SIGKILL after some of its runs resumes with the same command: every run
# finished before the kill is kept as it was (not run again, its files unchanged), the rest
# run, no staging folder or temporary file stays, and the tables equal those of a sweep that
# was never interrupted.
# Usage: sweep_resume.sh REPOSE
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'kill -9 "${pid:-0}" 2> /dev/null || true; rm -rf "$dir"' EXIT
args=(P-Steel --mu-s 0.2:0.5:0.1 --replicates 2 --set sample.count=150
  --set container.inner_diameter=0.08 --set protocol.final_time=0.3 --set output.vtk=false
  --jobs 1 --quiet)
fail() { echo "$1"; exit 1; }

"$repose" sweep "${args[@]}" --out "$dir/whole" > /dev/null

"$repose" sweep "${args[@]}" --out "$dir/killed" > /dev/null &
pid=$!
for _ in $(seq 600); do  # up to 60 s for two of the eight runs
  [ "$(find "$dir/killed/cases" -name result.json 2> /dev/null | wc -l)" -ge 2 ] && break
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2> /dev/null || true
before=$(find "$dir/killed/cases" -name result.json | wc -l)
[ "$before" -ge 2 ] && [ "$before" -lt 8 ] || fail "killed after $before of 8 runs: not a partial sweep"
[ ! -e "$dir/killed/sweep.csv" ] || fail "a killed sweep wrote its tables"
find "$dir/killed/cases" -name result.json -exec md5sum {} + | sort > "$dir/kept.md5"

"$repose" sweep "${args[@]}" --out "$dir/killed" > "$dir/log"
grep -q "8 jobs, $before already done, $((8 - before)) run, 0 failed" "$dir/log" ||
  { cat "$dir/log"; fail "the resumed sweep did not run exactly the missing jobs"; }
md5sum -c --quiet "$dir/kept.md5" || fail "a run finished before the kill was changed"
[ "$(find "$dir/killed/cases" -name result.json | wc -l)" -eq 8 ] || fail "runs missing after resume"
left=$(find "$dir/killed" -name '*.partial' -o -name '*.tmp.*' | wc -l)
[ "$left" -eq 0 ] || { find "$dir/killed" -name '*.partial' -o -name '*.tmp.*'; fail "partial files stay"; }
cmp "$dir/killed/sweep-mean.csv" "$dir/whole/sweep-mean.csv" ||
  fail "the resumed sweep's tables differ from an uninterrupted one's"
echo "sweep resume: ok"
