#!/usr/bin/env bash
# `repose photo` and `repose compare` as a user calls them: every kind of bad input (a
# missing, empty, non-image or truncated file, a picture without a pile, a scale that makes no
# sense, a bad threshold, an existing output folder) exits 2 with a message naming the file or
# flag and leaves nothing behind; good input writes every promised file.
# Usage: photo_errors.sh REPOSE SOURCE_DIR
set -euo pipefail
repose=$1
src=$2
photo="$src/docs/image/lab-pile.jpg"  # the docs example, a synthetic lab photo
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# expect_error NAME FRAGMENT ARGS...: exit code 2, FRAGMENT in the message, no output left.
expect_error() {
  local name=$1 fragment=$2
  shift 2
  set +e
  "$repose" "$@" --out "$dir/out-$name" > /dev/null 2> "$dir/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "$name: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
  grep -qF -- "$fragment" "$dir/err" || { echo "$name: message lacks '$fragment':"; cat "$dir/err"; exit 1; }
  [ ! -e "$dir/out-$name" ] && [ ! -e "$dir/out-$name.partial" ] || { echo "$name: left files"; exit 1; }
}

: > "$dir/empty.png"
echo "this is not a picture" > "$dir/text.png"
head -c 300 "$src/tests/cli/data/no-pile.png" > "$dir/truncated.png"
expect_error missing "$dir/nothing.png" photo "$dir/nothing.png" --mm-per-px 0.5
expect_error empty "empty" photo "$dir/empty.png" --mm-per-px 0.5
expect_error text "text.png': not a PNG, JPEG, TIFF or BMP picture" photo "$dir/text.png" --mm-per-px 0.5
expect_error truncated "truncated.png" photo "$dir/truncated.png" --mm-per-px 0.5
expect_error no-pile "no pile found" photo "$src/tests/cli/data/no-pile.png" --mm-per-px 0.5
expect_error no-scale "a scale is needed" photo "$photo"
expect_error zero-scale "--mm-per-px 0: outside the allowed range [0.001, 50]" \
  photo "$photo" --mm-per-px 0
expect_error huge-scale "outside the allowed range" photo "$photo" --mm-per-px 1e6
expect_error word-scale "--mm-per-px: expected" photo "$photo" --mm-per-px half
expect_error both-scales "not both" photo "$photo" --mm-per-px 0.5 --ref-width-mm 100 --ref-x 10,200
expect_error zero-grain "--particle-mm 0: expected a diameter in (0, 1000] mm" \
  photo "$photo" --mm-per-px 0.5 --particle-mm 0
expect_error word-grain "--particle-mm" photo "$photo" --mm-per-px 0.5 --particle-mm pellet
expect_error ref-alone "--ref-width-mm needs --ref-x" photo "$photo" --ref-width-mm 100
expect_error ref-same "at least 2 px apart" photo "$photo" --ref-width-mm 100 --ref-x 40,40
expect_error ref-outside "outside the picture" photo "$photo" --ref-width-mm 100 --ref-x 10,99999
expect_error ref-senseless "outside the allowed range" photo "$photo" --ref-width-mm 1e9 --ref-x 10,20
expect_error threshold "--threshold 300: outside the allowed range [0, 255]" \
  photo "$photo" --mm-per-px 0.5 --threshold 300
expect_error pile "--pile 'grey'" photo "$photo" --mm-per-px 0.5 --pile grey
expect_error base-row "base row" photo "$photo" --mm-per-px 0.5 --base-row 5000
# One good and one bad picture: nothing is written for the good one either.
expect_error mixed "text.png" photo "$photo" "$dir/text.png" --mm-per-px 0.5

# Good input: every file, every promised field.
"$repose" photo "$photo" --ref-width-mm 630 --ref-x 100,1000 --out "$dir/ok" > "$dir/log"
for f in photo.json contour.csv lab-pile-overlay.png; do
  [ -s "$dir/ok/$f" ] || { echo "photo: missing $f"; exit 1; }
done
for field in '"angle"' '"left"' '"right"' '"mean"' '"gaussian"' '"line"' '"se_a"' '"se_c"' \
             '"rms"' '"mm_per_px": 0.7' '"width"' '"height"' '"base_row"'; do
  grep -qF "$field" "$dir/ok/photo.json" || { echo "photo.json lacks $field"; exit 1; }
done
grep -q "angle of repose" "$dir/log" || { echo "photo printed no summary"; exit 1; }
set +e
"$repose" photo "$photo" --mm-per-px 0.7 --out "$dir/ok" > /dev/null 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "exists and is not empty" "$dir/err" && [ -s "$dir/ok/photo.json" ] ||
  { echo "existing output not protected (exit $rc)"; exit 1; }

# compare: a folder that is not a run, a run without the image measurement.
mkdir -p "$dir/not-a-run"
expect_error compare-no-run "result.json" compare "$dir/not-a-run" "$dir/ok/photo.json"
echo '{"angle": {"mean": 20}}' > "$dir/not-a-run/result.json"
expect_error compare-old-run "has no field image" compare "$dir/not-a-run" "$dir/ok/photo.json"
mkdir -p "$dir/broken-run"
echo '{"image": ' > "$dir/broken-run/result.json"
expect_error compare-bad-json "result.json: not valid JSON" compare "$dir/broken-run" "$dir/ok/photo.json"
echo "photo errors: ok"
