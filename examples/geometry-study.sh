#!/usr/bin/env bash
# The container study of docs/geometry.md: P-Steel (2000 pellets) at two friction settings,
# angle against lift speed for several candidate containers, with `repose speed-study`.
#
# usage: examples/geometry-study.sh [OUT_DIR] [SPEEDS] [SEEDS] [CONTAINERS...]
#   OUT_DIR     default runs/geometry-<timestamp>
#   SPEEDS      default 0.1,0.2,0.4,0.7 (m/s)
#   SEEDS       default 2
#   CONTAINERS  names from the list below (default: all)
# Runs go two at a time (one thread each: --jobs 0); the whole default study is 80 runs
# (25-50 minutes on 2 cores). Resumable: a finished container is kept and an interrupted
# one resumes in its folder (as speed-study does with the same command). Then
# examples/geometry-summary.sh prints the tables and draws the plot.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/geometry-$(date +%Y%m%d-%H%M%S)}
speeds=${2:-0.1,0.2,0.4,0.7}
seeds=${3:-2}
shift $(( $# > 3 ? 3 : $# )) || true
repose=${REPOSE:-build/repose}

# name | the --set overrides that make the container
declare -A container=(
  [tall-cylinder]="container.kind=cylinder container.inner_diameter=0.10 container.height=0.30"
  [medium-cylinder]="container.kind=cylinder container.inner_diameter=0.15 container.height=0.20"
  [squat-cylinder]="container.kind=cylinder container.inner_diameter=0.20 container.height=0.15"
  [wide-funnel]="container.kind=funnel container.top_diameter=0.25 container.outlet_diameter=0.06 container.cone_height=0.15"
  [neck-funnel]="container.kind=funnel container.top_diameter=0.20 container.outlet_diameter=0.08 container.cone_height=0.12 container.neck_height=0.03"
)
order=(tall-cylinder medium-cylinder squat-cylinder wide-funnel neck-funnel)
[ $# -gt 0 ] && order=("$@")
# name | pellet-steel friction (the pair P-Steel varies)
declare -A friction=(
  [study]="pairs.pellet-steel.mu_s=0.55 pairs.pellet-steel.mu_r=0.6"
  [low]="pairs.pellet-steel.mu_s=0.45 pairs.pellet-steel.mu_r=0.20"
)

mkdir -p "$out"
for f in study low; do
  for c in "${order[@]}"; do
    dir="$out/$f-$c"
    [ -f "$dir/speed-mean.csv" ] && continue  # resumable: a finished study is kept
    sets=()
    for kv in ${container[$c]} ${friction[$f]}; do sets+=(--set "$kv"); done
    "$repose" speed-study P-Steel --speeds "$speeds" --seeds "$seeds" "${sets[@]}" \
      --set output.vtk=false --out "$dir" --quiet > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
  done
done
examples/geometry-summary.sh "$out"
