#!/usr/bin/env bash
# examples/own-material end to end on a small pile: the scenario runs, calibrate.sh calibrates
# it against the lab angle with its spread, and the pair it writes runs again as --set options.
# usage: own_material.sh REPOSE SOURCE_DIR
set -euo pipefail
repose=$1
src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
example="$src/examples/own-material"
small=(--set sample.count=200 --set protocol.final_time=0.5 --set protocol.settle_time=0.3)

"$repose" run "$example/beads.toml" "${small[@]}" --threads 1 --quiet --out "$dir/run" > /dev/null
jq -e '.scenario.base.kind == "plate" and .scenario.base.material == "aluminium"
  and .scenario.protocol.lift_speed == 0.05 and (.angle.mean | type) == "number"' \
  "$dir/run/result.json" > /dev/null || { echo "the example's run is not the scenario described"; exit 1; }

# The small pile stands lower than the lab's 24.5 deg (12-14 deg over the box), so it is
# calibrated against an angle it reaches; the pair calibrated is the bead-bead one (--pair).
TARGET=13 REPOSE=$repose bash "$example/calibrate.sh" "$dir/cal" "${small[@]}" --budget 13 \
  --replicates 2 --pair glass-glass --jobs 2 --quiet > "$dir/log" 2> "$dir/err"
grep -q "without --target-sd" "$dir/err" && { echo "the example's target has its sd: no warning wanted"; exit 1; }
grep -q "lift speed" "$dir/err" && { echo "no lab lift speed was given: no warning wanted"; exit 1; }
jq -e '.target.angle == 13 and .target.sd == 1.2 and .target.repeats == 8
  and .target.lift_speed == 0.05 and .varied_pair == "pairs.glass-glass"
  and (.identifiability.band.words | type) == "string"
  and ([.candidates[].rules.a] | all(. == null))' "$dir/cal/calibration.json" > /dev/null ||
  { echo "calibration.json does not hold the lab's target, the pair, the band, rule (a) off"; head -40 "$dir/cal/calibration.json"; exit 1; }
# Every design run set the bead-bead pair and left the bead-plate pair as the scenario has it.
for r in $(find "$dir/cal/cases" -name result.json); do
  case=$(basename "$(dirname "$(dirname "$r")")")
  jq -e --arg c "$case" '($c | ltrimstr("s") | split("-r") | map(tonumber)) as $pair
    | ((.scenario.pairs["glass-glass"].mu_s - $pair[0]) | fabs) < 1e-4
    and ((.scenario.pairs["glass-glass"].mu_r - $pair[1]) | fabs) < 1e-4
    and .scenario.pairs["glass-aluminium"].mu_s == 0.3' "$r" > /dev/null ||
    { echo "$r: not a bead-bead case"; exit 1; }
done
head -1 "$dir/cal/report.md" | grep -q "^# Calibration" && sed -n 3p "$dir/cal/report.md" | grep -q "glass–glass" ||
  { echo "report.md does not start with the answer"; head -5 "$dir/cal/report.md"; exit 1; }
toml="$dir/cal/calibrated.toml"
[ -s "$toml" ] || { echo "no calibrated.toml"; exit 1; }
if jq -e '(.chosen | type) == "object"' "$dir/cal/calibration.json" > /dev/null; then
  grep -qx '\[pairs.glass-glass\]' "$toml" || { echo "calibrated.toml lacks the pair's table"; cat "$toml"; exit 1; }
  mu_s=$(sed -n 's/^mu_s = //p' "$toml")
  mu_r=$(sed -n 's/^mu_r = //p' "$toml")
  [ "$mu_s" = "$(jq .chosen.mu_s "$dir/cal/calibration.json")" ] || { echo "mu_s is not the chosen one"; exit 1; }
  # The pasted table runs: beads.toml with its glass-glass table replaced by calibrated.toml.
  awk '/^\[pairs.glass-glass\]/ { skip = 1; next } /^\[/ { skip = 0 } !skip' \
    "$example/beads.toml" > "$dir/next.toml"
  cat "$toml" >> "$dir/next.toml"
  "$repose" run "$dir/next.toml" "${small[@]}" --threads 1 --quiet --out "$dir/next" > /dev/null
  jq -e ".scenario.pairs[\"glass-glass\"].mu_s == $mu_s" "$dir/next/result.json" > /dev/null ||
    { echo "the next run does not hold the calibrated pair"; jq .scenario.pairs "$dir/next/result.json"; exit 1; }
else
  grep -q "^# no pair" "$toml" || { echo "calibrated.toml says nothing of the missing pair"; exit 1; }
fi
echo "own material: ok"
