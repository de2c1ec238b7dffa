#!/usr/bin/env bash
# The container study of docs/geometry.md: P-Steel (2000 pellets) at two friction settings,
# angle against lift speed for several candidate containers, with `repose speed-study`.
#
# usage: examples/geometry-study.sh [OUT_DIR] [SPEEDS] [SEEDS] [CONTAINERS...]
#   OUT_DIR     default runs/geometry-<timestamp>
#   SPEEDS      default 0.1,0.2,0.4,0.7 (m/s)
#   SEEDS       default 2
#   CONTAINERS  names from the list below (default: all)
# Runs go two at a time (one thread each: --jobs 0); the whole default study is about 80
# runs. Prints a markdown table (container x speed: mean angle over the seeds, and the
# spread over 0.2-0.7 m/s) and writes OUT_DIR/geometry.csv and a plot OUT_DIR/geometry.png/.svg.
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
csv="$out/geometry.csv"
echo "friction,container,speed,runs,angle_mean,angle_std" > "$csv"
for f in study low; do
  for c in "${order[@]}"; do
    dir="$out/$f-$c"
    if [ ! -f "$dir/speed-mean.csv" ]; then  # resumable: a finished study is kept
      sets=()
      for kv in ${container[$c]} ${friction[$f]}; do sets+=(--set "$kv"); done
      "$repose" speed-study P-Steel --speeds "$speeds" --seeds "$seeds" "${sets[@]}" \
        --set output.vtk=false --out "$dir" --quiet > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
    fi
    tail -n +2 "$dir/speed-mean.csv" | awk -F, -v f="$f" -v c="$c" '{ print f "," c "," $1 "," $2 "," $3 "," $4 }' >> "$csv"
  done
done

# Markdown: one row per friction setting and container.
echo "| friction | container | $(echo "$speeds" | sed 's/,/ m\/s | /g') m/s | spread 0.2-0.7 (deg) |"
echo "|---|---|$(echo "$speeds" | sed 's/[^,]*/---/g; s/,/|/g')|---|"
awk -F, 'NR > 1 {
    key = $1 " | " $2
    if (!(key in seen)) { seen[key] = 1; keys[++n] = key }
    cell[key] = cell[key] sprintf(" %.2f +- %.2f |", $5, $6)
    if ($3 >= 0.2 - 1e-9 && $3 <= 0.7 + 1e-9) {
      if (!(key in lo) || $5 < lo[key]) lo[key] = $5
      if (!(key in hi) || $5 > hi[key]) hi[key] = $5
    }
  }
  END { for (i = 1; i <= n; ++i) printf "| %s |%s %.2f |\n", keys[i], cell[keys[i]], hi[keys[i]] - lo[keys[i]] }' "$csv"

# One panel per friction setting, one line per container.
{
  echo "set datafile separator ','"
  echo "set xlabel 'lift speed (m/s)'; set ylabel 'angle of repose (deg)'; set grid"
  echo "set key outside right"
  echo "set multiplot layout 1,2"
  for f in study low; do
    t="P-Steel, pellet-steel ${friction[$f]//pairs.pellet-steel./}"
    echo "set title '$t' noenhanced"
    plot="plot"
    for c in "${order[@]}"; do
      plot="$plot '< grep \"^$f,$c,\" geometry.csv' using 3:5:6 with yerrorlines lw 2 title '$c',"
    done
    echo "${plot%,}"
  done
  echo "unset multiplot"
} > "$out/geometry.gp"
if command -v gnuplot >/dev/null; then
  (cd "$out" && gnuplot -e "set terminal pngcairo size 1400,550 font 'sans,11'; set output 'geometry.png'" geometry.gp \
     && gnuplot -e "set terminal svg size 1400,550 font 'sans,11'; set output 'geometry.svg'" geometry.gp)
fi
echo "wrote $csv, $out/geometry.gp$( [ -f "$out/geometry.png" ] && echo ', geometry.png, geometry.svg')"
