#!/usr/bin/env bash
# `repose study` on a small pile and two groups (the particle-particle and particle-steel pair
# of pellet, so rule b is checked): bad input exits 2 and leaves no folder; the sweeps, the
# lifting-speed study, the calibration and report.md land in one folder; the same command
# again runs nothing; another study into the folder is refused.
# Usage: study.sh REPOSE
set -euo pipefail
source "$(dirname "$0")/expect_refused.sh"
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
small=(--set sample.count=150 --set container.inner_diameter=0.08 --set protocol.final_time=0.3
  --set output.vtk=false --jobs 2 --quiet)
args=(--groups P-P,P-Steel --mu-s 0.2:0.8:0.6 --mu-r 0.1:0.5:0.4 --replicates 2 --speeds 0.2,0.6
  --seeds 2 --verification-replicates 2 "${small[@]}")
fail() { echo "$1"; [ -f "$dir/log" ] && cat "$dir/log"; exit 1; }

expect_refused() {  # NAME FRAGMENT ARGS...
  expect_refused_run "$1" "$2" "$repose" study "${small[@]}" "${@:3}"
}
expect_refused group "--groups P-X" --groups P-X
expect_refused range "reversed" --mu-s 0.5:0.2:0.1
expect_refused speeds "--speeds" --speeds 0.2,-0.1
expect_refused tolerance "--tolerance" --tolerance 0
expect_refused verification "--verification-replicates 1: allowed whole numbers in [2, 1000]" --verification-replicates 1

"$repose" study "${args[@]}" --out "$dir/st" > "$dir/log"
for f in study.json report.md sweeps/P-P/sweep-mean.csv sweeps/P-Steel/sweep-map.dat \
  speed-study/speed-mean.csv speed-study/study.json calibration/calibration.json \
  calibration/report.md calibration/P-P/calibration.json calibration/P-Steel/surface.dat; do
  [ -s "$dir/st/$f" ] || fail "study: missing $f"
done
jq -e '(.groups | length) == 2 and (.rule_b | length) == 1 and
  all(.groups[]; (.chosen.mu_s | type) == "number" and .verification.n >= 2 and
    .simulations == 8 + .verification.n)' \
  "$dir/st/calibration/calibration.json" > /dev/null || fail "study: calibration.json"
grep -q "| P-Steel | 17.68 |" "$dir/st/report.md" || fail "report.md lacks the P-Steel row"

find "$dir/st" -name result.json -exec md5sum {} + | sort > "$dir/runs.md5"
"$repose" study "${args[@]}" --out "$dir/st" > "$dir/log"
[ "$(grep -c "already done, 0 run, 0 failed" "$dir/log")" -eq 2 ] || fail "a rerun ran sweeps again"
md5sum -c --quiet "$dir/runs.md5" || fail "a rerun changed a finished run"
[ "$(find "$dir/st" -name result.json | wc -l)" -eq "$(wc -l < "$dir/runs.md5")" ] ||
  fail "a rerun added runs"

set +e
"$repose" study --groups P-P,P-Steel --mu-s 0.2:0.5:0.3 --mu-r 0.1:0.4:0.3 --replicates 3 \
  --speeds 0.2,0.6 --seeds 2 --verification-replicates 2 "${small[@]}" --out "$dir/st" > /dev/null 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -qF "different study" "$dir/err" || fail "another study into the folder: exit $rc"
# The consistent calibration from the same sweeps: the set of the two pellet pairs, each group's
# verification under it.
"$repose" study "${args[@]}" --no-speed-study --consistent --out "$dir/consistent" > "$dir/log"
jq -e '.consistent.passes >= 2 and (.consistent.set | length) == 2 and
  all(.groups[]; .verification.n >= 2 and (.under | length) == 1)' \
  "$dir/consistent/calibration/calibration.json" > /dev/null || fail "study --consistent: calibration.json"
[ -s "$dir/consistent/calibration/set.toml" ] || fail "study --consistent: no set.toml"
jq -e '.consistent == true' "$dir/consistent/study.json" > /dev/null || fail "study.json lacks consistent"
echo "study: ok"
