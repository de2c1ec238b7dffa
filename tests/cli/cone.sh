#!/usr/bin/env bash
# `repose cone` as a user calls it: an angle out of range exits 2 and leaves nothing; a small
# draped cone writes final.csv, cone.json and profile.csv, and `repose measure` on its
# final.csv about the cone's axis from the plate gives the headline cone.json holds.
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

set +e
"$repose" cone --angle 70 --out "$dir/bad" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad angle: exit $rc, expected 2"; exit 1; }
grep -q "angle = 70" "$dir/err" || { echo "message does not name the angle:"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/bad" ] || { echo "bad input left a folder"; exit 1; }

"$repose" cone P-Steel --angle 30 --cone-height 3 --seed 1 --threads 1 --out "$dir/c" > "$dir/log"
for f in final.csv cone.json profile.csv; do
  [ -s "$dir/c/$f" ] || { echo "missing $f"; exit 1; }
done
jq -e '.true_angle == 30 and .cone_particles > 0 and .drape_particles > 0 and
  (.estimators | keys) == ["bell_inflection", "four_directions", "profile", "silhouettes_line",
  "surface_fit"] and (.drape.angle | type) == "number"' "$dir/c/cone.json" > /dev/null ||
  { echo "cone.json lacks fields"; exit 1; }
"$repose" measure "$dir/c/final.csv" --keep-frozen --base-z 0 --axis 0,0 --out "$dir/m" > "$dir/mlog"
want=$(jq -r '.estimators.profile.angle' "$dir/c/cone.json" | awk '{ printf "%.2f", $1 }')
grep -q "angle of repose $want " "$dir/mlog" ||
  { echo "measure does not give cone.json's $want:"; cat "$dir/mlog"; exit 1; }
echo "cone: ok ($want deg)"
