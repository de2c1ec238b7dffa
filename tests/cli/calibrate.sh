#!/usr/bin/env bash
# `repose calibrate` as a user calls it, end to end on a small pile: bad input exits 2 before
# any run and leaves no folder; a 2 x 2 sweep and a calibration from it write calibration.json
# (target, chosen, verification, candidates with their rules, region, simulations) and the
# report; the same command again runs nothing more; another calibration into the folder is
# refused; --report writes the report again from the folder alone; with a lab photo.json the
# bell rule is checked; the adaptive design keeps to its budget and picks the same runs
# whatever --jobs is; a larger budget into the same folder goes on from its runs.
# Usage: calibrate.sh REPOSE SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/expect_refused.sh"
repose=$1
src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
tiny=(--set sample.count=150 --set container.inner_diameter=0.08 --set protocol.final_time=0.3
  --set output.vtk=false)
fail() { echo "$1"; [ -f "$dir/log" ] && cat "$dir/log"; exit 1; }

"$repose" sweep P-Steel --mu-s 0.2:0.5:0.3 --mu-r 0.1:0.4:0.3 --replicates 2 "${tiny[@]}" \
  --jobs 2 --quiet --out "$dir/sweep" > /dev/null
"$repose" sweep P-Steel --mu-s 0.2:0.5:0.3 "${tiny[@]}" --jobs 2 --quiet --out "$dir/one-key" > /dev/null

expect_refused() {  # NAME FRAGMENT ARGS...
  expect_refused_run "$1" "$2" "$repose" calibrate "${@:3}"
}
expect_refused target-high "--target" P-Steel --target 95 --from "$dir/sweep"
expect_refused target-zero "--target" P-Steel --target 0 --from "$dir/sweep"
expect_refused tolerance "--tolerance" P-Steel --tolerance 0 --from "$dir/sweep"
expect_refused small-budget "--budget" P-Steel --budget 5 "${tiny[@]}"
expect_refused from-and-budget "--budget" P-Steel --from "$dir/sweep" --budget 40
expect_refused no-sweep "--from" P-Steel --from "$dir/missing"
expect_refused one-key-sweep "mu_r" P-Steel --from "$dir/one-key"
expect_refused replicates "--replicates" P-Steel --from "$dir/sweep" --replicates 1
expect_refused batch-zero "--batch 0" P-Steel --batch 0 "${tiny[@]}"
expect_refused batch-from "--batch" P-Steel --from "$dir/sweep" --batch 4
expect_refused all-and-target "--target" --all --target 30
echo '{"angle": 30}' > "$dir/lab.json"
expect_refused lab-fields "lab.json" P-Steel --from "$dir/sweep" --lab "$dir/lab.json"
expect_refused photo-and-lab "--photo and --lab" P-Steel --from "$dir/sweep" --lab "$dir/lab.json" \
  --photo "$src/docs/image/lab-pile.jpg" --mm-per-px 0.7

# From the sweep: 8 runs fitted, 3 fresh replicates at the choice.
"$repose" calibrate P-Steel --target 15 --from "$dir/sweep" --replicates 3 --jobs 2 \
  --out "$dir/cal" > "$dir/log"
c=$dir/cal/calibration.json
for f in calibration.json calibrate.json report.md surface.dat surface.gp surface-sd.gp region.dat \
  iso-target.dat chosen.dat; do
  [ -s "$dir/cal/$f" ] || fail "calibrate: missing $f"
done
jq -e '.target.angle == 15 and (.target.sd | type) == "number"' "$c" > /dev/null || fail "target"
jq -e '(.chosen.mu_s | type) == "number" and (.chosen.mu_r | type) == "number"' "$c" > /dev/null ||
  fail "chosen"
# Three replicates first; the tiny pile's seed scatter asks for a second stage, said in the log.
jq -e '.verification.n >= 3 and (.verification.values | length) == .verification.n and
  .verification.seeds == [range(1001; 1001 + .verification.n)] and
  (.verification.sem | type) == "number" and (.verification.mean | type) == "number"' "$c" \
  > /dev/null || fail "verification"
