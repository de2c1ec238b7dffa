#!/usr/bin/env bash
# Set-ups that cannot run are refused as input, before anything runs or is written: a funnel
# above the domain's top, a sample that cannot fit in its container or whose loose column
# would rise above the domain, diameters and densities out of their physical range, a frame
# interval below the time step; and `repose measure` names the option the user typed.
# Every case exits 2 with the source (file or --set), the key and the allowed range.
# Usage: bad_input.sh REPOSE
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

# expect_refused NAME ARGS... -- FRAGMENT...: exit 2, every FRAGMENT in stderr, no output folder.
expect_refused() {
  local name=$1
  shift
  local args=()
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  shift
  set +e
  "$repose" "${args[@]}" > out 2> err
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "$name: exit $rc, expected 2"; cat out err; exit 1; }
  for fragment in "$@"; do
    grep -qF -- "$fragment" err || { echo "$name: message lacks '$fragment':"; cat err; exit 1; }
  done
  [ ! -e out-dir ] && [ ! -e runs ] || { echo "$name: wrote an output folder"; exit 1; }
  ls -a | grep -q '^\.out-dir\.partial' && { echo "$name: left a staging folder"; exit 1; }
  return 0
}

funnel=(--set 'container.kind="funnel"' --set container.top_diameter=0.3
  --set container.outlet_diameter=0.05)

# The funnel's top above z = 10 m, each key named with its value, and the allowed sum.
expect_refused funnel-above-domain run P-Steel "${funnel[@]}" --set container.cone_height=4 \
  --set container.neck_height=3 --set container.outlet_gap=4 --out out-dir -- \
  "command line (--set container.outlet_gap=4)" \
  "'container.outlet_gap' = 4 m, 'container.neck_height' = 3 m and 'container.cone_height' = 4 m" \
  "above the simulation domain's top (10 m); allowed outlet_gap + neck_height + cone_height <= 10 m"

# The same from a file: the file is named.
repose_toml=funnel.toml
"$repose" presets --show P-Steel | sed '/^\[container\]/,/^\[base\]/{/^\[base\]/!d}' > "$repose_toml"
sed -i 's/^\[base\]/[container]\nkind = "funnel"\nmaterial = "steel"\ntop_diameter = 0.3\noutlet_diameter = 0.05\ncone_height = 2.0\nneck_height = 0.5\noutlet_gap = 8.0\n\n[base]/' "$repose_toml"
expect_refused funnel-above-domain-file run "$repose_toml" --out out-dir -- \
  "funnel.toml: keys 'container.outlet_gap' = 8 m" "put the funnel's top at 10.5 m"

# An over-filled tube: 2000 pellets of 10 mm (1.05e-3 m^3) in a 30 mm x 0.3 m tube.
expect_refused over-filled-tube run P-Steel --set container.inner_diameter=0.03 \
  --set container.height=0.3 --out out-dir -- \
  "'sample.count' = 2000 particles of 'sample.diameter' = 0.01 m" \
  "cannot fit in the container ('container.inner_diameter' = 0.03 m and 'container.height' = 0.3 m" \
  "densest random packing (0.64)"
# ... and by mass: the mass is named.
expect_refused over-filled-by-mass run P-Steel --set sample.count=0 --set sample.mass=5 \
  --out out-dir -- "'sample.mass' = 5 kg" "cannot fit in the container"
# A tall tube that holds its sample, but whose loose column (solid fraction 0.3, about 28 m)
# passes z = 10 m.
expect_refused column-above-domain run P-Steel --set container.inner_diameter=0.03 \
  --set container.height=9.9 --set sample.count=5000 --out out-dir -- \
  "the sample ('sample.count' = 5000 particles" "inserted loose (solid fraction 0.3)" \
  "'container.height' = 9.9 m" "above the simulation domain's top (10 m)"

# Diameters and densities out of their physical range.
expect_refused diameter-huge run P-Steel --set sample.diameter=2 --out out-dir -- \
  "key 'sample.diameter' = 2 is out of range; allowed [1e-5, 1] m"
expect_refused diameter-max-huge run P-Steel --set 'sample.distribution="uniform"' \
  --set sample.diameter_max=5 --out out-dir -- "key 'sample.diameter_max' = 5 is out of range"
expect_refused diameter-tiny run P-Steel --set sample.diameter=1e-7 --out out-dir -- \
  "key 'sample.diameter' = 1e-7 is out of range; allowed [1e-5, 1] m"
expect_refused density-huge run P-Steel --set materials.pellet.density=1e6 --out out-dir -- \
  "key 'materials.pellet.density' = 1e6 is out of range; allowed (0, 25000] kg/m^3"

# A frame interval below the step, fixed or automatic.
expect_refused vtk-interval run P-Steel --set output.vtk_interval=1e-9 --out out-dir -- \
  "key 'output.vtk_interval' = 1e-09 s is below the time step 1.5e-05 s ('time_step')" \
  "allowed 0 (the final frame only) or [1.5e-05, inf) s"
expect_refused vtk-interval-auto run P-Steel --set time_step='"auto"' \
  --set output.vtk_interval=1e-7 --out out-dir -- \
  "key 'output.vtk_interval' = 1e-07 s is below the time step" "(time_step \"auto\")"

# `repose measure` names the flag typed, with the range of the key it stands for.
printf 'x,y,z,radius\n0,0,0.005,0.005\n' > pile.csv
expect_refused measure-bin measure pile.csv --bin 1e-9 --out out-dir -- \
  "--bin 1e-9 is out of range; allowed [0.25, 5] diameters (as the scenario key 'measure.bin_width')"
expect_refused measure-slab measure pile.csv --slab 0 --out out-dir -- \
  "--slab 0 is out of range; allowed (0, inf) diameters"
expect_refused measure-window measure pile.csv --window -1 --out out-dir -- "--window -1"
if grep -q "slab_half_width\|bin_width" err; then echo "measure names a field, not the flag"; exit 1; fi

echo "bad input: every case refused with exit 2, nothing written"
