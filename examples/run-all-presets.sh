#!/usr/bin/env bash
# Runs every built-in preset at full size with replicates and prints the markdown table of
# docs/results.md: per group the headline angle (mean over the replicates with its 95 %
# interval and seed-to-seed std), the study's four-direction mean, the silhouettes' angle,
# the mean pile height, settled fill height, simulated and wall seconds of one run, and the
# lab angle (`repose study-data`).
#
# usage: examples/run-all-presets.sh [OUT_DIR] [REPLICATES] [EXTRA RUN ARGUMENTS...]
#   OUT_DIR      default runs/presets-<timestamp>; finished presets are kept (resumable)
#   REPLICATES   default 10 (one-thread jobs filling the cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/presets-$(date +%Y%m%d-%H%M%S)}
replicates=${2:-10}
shift $(( $# > 2 ? 2 : $# )) || true
repose=${REPOSE:-build/repose}
mkdir -p "$out"
study=$("$repose" study-data --json)
echo "| group | particles (+ base) | angle (deg) [95 %] | seed std | four directions | silhouettes [95 %] | pile height (m) | settled fill (m) | simulated (s) | wall (s) | lab angle (deg) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for preset in $("$repose" presets | awk '{print $1}'); do
  dir="$out/$preset"
  if [ ! -f "$dir/result.json" ]; then
    "$repose" run "$preset" --replicates "$replicates" --out "$dir" --quiet "$@" > "$dir.log" 2>&1 ||
      { echo "run-all-presets: $preset failed:" >&2; cat "$dir.log" >&2; exit 1; }
  fi
  lab=$(jq -r --arg g "$preset" '.groups[$g].lab_angle' <<< "$study")
  # Means over the replicates of the per-run figures.
  per_run=$(jq -s -r '
    def mean(f): (map(f) | add / length);
    [mean(.particles), mean(.base_particles), mean(.angle.four_directions), mean(.pile.height),
     mean(.pile.settled_height), mean(.simulated_seconds), mean(.wall_seconds)]
    | map(tostring) | join(" ")' "$dir"/replicates/*/result.json)
  read -r parts base four height settled sim wall <<< "$per_run"
  jq -r '[.angle.mean, .angle.ci95[0], .angle.ci95[1], .angle.seed_std, .image.angle.mean,
          .image.angle.ci95[0], .image.angle.ci95[1]] | map(tostring) | join(" ")' \
    "$dir/result.json" | awk -v g="$preset" -v lab="$lab" -v parts="$parts" -v base="$base" \
    -v four="$four" -v h="$height" -v s="$settled" -v sim="$sim" -v wall="$wall" '{
      printf "| %s | %d (+%d) | %.2f [%.2f, %.2f] | %.2f | %.2f | %.2f [%.2f, %.2f] | %.4f | %.4f | %.2f | %.1f | %s |\n",
        g, parts, base, $1, $2, $3, $4, four, $5, $6, $7, h, s, sim, wall, lab }'
done
