#!/usr/bin/env bash
# Can the study's friction grid reach the lab angles? For each of the seven groups, runs the
# preset at the two corners of the grid of the varied pair (mu_s 0.1 / mu_r 0.05 and
# mu_s 0.6 / mu_r 0.55; the angle grows with both, so the corners bound what the grid gives)
# and prints the range beside the lab angle (lab angles: `repose study-data`, docs/study.md). Criterion 3 of the
# container choice in docs/geometry.md.
#
# usage: examples/grid-range.sh [OUT_DIR] [--set key=value]...   (two runs at a time)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/grid-range-$(date +%Y%m%d-%H%M%S)}
shift $(( $# > 0 ? 1 : 0 )) || true
repose=${REPOSE:-build/repose}
mkdir -p "$out"
# The groups, their varied pairs and lab angles, from the program's study data.
study=$("$repose" study-data --json)
declare -A pair lab
groups=(P-P S-S C-C P-C P-Steel S-Steel C-Steel)
for g in "${groups[@]}"; do
  pair[$g]=$(jq -r --arg g "$g" '.groups[$g].varied_pair' <<< "$study")
  lab[$g]=$(jq -r --arg g "$g" '.groups[$g].lab_angle' <<< "$study")
done
jobs=()
for g in "${groups[@]}"; do
  for corner in low high; do
    dir="$out/$g-$corner"
    [ -f "$dir/result.json" ] && continue  # resumable
    if [ $corner = low ]; then ms=0.1; mr=0.05; else ms=0.6; mr=0.55; fi
    "$repose" run "$g" --set "pairs.${pair[$g]}.mu_s=$ms" --set "pairs.${pair[$g]}.mu_r=$mr" \
      --set output.vtk=false --threads 1 --quiet --out "$dir" "$@" > "$dir.log" 2>&1 &
    jobs+=($!)
    if [ ${#jobs[@]} -ge 2 ]; then wait "${jobs[0]}"; jobs=("${jobs[@]:1}"); fi
  done
done
wait
echo "| group | varied pair | lab (deg) | grid low corner 0.1/0.05 (deg) | grid high corner 0.6/0.55 (deg) | lab inside |"
echo "|---|---|---|---|---|---|"
for g in "${groups[@]}"; do
  lo=$(jq -r '.angle.mean' "$out/$g-low/result.json"); hi=$(jq -r '.angle.mean' "$out/$g-high/result.json")
  inside=$(awk -v l="${lab[$g]}" -v a="$lo" -v b="$hi" 'BEGIN { print (l >= a && l <= b) ? "yes" : "no" }')
  printf "| %s | %s | %s | %.2f | %.2f | %s |\n" "$g" "${pair[$g]}" "${lab[$g]}" "$lo" "$hi" "$inside"
done
