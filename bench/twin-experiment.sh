#!/usr/bin/env bash
# bench/twin-experiment.sh [--truth MU_S:MU_R] [--condition KEY=VALUE] [--seeds N]
#   [--tolerance T] [--jobs N] [--out DIR] [GROUP]
#
# A twin experiment of a calibration from two lab conditions: a known pair of the group's
# varied pair (default P-Steel, 0.30:0.10) makes the "lab", N fresh seeds (default 10, seeds
# 5001 on) under the scenario as shipped and under the condition (default
# protocol.lift_speed=0.1); the study's 6 x 6 x 3 sweeps run under both; then `repose
# calibrate` from the first lab angle alone and from both. The table (DIR/table-tolerance-T.md): each
# calibration's region in grid points and its extent in mu_s and mu_r, whether the truth lies
# in it, the chosen pair and its distance from the truth, and the verification. --tolerance
# (default 1, the study's) is the calibrations'; the twin's lab angles carry no reading error,
# so a tolerance near their standard error asks what the two angles pin down. Everything
# resumes: the same command with the same --out runs only what is missing (default
# runs/twin-GROUP-<time>).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
show_help_if_asked "$0" "${1:-}"
install_missing jq:jq
truth=0.30:0.10 condition=protocol.lift_speed=0.1 seeds=10 tolerance=1 jobs=2 out=
while [[ ${1:-} == --* ]]; do
  case $1 in
    --truth) truth=$2; shift 2 ;;
    --condition) condition=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --tolerance) tolerance=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
group=${1:-P-Steel}
case $group in
  P-P) pair=pellet-pellet ;; S-S) pair=sinter-sinter ;; C-C) pair=coke-coke ;;
  P-C) pair=pellet-coke ;; P-Steel) pair=pellet-steel ;; S-Steel) pair=sinter-steel ;;
  C-Steel) pair=coke-steel ;;
  *) echo "$group: give a study group" >&2; exit 2 ;;
esac
mu_s=${truth%:*} mu_r=${truth#*:}
repose=${REPOSE:-$here/../build/repose}
out=${out:-runs/twin-$group-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
grid=(--mu-s 0.1:0.6:0.1 --mu-r 0.05:0.55:0.1 --replicates 3 --jobs "$jobs" --quiet)
sets=(--set "pairs.$pair.mu_s=$mu_s" --set "pairs.$pair.mu_r=$mu_r")

"$repose" sweep "$group" "${grid[@]}" --out "$out/sweep-as-shipped"
"$repose" sweep "$group" --set "$condition" "${grid[@]}" --out "$out/sweep-condition"
lab() {  # FOLDER SETS...: the lab's seeds at the truth, once
  local folder=$1
  shift
  [[ -s $folder/result.json ]] ||
    "$repose" run "$group" "${sets[@]}" "$@" --set seed=5001 --replicates "$seeds" --jobs "$jobs" \
      --out "$folder" > "$folder.log"
}
lab "$out/lab-as-shipped"
lab "$out/lab-condition" --set "$condition"
angle() { jq -r ".angle.$2" "$1/result.json" | xargs printf '%.2f'; }
a1=$(angle "$out/lab-as-shipped" mean) s1=$(angle "$out/lab-as-shipped" seed_std)
a2=$(angle "$out/lab-condition" mean) s2=$(angle "$out/lab-condition" seed_std)
echo "lab at the truth ($truth): $a1 deg (sd $s1) as shipped, $a2 deg (sd $s2) under $condition"

one=$out/cal-one-tolerance-$tolerance both=$out/cal-both-tolerance-$tolerance
"$repose" calibrate "$group" --target "$a1" --target-sd "$s1" --target-repeats "$seeds" \
  --tolerance "$tolerance" --from "$out/sweep-as-shipped" --jobs "$jobs" --quiet --out "$one" \
  > "$one.log"
"$repose" calibrate "$group" --target "$a1" --target "$a2@$condition" --target-sd "$s1" \
  --target-sd "$s2" --target-repeats "$seeds" --tolerance "$tolerance" \
  --from "$out/sweep-as-shipped" --from "$out/sweep-condition" --jobs "$jobs" --quiet \
  --out "$both" > "$both.log"

row() {  # LABEL CALIBRATION_DIR
  jq -r --arg name "$1" --argjson s "$mu_s" --argjson r "$mu_r" '
    def f3: . * 1000 | round / 1000 | tostring;
    def f2: . * 100 | round / 100 | tostring;
    def near($a; $b): (($a - $b) | fabs) < 1e-6;
    (any(.region[]; near(.[0]; $s) and near(.[1]; $r))) as $inside |
    "| \($name) | \(.region | length) of \(.identifiability.grid_points) | " +
    "\(.identifiability.extent.mu_s[0] | f3)–\(.identifiability.extent.mu_s[1] | f3) | " +
    "\(.identifiability.extent.mu_r[0] | f3)–\(.identifiability.extent.mu_r[1] | f3) | " +
    "\(if $inside then "yes" else "no" end) | " +
    (if .chosen then "\(.chosen.mu_s | f3), \(.chosen.mu_r | f3) | " +
       "\((.chosen.mu_s - $s) | fabs | f3), \((.chosen.mu_r - $r) | fabs | f3)"
     else "none | –" end) + " | " +
    ([(.conditions // [{condition: "", verification: .verification}])[] |
      select(.verification) | .verification |
      "\(.mean | f2) [\(.ci95[0] | f2), \(.ci95[1] | f2)] (\(.n))"] | join("; ")) + " |"
  ' "$2/calibration.json"
}
{
  echo "Truth $group $pair mu_s $mu_s, mu_r $mu_r; lab of $seeds seeds: $a1° (sd $s1°) as"
  echo "shipped, $a2° (sd $s2°) under \`$condition\`; tolerance ±$tolerance°."
  echo
  echo "| calibrated from | region (grid points) | μs extent | μr extent | truth inside | chosen μs, μr | from the truth | verified [95 %] (n) |"
  echo "|---|---|---|---|---|---|---|---|"
  row "the angle as shipped" "$one"
  row "both angles" "$both"
  echo
  jq -r '"Joint region over the single one: \(.joint.shrink * 100 | round) % (" +
    "\(.joint.summary))."' "$both/calibration.json"
} > "$out/table-tolerance-$tolerance.md"
cat "$out/table-tolerance-$tolerance.md"
