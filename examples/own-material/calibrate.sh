#!/usr/bin/env bash
# The calibration of the glass beads against their lab angle, 24.5 deg with a standard
# deviation of 1.2 deg over 8 repeats, then the pair to paste into the next simulation.
#
# usage: examples/own-material/calibrate.sh [OUT_DIR] [more repose calibrate options]
#   e.g. examples/own-material/calibrate.sh runs/beads --jobs 2
#   REPOSE=…  the repose program (default build/repose)
#   TARGET=… TARGET_SD=… TARGET_REPEATS=…  the lab's figures (default 24.5, 1.2, 8)
#
# Writes OUT_DIR (default runs/beads-calibration) as `repose calibrate` does, and
# OUT_DIR/calibrated.toml: the calibrated pair's whole table, to replace the starting one
# in beads.toml (or to give as --set options); `--pair glass-glass` among the options
# calibrates the bead-bead pair. Stops with the calibration's own exit code.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repose=${REPOSE:-$here/../../build/repose}
out=${1:-runs/beads-calibration}
shift || true

"$repose" calibrate "$here/beads.toml" --target "${TARGET:-24.5}" --target-sd "${TARGET_SD:-1.2}" \
  --target-repeats "${TARGET_REPEATS:-8}" --out "$out" "$@"

# The pair's restitution, as the scenario had it: the table to paste is whole.
jq -r --slurpfile definition "$out/calibrate.json" '
  ($definition[0].resolved_scenarios[0].pairs[.varied_pair | ltrimstr("pairs.")]
    // ($definition[0].resolved_scenarios[0].pairs[.varied_pair | ltrimstr("pairs.")
         | split("-") | reverse | join("-")])) as $held |
  if (.chosen | type) != "object" and (.region | length) == 0 then
    "# no pair of \(.varied_pair) in the box reaches the lab angle: see report.md (calibrate"
    + " another pair, or widen the box)"
  elif (.chosen | type) != "object" then
    "# no pair passed the rules: see report.md, and calibrate again with a larger --budget"
  else
    "# calibrated against \(.target.angle) deg (sd \(.target.sd), \(.target.repeats) repeats);"
    + " verified \(if (.verification.mean | type) == "number" then (.verification.mean * 100
        | round / 100) else "?" end) deg over \(.verification.n // 0) fresh seeds\n"
    + "[\(.varied_pair)]\nrestitution = \($held.restitution)\nmu_s = \(.chosen.mu_s)\n"
    + "mu_r = \(.chosen.mu_r)"
  end' "$out/calibration.json" > "$out/calibrated.toml"
echo "wrote $out/calibrated.toml:"
cat "$out/calibrated.toml"
