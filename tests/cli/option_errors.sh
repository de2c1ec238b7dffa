#!/usr/bin/env bash
# Command-line options out of range, as a user mistypes them: every case exits 2 (bad input)
# with a message naming the flag, before any simulation starts. NaN and negative times were
# once accepted (a demo of "-66666 steps", a bench of an unsettled bed).
# Usage: option_errors.sh REPOSE
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

# expect_error NAME FRAGMENT ARGS...: exit code 2 and FRAGMENT in the message.
expect_error() {
  local name=$1 fragment=$2
  shift 2
  set +e
  "$repose" "$@" > /dev/null 2> err
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "$name: exit $rc, expected 2"; cat err; exit 1; }
  grep -qF -- "$fragment" err || { echo "$name: message lacks '$fragment':"; cat err; exit 1; }
}

expect_error demo-time-negative "--time" demo --time -1
expect_error demo-time-nan "--time" demo --time nan
expect_error demo-time-zero "--time" demo --time 0
expect_error demo-step-negative "--time-step" demo --time-step -1
expect_error demo-step-nan "--time-step" demo --time-step nan
expect_error bench-settle-negative "--settle-time" bench --settle-time -1 --out b.json
expect_error bench-settle-nan "--settle-time" bench --settle-time nan --out b.json
expect_error bench-sort-negative "--sort-interval" bench --sort-interval -1 --out b.json
expect_error bench-steps-zero "--steps" bench --steps 0 --out b.json
expect_error unknown-flag "--no-such-flag" demo --no-such-flag
[ ! -e b.json ] || { echo "a refused bench wrote b.json"; exit 1; }

# The accepted forms still run: an explicit automatic step and a leading plus sign.
"$repose" demo --count 20 --time +0.001 --time-step 0 > out
grep -q "final kinetic energy" out || { echo "demo with --time-step 0 did not run"; cat out; exit 1; }
echo "option errors: all cases refused with exit 2"
