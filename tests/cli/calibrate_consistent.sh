#!/usr/bin/env bash
# `repose calibrate --all --consistent` on a small pile and the two pellet groups: bad input
# exits 2 and creates nothing; the set, each group's verification under it (the other pair at
# the set's value), set.toml and the groups' scenarios with it; every run on disk counted; the
# same command again runs nothing and gives the same answer.
# Usage: calibrate_consistent.sh REPOSE
set -euo pipefail
source "$(dirname "$0")/expect_refused.sh"
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
tiny=(--set sample.count=150 --set container.inner_diameter=0.08 --set protocol.final_time=0.3
  --set output.vtk=false)
args=(--all --groups P-P,P-Steel --consistent --passes 3 --budget 14 --replicates 2 --jobs 2
  "${tiny[@]}")
fail() { echo "$1"; [ -f "$dir/log" ] && tail -40 "$dir/log"; exit 1; }

expect_refused() {  # NAME FRAGMENT ARGS...
  expect_refused_run "$1" "$2" "$repose" calibrate "${@:3}"
}
expect_refused one-scenario "--consistent: one set of pairs for several groups; give --all" \
  P-Steel --consistent --target 17
expect_refused one-group "--groups names 1 (give two or more)" --all --groups P-P --consistent
expect_refused passes "--passes 1: allowed whole numbers in [2, 20]" --all --consistent --passes 1
expect_refused passes-alone "--passes: the passes of a consistent calibration; give --consistent" \
  --all --passes 3

"$repose" calibrate "${args[@]}" --out "$dir/c" > "$dir/log"
for f in calibration.json report.md set.toml scenarios/P-P.toml scenarios/P-Steel.toml \
  P-P/group-by-group.json P-Steel/calibration.json P-Steel/report.md; do
  [ -s "$dir/c/$f" ] || fail "missing $f"
done
cal=$dir/c/calibration.json
jq -e '.consistent.passes >= 2 and .consistent.passes <= 3 and (.consistent.set | length) == 2
  and (.consistent.steps | map(select(.pass == 1)) | length) == 2' "$cal" > /dev/null ||
  fail "calibration.json: no consistent set of two pairs after 2-3 passes"
# Each group's chosen pair is the set's, and its verification ran with the other group's pair
# at the set's value.
jq -e '(.consistent.set | map({(.pair): [.mu_s, .mu_r]}) | add) as $set |
  all(.groups[]; .chosen.mu_s == $set[.varied_pair[6:]][0] and .chosen.mu_r == $set[.varied_pair[6:]][1]
    and .verification.n >= 2 and (.under | to_entries | length) == 1
    and all(.under | to_entries[]; .value == $set[.key]))' "$cal" > /dev/null ||
  fail "a group's choice or verification is not of the set"
jq -e 'all(.consistent.set[]; .group_by_group.mu_s != null and .verification.n >= 2)' "$cal" \
  > /dev/null || fail "the set lacks the group-by-group answer or the verification"
runs=$(find "$dir/c" -name result.json | wc -l)
[ "$runs" -eq "$(jq .consistent.simulations "$cal")" ] || fail "$runs runs on disk, not the count"
grep -q "## One consistent set" "$dir/c/report.md" || fail "report.md lacks the set"

# The scenario written for P-Steel runs with the set's pellet-pellet pair.
pp=$(jq -c '.consistent.set[] | select(.pair == "pellet-pellet") | [.mu_s, .mu_r]' "$cal")
"$repose" run "$dir/c/scenarios/P-Steel.toml" "${tiny[@]}" --out "$dir/run" > /dev/null
jq -e --argjson pp "$pp" '[.scenario.pairs["pellet-pellet"].mu_s, .scenario.pairs["pellet-pellet"].mu_r] == $pp' \
  "$dir/run/result.json" > /dev/null || fail "scenarios/P-Steel.toml lacks the set's pellet-pellet"

# The same command again: nothing runs, the same answer.
find "$dir/c" -name result.json -exec md5sum {} + | sort > "$dir/runs.md5"
cp "$cal" "$dir/first.json"
"$repose" calibrate "${args[@]}" --out "$dir/c" > "$dir/log2"
md5sum -c --quiet "$dir/runs.md5" || fail "a rerun changed a finished run"
[ "$(find "$dir/c" -name result.json | wc -l)" -eq "$runs" ] || fail "a rerun added runs"
strip='walk(if type == "object" then del(.wall_seconds, .source) else . end)'
cmp -s <(jq -S "$strip" "$dir/first.json") <(jq -S "$strip" "$cal") ||
  fail "a rerun gave another answer"
echo "calibrate_consistent: ok"