replicates=$(jq .verification.n "$c")
[ "$replicates" -gt 3 ] || fail "no second stage at a scatter of $(jq .verification.seed_std "$c") deg"
grep -q "asks for $replicates replicates in all" "$dir/log" || fail "the second stage is not in the log"
jq -e '(.candidates | length) > 0 and all(.candidates[]; (.rules.a | type) == "boolean" and
  (.angle | type) == "number" and (.angle_sd | type) == "number")' "$c" > /dev/null ||
  fail "candidates"
jq -e '(.region | length) > 0 and .simulations == 8 + .verification.n and .wall_seconds >= 0' \
  "$c" > /dev/null ||
  fail "region, simulations or wall_seconds"
# The chosen pair obeys rule a and lies in the region of consistent pairs.
jq -e '.chosen.mu_s > .chosen.mu_r' "$c" > /dev/null || fail "the choice breaks rule a"
[ "$(find "$dir/cal/verification" -name result.json | wc -l)" -eq "$replicates" ] ||
  fail "verification runs"

# The same command again: nothing runs, the same answer.
cp "$c" "$dir/first.json"
"$repose" calibrate P-Steel --target 15 --from "$dir/sweep" --replicates 3 --jobs 2 \
  --out "$dir/cal" > "$dir/log"
jq -e '.verification.values' "$c" > "$dir/v2"
jq -e '.verification.values' "$dir/first.json" > "$dir/v1"
cmp -s "$dir/v1" "$dir/v2" || fail "a rerun changed the verification"
grep -q "seed 1001: ok" "$dir/log" && fail "a rerun ran again"
cp "$c" "$dir/first.json"

# Another calibration into the same folder is refused, and the folder is left as it was.
set +e
"$repose" calibrate P-Steel --target 16 --from "$dir/sweep" --replicates 3 --out "$dir/cal" \
  > /dev/null 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -qF "different calibration" "$dir/err" || fail "another definition not refused"
cmp -s "$c" "$dir/first.json" || fail "a refused calibration changed calibration.json"

# The report again from the folder alone.
rm "$dir/cal/report.md" "$dir/cal/surface.dat"
"$repose" calibrate --report "$dir/cal" > /dev/null
[ -s "$dir/cal/report.md" ] && [ -s "$dir/cal/surface.dat" ] || fail "--report wrote no report"
grep -q "Identifiability" "$dir/cal/report.md" || fail "report lacks the identifiability section"

# With a lab contour of the small pile's size (bell a 26 mm, c 39 mm): rule c is checked for
# every candidate, and the verified choice's bell is drawn against the lab's.
echo '{"gaussian": {"a": 26, "c": 39}, "angle": {"mean": 15, "gaussian": {"mean": 22.0}}}' \
  > "$dir/small-lab.json"
"$repose" calibrate P-Steel --target 15 --from "$dir/sweep" --replicates 2 --jobs 2 \
  --lab "$dir/small-lab.json" --out "$dir/cal-lab" > /dev/null
jq -e 'all(.candidates[]; (.rules.c | type) == "boolean") and .chosen.rules.c == true and
  .lab_bell.a_mm == 26' "$dir/cal-lab/calibration.json" > /dev/null || fail "rule c with --lab"
[ -s "$dir/cal-lab/compare.png" ] && [ -s "$dir/cal-lab/compare.csv" ] &&
  grep -q "Contour against the lab" "$dir/cal-lab/report.md" || fail "no contour plot with --lab"
# The docs' lab photo is of a pile three times the size: no candidate passes rule c.
"$repose" photo "$src/docs/image/lab-pile.jpg" --mm-per-px 0.7 --out "$dir/lab" > /dev/null
"$repose" calibrate P-Steel --target 15 --from "$dir/sweep" --replicates 2 --jobs 2 \
  --lab "$dir/lab/photo.json" --out "$dir/cal-big" > /dev/null || true
