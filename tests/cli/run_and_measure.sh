#!/usr/bin/env bash
# End-to-end check of `repose run` and `repose measure` as a user calls them: bad input
# exits 2 and leaves nothing behind; a small run writes every result file; an existing
# result folder is never overwritten; measure reads the run's final.csv.
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

set +e
"$repose" run P-Steel --set sample.count=-1 --out "$dir/bad" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad input: exit $rc, expected 2"; exit 1; }
grep -q "sample.count" "$dir/err" || { echo "message does not name the key:"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/bad" ] && [ ! -e "$dir/bad.partial" ] || { echo "bad input left files"; exit 1; }

"$repose" run P-Steel --set sample.count=150 --set container.inner_diameter=0.08 --threads 1 --quiet --out "$dir/ok" > "$dir/log"
for f in result.json profile.csv final.csv particles.pvd walls.pvd particles_00000.vtp; do
  [ -s "$dir/ok/$f" ] || { echo "missing $f"; exit 1; }
done
for field in '"mean"' '"std"' '"+x"' '"-y"' '"height"' '"base_radius"' '"phases"' \
             '"particle_steps_per_second"' '"scenario"' '"warnings"'; do
  grep -q "$field" "$dir/ok/result.json" || { echo "result.json lacks $field"; exit 1; }
done
grep -q "mean" "$dir/log" || { echo "no summary printed"; exit 1; }
# The fill before the lift stands above the final pile of this narrow tube (it flows out).
jq -e '.pile.settled_height > .pile.height and (.angle.sem | type) == "number" and
       (.angle.four_directions | type) == "number" and .method.flank == "ruler"' \
  "$dir/ok/result.json" > /dev/null || { echo "result.json: settled height, sem or flank wrong"; exit 1; }

set +e
"$repose" run P-Steel --set sample.count=150 --set container.inner_diameter=0.08 --out "$dir/ok" 2> "$dir/err2"
rc=$?
set -e
[ "$rc" -eq 2 ] && [ -s "$dir/ok/result.json" ] || { echo "existing output not protected"; exit 1; }

"$repose" measure "$dir/ok/final.csv" --axis 0,0 --out "$dir/m" > /dev/null
[ -s "$dir/m/measure.json" ] && [ -s "$dir/m/profile.csv" ] || { echo "measure wrote nothing"; exit 1; }
# The same rule, flank and directions give the run's own angle back.
jq -e --slurpfile run "$dir/ok/result.json" '(.angle.mean - $run[0].angle.mean) | fabs < 1e-9' \
  "$dir/m/measure.json" > /dev/null || { echo "measure and run disagree on the angle"; exit 1; }
"$repose" measure "$dir/ok/final.csv" --flank band --four-directions --out "$dir/m4" > /dev/null
jq -e '.method.flank == "band" and (.angle.directions | length) == 4' "$dir/m4/measure.json" \
  > /dev/null || { echo "measure --flank band --four-directions not applied"; exit 1; }
set +e
"$repose" measure "$dir/ok/final.csv" --flank ruler2 --out "$dir/m5" 2> "$dir/err3"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "ruler or band" "$dir/err3" || { echo "bad --flank: exit $rc"; exit 1; }
echo "run and measure: ok"
