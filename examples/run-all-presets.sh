#!/usr/bin/env bash
# Runs every built-in preset once at full size and prints a markdown table of the results
# (the table of docs/results.md, which adds each run's silhouette angle from its result.json
# and the lab angle). Usage: examples/run-all-presets.sh [OUT_DIR] [THREADS]
# Extra arguments after THREADS are passed to every run (e.g. --set seed=2).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/presets-$(date +%Y%m%d-%H%M%S)}
threads=${2:-1}
shift $(( $# > 2 ? 2 : $# )) || true
repose=${REPOSE:-build/repose}
mkdir -p "$out"
echo "| group | particles (+ base) | mean angle (deg) | spread (std, deg) | +x / -x / +y / -y (deg) | pile height (m) | simulated (s) | wall (s) | particle-steps/s |"
echo "|---|---|---|---|---|---|---|---|---|"
for preset in $("$repose" presets | awk '{print $1}'); do
  "$repose" run "$preset" --out "$out/$preset" --threads "$threads" --quiet "$@" > "$out/$preset.log" 2>&1 ||
    { echo "run-all-presets: $preset failed:" >&2; cat "$out/$preset.log" >&2; exit 1; }
  # The summary lines of `repose run`: directions, then mean/height, then counts and times.
  awk -v g="$preset" '
    /^angle of repose/ { for (i = 1; i <= NF; ++i) if ($i ~ /^[+-][xy]$/) dirs = dirs (dirs ? " / " : "") $(i+1) }
    /^  mean/ { mean = $2; std = $4; height = $12 }
    /particles \(\+/ { parts = $1 " (+" substr($3, 3) ")"; sim = $7; wall = $10; rate = $13 }
    END { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", g, parts, mean, std, dirs, height, sim, wall, rate }
  ' "$out/$preset.log"
done
