#!/usr/bin/env bash
# The image measurement end to end: a small `repose run` writes the four silhouettes with
# their overlays and an `image` object in result.json; `repose compare` puts its bell beside
# the docs example photo's, from a photo.json and from the photo itself, and writes the plot.
# Usage: run_image_compare.sh REPOSE SOURCE_DIR
set -euo pipefail
repose=$1
src=$2
photo="$src/docs/image/lab-pile.jpg"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$repose" run P-Steel --set sample.count=150 --set container.inner_diameter=0.08 --threads 1 --quiet --out "$dir/run" > "$dir/log"
for d in +x -x +y -y; do
  for f in "silhouette-$d.png" "silhouette-$d-overlay.png"; do
    [ -s "$dir/run/$f" ] || { echo "run: missing $f"; exit 1; }
  done
done
for field in '"image"' '"directions"' '"gaussian"' '"left_dir"' '"gaussian_angle"'; do
  grep -qF "$field" "$dir/run/result.json" || { echo "result.json lacks $field"; exit 1; }
done
grep -q "image (silhouettes)" "$dir/log" || { echo "run printed no image angle"; exit 1; }

# The photo by the run's flank rule, with the run's 10 mm spheres as its grain size.
"$repose" photo "$photo" --mm-per-px 0.7 --particle-mm 10 --out "$dir/lab" > /dev/null
"$repose" compare "$dir/run" "$dir/lab/photo.json" --out "$dir/cmp" > "$dir/log2"
for f in compare.json compare.csv compare.gp compare.png compare.svg; do
  [ -s "$dir/cmp/$f" ] || { echo "compare: missing $f"; exit 1; }
done
for field in '"rms_difference_mm"' '"angle_difference"' '"band"' '"c_steep"' '"simulation"' '"lab"'; do
  grep -qF "$field" "$dir/cmp/compare.json" || { echo "compare.json lacks $field"; exit 1; }
done
grep -q "angle difference" "$dir/log2" || { echo "compare printed no summary"; exit 1; }
# From the photo directly (measured again, its overlay kept); default folder RUN_DIR/compare.
"$repose" compare "$dir/run" "$photo" --mm-per-px 0.7 > /dev/null
[ -s "$dir/run/compare/compare.png" ] && [ -s "$dir/run/compare/photo.json" ] &&
  [ -s "$dir/run/compare/lab-pile-overlay.png" ] || { echo "compare from photos: files missing"; exit 1; }
# Measured again inside compare, the photo takes the run's rule and mean diameter by itself:
# the same angles either way.
grep -q '"flank": "ruler"' "$dir/run/compare/photo.json" ||
  { echo "compare did not measure the photo by the run's flank rule"; exit 1; }
diff <(grep -F '"angle_difference"' "$dir/cmp/compare.json") \
     <(grep -F '"angle_difference"' "$dir/run/compare/compare.json") > /dev/null ||
  { echo "compare from photo.json and from the photo disagree"; exit 1; }
echo "run image and compare: ok"
