#!/usr/bin/env bash
# The container choice of docs/geometry.md: candidate containers for P-Steel (2000 pellets
# of 10 mm), each run with replicates at 0.4 m/s (flow, scatter, cost), at the corners of
# the study's friction grid (response, range), and the last two over 0.2-0.7 m/s.
#
# usage: examples/container-study.sh OUT_DIR [STAGE...]
#   stages: screen (10 replicates per candidate at the preset friction), grid (the four
#   corners of the pellet-steel grid, 3 replicates each), speed CANDIDATE... (0.2-0.7 m/s,
#   10 replicates per speed), groups CANDIDATE (every preset, its container scaled to its
#   sample, at the lowest and highest corner of its varied pair's grid, 2 replicates each),
#   counts CANDIDATE (P-P with 2000 pellets, P-Steel with 2000, 5000 and 10000, the
#   container scaled, 10 replicates). A stage with candidates is the last one given.
#   Default: screen grid. Resumable: finished folders are kept.
# Then `repose measure` can re-measure any replicate's final.csv; the summary is printed by
# examples/container-summary.sh OUT_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: examples/container-study.sh OUT_DIR [STAGE...]}
shift
stages=("$@")
[ ${#stages[@]} -eq 0 ] && stages=(screen grid)
repose=${REPOSE:-build/repose}

# Candidate | --set overrides: cylinders named by their inner diameter in mm, whose 2000
# pellets settle 1.0-1.9 radii deep (measured: pile.settled_height), the squat cylinder of
# the earlier presets, and a funnel.
declare -A container=(
  [cyl-178]="container.kind=cylinder container.inner_diameter=0.178 container.height=0.14"
  [cyl-164]="container.kind=cylinder container.inner_diameter=0.164 container.height=0.14"
  [cyl-153]="container.kind=cylinder container.inner_diameter=0.153 container.height=0.15"
  [cyl-144]="container.kind=cylinder container.inner_diameter=0.144 container.height=0.16"
  [squat]="container.kind=cylinder container.inner_diameter=0.20 container.height=0.15"
  [funnel]="container.kind=funnel container.top_diameter=0.25 container.outlet_diameter=0.06 container.cone_height=0.15"
)
order=(cyl-178 cyl-164 cyl-153 cyl-144 squat funnel)
corners=("0.1 0.05" "0.1 0.55" "0.6 0.05" "0.6 0.55")  # pellet-steel mu_s mu_r

# The inner diameter of a cylinder candidate scaled from 2000 pellets of 10 mm to COUNT
# particles of DIAMETER (m), so that the settled fill stands as many radii deep.
scaled_diameter() {  # CANDIDATE COUNT DIAMETER
  local d0=${1#cyl-}
  awk -v d0="$d0" -v n="$2" -v d="$3" 'BEGIN { printf "%.4f", d0 / 1000 * (n * d^3 / (2000 * 0.01^3))^(1/3) }'
}
scaled_cylinder() {  # CANDIDATE COUNT DIAMETER
  local D
  D=$(scaled_diameter "$@")
  echo "container.kind=cylinder container.inner_diameter=$D container.height=$(awk -v D="$D" 'BEGIN { printf "%.3f", 0.85 * D }')"
}

run() {  # DIR REPLICATES SETS... ; the preset is $preset (default P-Steel)
  local dir=$1 n=$2
  shift 2
  [ -f "$dir/result.json" ] && return 0
  mkdir -p "$(dirname "$dir")"
  local sets=()
  for kv in "$@" output.vtk=false; do sets+=(--set "$kv"); done
  "$repose" run "${preset:-P-Steel}" --replicates "$n" "${sets[@]}" --out "$dir" --quiet > "$dir.log" 2>&1 ||
    { echo "failed: $dir (see $dir.log)"; return 0; }
  echo "done: $dir"
}

mkdir -p "$out"
while [ ${#stages[@]} -gt 0 ]; do
  stage=${stages[0]}
  stages=("${stages[@]:1}")
  case $stage in
  screen)
    for c in "${order[@]}"; do run "$out/screen/$c" 10 ${container[$c]}; done ;;
  grid)
    for c in "${order[@]}"; do
      for corner in "${corners[@]}"; do
        set -- $corner
        run "$out/grid/$c/mus$1-mur$2" 3 ${container[$c]} \
          pairs.pellet-steel.mu_s=$1 pairs.pellet-steel.mu_r=$2
      done
    done ;;
  speed)
    for c in "${stages[@]}"; do
      for v in 0.2 0.3 0.4 0.5 0.6 0.7; do
        run "$out/speed/$c/v$v" 10 ${container[$c]} protocol.lift_speed=$v
      done
    done
    stages=() ;;
  groups)
    c=${stages[0]}
    # preset | varied pair | sample count and diameter (m)
    for g in "P-Steel pellet-steel 2000 0.010" "P-P pellet-pellet 2000 0.010" \
      "P-C pellet-coke 2000 0.010" "S-S sinter-sinter 3000 0.008" \
      "S-Steel sinter-steel 3000 0.008" "C-C coke-coke 1750 0.013" \
      "C-Steel coke-steel 1750 0.013"; do
      set -- $g
      for corner in "0.1 0.05" "0.6 0.55"; do
        read -r mus mur <<< "$corner"
        preset=$1 run "$out/groups/$c/$1/mus$mus-mur$mur" 2 $(scaled_cylinder "$c" "$3" "$4") \
          "pairs.$2.mu_s=$mus" "pairs.$2.mu_r=$mur"
      done
    done
    stages=() ;;
  counts)
    c=${stages[0]}
    for pn in P-P-2000 P-Steel-2000 P-Steel-5000 P-Steel-10000; do
      p=${pn%-*} n=${pn##*-}
      preset=$p run "$out/counts/$c/$pn" 10 $(scaled_cylinder "$c" "$n" 0.010) sample.count=$n
    done
    stages=() ;;
  *) echo "unknown stage '$stage' (screen, grid, speed, groups, counts)" >&2; exit 2 ;;
  esac
done
