#!/usr/bin/env bash
# The cost of a pile test under each rolling model: every preset run as shipped (edem_rvd with
# the moment limiter) and under epsd, one thread, the two models of a group back to back on
# the same pinned CPU (this machine's two vCPUs differ in speed by up to 40 %), their order
# flipped every round, so that each ratio compares runs of the same minutes and core.
#
# usage: bench/rolling-cost.sh [GROUP...] [> summary]   (default: the seven presets)
#   ROUNDS=…  rounds (default 2); a group's CPU alternates between rounds
#   MODELS=…  models to time, the first the reference of the ratios (default "epsd shipped";
#             also "rvd": edem_rvd without the limiter)
#   OUT=…     directory for the runs and runs.tsv (default runs/rolling-cost-<timestamp>)
#   SET=…     more --set options for every run, e.g. SET="--set seed=2"
#
# Two workers run at once, one per CPU (taskset), each on its own groups. runs.tsv has one row
# per run: the whole run's wall seconds and steps, and those of the sample's phases (settle,
# lift, final; the particle base's phases are the same work under every model), and whether the
# settle and final phases came to rest (not on their time limits). The summary
# gives per group and model the median over rounds, and each model's ratio to the first
# model's, per run and per sample step.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
install_missing jq:jq taskset:util-linux
ROUNDS=${ROUNDS:-2}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a positive integer, not '$ROUNDS'" >&2; exit 2; }
read -r -a MODEL_LIST <<<"${MODELS:-epsd shipped}"
for m in "${MODEL_LIST[@]}"; do
  [[ $m == shipped || $m == epsd || $m == rvd ]] ||
    { echo "MODELS: '$m' is not one of shipped, epsd, rvd" >&2; exit 2; }
done
GROUPS_LIST=("$@")
((${#GROUPS_LIST[@]})) || GROUPS_LIST=(P-P S-S C-C P-C P-Steel S-Steel C-Steel)
OUT=${OUT:-$ROOT/runs/rolling-cost-$(date +%Y%m%d-%H%M%S)}
BIN="$OUT/repose"
mkdir -p "$OUT/runs"
cp "$ROOT/build/repose" "$BIN"  # a rebuild during the rounds cannot change what is timed
read -r -a EXTRA <<<"${SET:-}"

model_sets() {
  case $1 in
    shipped) ;;
    epsd) echo "--set contact.rolling=epsd --set contact.rolling_limiter=none" ;;
    rvd) echo "--set contact.rolling=edem_rvd --set contact.rolling_limiter=none" ;;
  esac
}

# run_group ROUND CPU GROUP: the group's models back to back on CPU, order flipped by round.
run_group() {
  local round=$1 cpu=$2 group=$3 models=("${MODEL_LIST[@]}") m dir
  ((round % 2 == 0)) && models=($(printf '%s\n' "${MODEL_LIST[@]}" | tac))
  for m in "${models[@]}"; do
    dir="$OUT/runs/$round-$group-$m"
    rm -rf "$dir"
    # shellcheck disable=SC2046
    taskset -c "$cpu" "$BIN" run "$group" --threads 1 --quiet --out "$dir" \
      --set output.vtk=false $(model_sets "$m") "${EXTRA[@]}" >/dev/null
    jq -r --arg r "$round" --arg c "$cpu" --arg g "$group" --arg m "$m" '
      [.phases[] | select(.name == "settle" or .name == "lift" or .name == "final")] as $s
      | [$r, $c, $g, $m, .wall_seconds, .steps, ($s | map(.wall_seconds) | add),
         ($s | map(.steps) | add),
         ([.phases[] | select(.name == "settle" or .name == "final") | .at_rest] | all),
         .angle.mean] | @tsv' \
      "$dir/result.json" >>"$OUT/rows-$cpu.tsv"
  done
}

wait_idle
for ((round = 1; round <= ROUNDS; ++round)); do
  for cpu in 0 1; do
    (
      for ((g = 0; g < ${#GROUPS_LIST[@]}; ++g)); do
        (((g + round) % 2 == cpu)) && run_group "$round" "$cpu" "${GROUPS_LIST[g]}"
      done
    ) &
  done
  wait
done

{
  printf 'round\tcpu\tgroup\tmodel\twall_s\tsteps\tsample_wall_s\tsample_steps\tat_rest\tangle\n'
  cat "$OUT"/rows-*.tsv | sort -k1,1n -k3,3
} >"$OUT/runs.tsv"
rm -f "$OUT"/rows-*.tsv

echo "rolling models' cost, one thread, $ROUNDS round(s); $OUT/runs.tsv"
awk -F'\t' -v first="${MODEL_LIST[0]}" "$AWK_MEDIAN"'
  NR > 1 {
    key = $3 SUBSEP $4; wall[key] = wall[key] " " $5
    step[key] = step[key] " " (1e6 * $7 / $8)
    if (!($3 in seen)) { seen[$3] = 1; order[++n] = $3 }
    if (!($4 in mseen)) { mseen[$4] = 1; morder[++nm] = $4 }
    pair[$1 SUBSEP $3 SUBSEP $4] = $5; spair[$1 SUBSEP $3 SUBSEP $4] = $7 / $8
    rounds[$1] = 1
  }
  END {
    printf "%-8s %-8s %12s %18s %12s %14s\n", "group", "model", "run wall (s)", "sample us/step", "run ratio", "step ratio"
    for (i = 1; i <= n; i++)
      for (k = 1; k <= nm; k++) {
        g = order[i]; m = morder[k]; rr = ""; sr = ""
        for (r in rounds)
          if ((r SUBSEP g SUBSEP first) in pair && (r SUBSEP g SUBSEP m) in pair) {
            rr = rr " " pair[r SUBSEP g SUBSEP m] / pair[r SUBSEP g SUBSEP first]
            sr = sr " " spair[r SUBSEP g SUBSEP m] / spair[r SUBSEP g SUBSEP first]
          }
        printf "%-8s %-8s %12.2f %18.2f %12.3f %14.3f\n", g, m, median(wall[g SUBSEP m]),
               median(step[g SUBSEP m]), median(rr), median(sr)
      }
  }' "$OUT/runs.tsv"