jq -e '(.candidates | length) > 0 and all(.candidates[]; .rules.c == false) and
  (.chosen | type) == "null"' "$dir/cal-big/calibration.json" > /dev/null ||
  fail "a lab pile three times the size passed rule c"

# Adaptive: the design, its replicates and the verification stay within the budget.
"$repose" calibrate P-Steel --target 15 --budget 17 --replicates 3 "${tiny[@]}" --jobs 2 \
  --out "$dir/adaptive" > "$dir/log"
jq -e '.simulations <= 17 and .mode == "adaptive" and .verification.n >= 3' \
  "$dir/adaptive/calibration.json" > /dev/null || fail "adaptive over budget"
# Each run's progress line names its place in the budget once, the last the runs used (the
# verification's second stage included).
places=$(grep -o "run [0-9]* of 17:" "$dir/log" | awk '{print $2}' | sort -n)
[ -z "$(uniq -d <<< "$places")" ] || fail "adaptive: a place in the budget named twice"
[ "$(tail -1 <<< "$places")" -eq "$(jq .simulations "$dir/adaptive/calibration.json")" ] ||
  fail "adaptive: the progress counts to $(tail -1 <<< "$places")"
runs=$(find "$dir/adaptive/cases" -name result.json | wc -l)
[ "$runs" -eq "$(jq .simulations "$dir/adaptive/calibration.json")" ] || fail "adaptive: $runs runs on disk"
# The design is the design's, not the machine's: one run at a time picks the same runs.
"$repose" calibrate P-Steel --target 15 --budget 17 --replicates 3 "${tiny[@]}" --jobs 1 \
  --out "$dir/adaptive-one-job" > "$dir/log"
listing() { (cd "$1/cases" && find . -name result.json | sort); }
[ "$(listing "$dir/adaptive")" = "$(listing "$dir/adaptive-one-job")" ] ||
  fail "adaptive: --jobs 1 ran other cases or seeds than --jobs 2"
cmp -s <(jq -S 'walk(if type == "object" then del(.wall_seconds, .source) else . end)' "$dir/adaptive/calibration.json") \
  <(jq -S 'walk(if type == "object" then del(.wall_seconds, .source) else . end)' "$dir/adaptive-one-job/calibration.json") ||
  fail "adaptive: --jobs 1 chose differently from --jobs 2"
# A larger budget (or more verification replicates) into the same folder goes on from every
# run it has: the runs already made stay as they were, and only new ones are added.
(cd "$dir/adaptive/cases" && find . -name result.json -exec md5sum {} + | sort) > "$dir/before.md5"
"$repose" calibrate P-Steel --target 15 --budget 21 --replicates 4 "${tiny[@]}" --jobs 2 \
  --out "$dir/adaptive" > "$dir/log" 2> "$dir/err"
grep -q "goes on with its 'budget' raised to 21, from the runs it has" "$dir/err" || fail "no word of the raised budget"
(cd "$dir/adaptive/cases" && find . -name result.json -exec md5sum {} + | sort) > "$dir/after.md5"
[ -z "$(comm -23 "$dir/before.md5" "$dir/after.md5")" ] || fail "a run of the first call changed or went"
grown=$(wc -l < "$dir/after.md5")
jq -e --argjson runs "$grown" '.simulations == $runs and .simulations <= 21 and .verification.n >= 4' \
  "$dir/adaptive/calibration.json" > /dev/null || fail "the grown calibration: $grown runs on disk"
jq -e '.budget == 21 and .replicates == 4' "$dir/adaptive/calibrate.json" > /dev/null ||
  fail "calibrate.json does not hold the raised budget"
# A smaller one is another calibration.
set +e
"$repose" calibrate P-Steel --target 15 --budget 18 --replicates 4 "${tiny[@]}" \
  --out "$dir/adaptive" > /dev/null 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "differs in 'budget'" "$dir/err" || fail "a smaller budget was taken ($rc)"
echo "calibrate: ok"
