#!/usr/bin/env bash
# A sweep folder outlives the scenario file it was made from: after the file changes (another
# rolling model, another pellet-pellet friction), the same sweep again is refused naming the
# key that changed; `calibrate --from` and `sweep --collect`, run from another directory where
# the file's relative path does not resolve, use the scenario the sweep ran (sweep.json's
# resolved scenario), and the calibration verifies with it. A sweep.json without that record
# is read by the scenario's name as it resolves now, with one warning on stderr; where that
# relative path does not resolve it is refused naming the folder, the path and the directory.
# Usage: sweep_scenario.sh REPOSE
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "$1"; for f in "$dir/out" "$dir/err"; do [ -f "$f" ] && cat "$f"; done; exit 1; }
tiny=(--set sample.count=150 --set container.inner_diameter=0.08 --set protocol.final_time=0.3
  --set output.vtk=false --jobs 2 --quiet)
sweep=(--mu-s 0.2:0.5:0.3 --mu-r 0.1:0.4:0.3 "${tiny[@]}" --out s)

mkdir "$dir/work"
cd "$dir/work"
"$repose" presets --show P-Steel > mine.toml
grep -q '^rolling = "edem_rvd"' mine.toml && grep -q '^mu_s = 0.65' mine.toml || fail "preset text"
"$repose" sweep mine.toml "${sweep[@]}" > /dev/null
jq -e '.scenario == "mine.toml" and .resolved_scenario.contact.rolling == "edem_rvd" and
  .resolved_scenario.sample.count == 150' s/sweep.json > /dev/null || fail "sweep.json record"
sed -i -e 's/^rolling = "edem_rvd"/rolling = "cdt"/' -e 's/^mu_s = 0.65/mu_s = 0.5/' mine.toml

# The same command under the changed file: another sweep, refused naming the key.
set +e
"$repose" sweep mine.toml "${sweep[@]}" > "$dir/out" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "resumed under a changed file: exit $rc, expected 2"
grep -qF "sweep.json differs in 'resolved_scenario' at key 'contact.rolling': \"edem_rvd\" there, \"cdt\" now" \
  "$dir/err" || fail "the refusal does not name contact.rolling"

# From another directory: the calibration verifies with the sweep's scenario, no warning.
cd "$dir"
"$repose" calibrate --from work/s --target 15 --target-sd 0.5 --replicates 2 --jobs 2 --quiet --out cal \
  > "$dir/out" 2> "$dir/err" || fail "calibrate --from the sweep failed"
! grep -q warning "$dir/err" || fail "a warning for a sweep that records its scenario"
jq -e '.resolved_scenarios[0].contact.rolling == "edem_rvd" and
  .resolved_scenarios[0].pairs["pellet-pellet"].mu_s == 0.65' cal/calibrate.json > /dev/null ||
  fail "calibrate.json: not the sweep's scenario"
[ "$(find cal/verification -name result.json | wc -l)" -eq "$(jq .verification.n cal/calibration.json)" ] ||
  fail "verification runs"
for r in $(find cal/verification -name result.json); do
  jq -e '.scenario.contact.rolling == "edem_rvd" and .scenario.pairs["pellet-pellet"].mu_s == 0.65 and
    .scenario.sample.count == 150' "$r" > /dev/null || fail "$r: not verified with the sweep's scenario"
done
"$repose" sweep --collect work/s > "$dir/out" 2> "$dir/err" || fail "collect from elsewhere"
! grep -q warning "$dir/err" || fail "collect warned"

# A sweep.json without the record: read by the name as it resolves now, warned about once.
mkdir work/old
jq 'del(.resolved_scenario)' work/s/sweep.json > work/old/sweep.json
cp -r work/s/cases work/old/
cd "$dir/work"
"$repose" sweep --collect old > "$dir/out" 2> "$dir/err" || fail "collect of an older folder"
[ "$(grep -c "^warning: old/sweep.json predates the record of the resolved scenario: its scenario 'mine.toml'" \
  "$dir/err")" -eq 1 ] || fail "no single warning for the older folder"
! grep -q predates "$dir/out" || fail "the warning went to stdout"
"$repose" calibrate --from old --target 15 --target-sd 0.5 --replicates 2 --jobs 2 --quiet --out "$dir/cal-old" \
  > "$dir/out" 2> "$dir/err" || fail "calibrate --from an older folder"
[ "$(grep -c "predates the record" "$dir/err")" -eq 1 ] || fail "calibrate: not one warning"
jq -e '.resolved_scenarios[0].contact.rolling == "cdt"' "$dir/cal-old/calibrate.json" \
  > /dev/null || fail "an older folder is not read as its scenario resolves now"
# From elsewhere its relative path does not resolve: refused, naming all three.
cd "$dir"
set +e
"$repose" sweep --collect work/old > "$dir/out" 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "older folder from elsewhere: exit $rc, expected 2"
grep -qF -- "--collect work/old: sweep.json holds no resolved scenario" "$dir/err" &&
  grep -qF "'mine.toml' is a relative path, resolved against the current directory $(pwd -P)" \
    "$dir/err" || fail "the refusal lacks the folder, the path or the directory"
echo "sweep scenario: ok"
