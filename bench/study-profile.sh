#!/usr/bin/env bash
# Where the whole study's time goes: each group's preset run one at a time on one thread
# (seeds 1..N), its phases' simulated and wall seconds against their floors, particle-steps
# per second, and each group's share of the study's friction grid (6 x 6 x 3 runs per group).
#
# usage: bench/study-profile.sh [--seeds N] [--out DIR] [GROUP...]   (default: the seven, 1 seed)
#        bench/study-profile.sh --report DIR [GROUP...]   (the table again from DIR's runs)
#   REPOSE=…  the repose program (default build/repose)
#
# The floors: the lift needs the settled fill's height over the lift speed (the cylinder's
# bottom must clear the fill); a phase that ends at rest needs what the pile takes to stop
# plus the rest criterion's hold (protocol.rest_hold), which is the part a sooner criterion
# could save. The study runs its sweeps one after another, two runs at a time: a sweep's last
# run leaves one core idle, at most one run's wall time per sweep (the table's last column).
# Writes DIR/profile.md and DIR/<group>-<seed>/result.json (default
# bench/results/study-profile/<date>).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/common.sh"
show_help_if_asked "$0" "${1:-}"
repose=${REPOSE:-$here/../build/repose}
seeds=1
out=""
report_only=0
groups=()
while (($#)); do
  case $1 in
    --seeds) seeds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --report) out=$2; report_only=1; shift 2 ;;
    *) groups+=("$1"); shift ;;
  esac
done
((${#groups[@]})) || groups=(P-P S-S C-C P-C P-Steel S-Steel C-Steel)
out=${out:-$here/results/study-profile/$(date -u +%Y%m%d-%H%M%S)}
mkdir -p "$out"
install_missing jq:jq

if ((!report_only)); then
  wait_idle
  for g in "${groups[@]}"; do
    for ((seed = 1; seed <= seeds; seed++)); do
      echo "  $g seed $seed" >&2
      "$repose" run "$g" --set seed="$seed" --set output.vtk=false --threads 1 --quiet \
        --out "$out/$g-$seed" > /dev/null
    done
  done
fi
seeds=$(find "$out/${groups[0]}"-* -maxdepth 0 -type d | wc -l)

{
  echo "# Where the study's time goes"
  echo
  echo "Each group's preset, seeds 1..$seeds, one thread, one run at a time ($(git -C "$here/.." rev-parse --short HEAD 2>/dev/null || echo '?'), $(nproc) cores)."
  echo "Simulated seconds per phase (floor in brackets: the lift's fill height / lift speed; a"
  echo "phase at rest: its rest hold), wall seconds, particle-steps per second, and the group's"
  echo "share of the study's 7 x 108-run friction grid by wall time."
  echo
  echo "| group | sample particles | base s | settle s (hold) | lift s (floor) | final s (hold) | steps | wall s | wall: base / settle / lift / final | particle-steps/s (base included) | share of the grid | idle at its sweep's end, at most |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  total=0
  for g in "${groups[@]}"; do
    w=$(jq -s 'map(.wall_seconds) | add / length' "$out/$g"-*/result.json)
    total=$(awk -v a="$total" -v b="$w" 'BEGIN { print a + b }')
  done
  for g in "${groups[@]}"; do
    jq -s -r --arg g "$g" --argjson total "$total" '
      def mean(f): map(f) | add / length;
      def r(x; d): (x * pow(10; d) | round) / pow(10; d);
      # A phase'"'"'s figure per run (0 when the run has no such phase), then its mean.
      def of(names; f): mean([.phases[] | select(.name as $n | names | index($n)) | f] | add // 0);
      . as $all | (mean(.wall_seconds)) as $wall |
      "| \($g) | \(.[0].particles) | \(r(of(["base spread", "base"]; .simulated_seconds); 3))"
      + " | \(r(of(["settle"]; .simulated_seconds); 3)) (\(.[0].scenario.protocol.rest_hold))"
      + " | \(r(of(["lift"]; .simulated_seconds); 3))"
      + " (\(r(mean(.pile.settled_height / .scenario.protocol.lift_speed); 3)))"
      + " | \(r(of(["final"]; .simulated_seconds); 3)) (\(.[0].scenario.protocol.rest_hold))"
      + " | \(mean(.steps) | round) | \(r($wall; 1))"
      + " | \([["base spread", "base"], ["settle"], ["lift"], ["final"]]
              | map(. as $n | r(100 * ($all | of($n; .wall_seconds)) / $wall; 0) | tostring)
              | join(" / ")) %"
      + " | \(r(mean(([.phases[] | .particles * .steps] | add) / .wall_seconds) / 1e6; 2))e6"
      + " | \(r(100 * $wall / $total; 0)) % | \(r($wall; 1)) s |"' "$out/$g"-*/result.json
  done
  echo
  echo "At rest: $(jq -s -r 'map("\(.scenario.name // "?"): " + ([.phases[] | "\(.name) \(.at_rest)"] | join(", "))) | join("; ")' "$out"/*/result.json)."
} > "$out/profile.md"
cat "$out/profile.md"
