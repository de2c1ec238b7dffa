#!/usr/bin/env bash
# bench/condition-ranking.sh [--seeds N] [--set KEY=VALUE]... [--from DIR] GROUP POINT... --
#   CONDITION...
#
# Which second lab condition tells the pairs of a calibration's band apart. POINT is a pair
# "mu_s:mu_r" of the group's varied pair on its band (its two ends and its middle, say, from
# the calibration's iso-target.dat); CONDITION is one quoted list of KEY=VALUE (as --set),
# e.g. "protocol.lift_speed=0.1" or "base.kind=particles base.material=pellet". Every point
# runs N seeds (default 6) under the scenario as shipped and under each condition, two runs
# at a time (--set applies to every run). The points lie on one iso-angle curve only as far
# as the surface knew it, so a condition is judged by its effect (its mean less the shipped
# mean at the same point): the table gives each effect, the largest difference between two
# points' effects with its standard error, and that difference in units of the seed scatter
# (the pooled sd of one run): the larger, the fewer repeats a lab needs to tell them apart.
# Rows go to runs/condition-ranking-<time>/rows.tsv and the table to table.md there;
# --from DIR tables DIR/rows.tsv again without running (the same GROUP and POINTs).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
show_help_if_asked "$0" "${1:-}"
install_missing jq:jq
seeds=6
common=()  # --set KEY=VALUE for every run
from=
while [[ ${1:-} == --* ]]; do
  case $1 in
    --seeds) seeds=$2; shift 2 ;;
    --set) common+=(--set "$2"); shift 2 ;;
    --from) from=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
group=${1:?usage: $0 [--seeds N] GROUP POINT... -- CONDITION...}
shift
points=()
while (($#)) && [[ $1 != -- ]]; do points+=("$1"); shift; done
[[ ${1:-} == -- ]] && shift
((${#points[@]} >= 2)) || { echo "give two points of the band or more" >&2; exit 2; }
repose=${REPOSE:-$here/../build/repose}
# The group's varied pair (the sample against its base).
case $group in
  P-P) pair=pellet-pellet ;; S-S) pair=sinter-sinter ;; C-C) pair=coke-coke ;;
  P-C) pair=pellet-coke ;; P-Steel) pair=pellet-steel ;; S-Steel) pair=sinter-steel ;;
  C-Steel) pair=coke-steel ;;
  *) echo "$group: give a study group" >&2; exit 2 ;;
esac
conditions=("as shipped" "$@")
if [[ -n $from ]]; then
  out=$from
else
  out=runs/condition-ranking-$(date +%Y%m%d-%H%M%S)
  mkdir -p "$out"
  printf 'condition\tpoint\tseed\tangle\twall_seconds\n' > "$out/rows.tsv"
fi
for c in "${!conditions[@]}"; do
  [[ -n $from ]] && break
  sets=()
  if ((c > 0)); then
    for kv in ${conditions[c]}; do sets+=(--set "$kv"); done
  fi
  for p in "${points[@]}"; do
    folder=$out/c$c-${p/:/-}
    "$repose" run "$group" --replicates "$seeds" --jobs 2 --set output.vtk=false "${common[@]}" \
      --set "pairs.$pair.mu_s=${p%%:*}" --set "pairs.$pair.mu_r=${p##*:}" "${sets[@]}" \
      --out "$folder" > /dev/null
    replicate_rows "$folder" '.scenario.seed, .angle.mean, .wall_seconds' "${conditions[c]}" "$p" \
      >> "$out/rows.tsv"
  done
done
{
  echo "$group, $pair at ${points[*]}; $seeds seeds per point"
  echo
  echo "Shipped: the mean angle at each point. A condition: its effect at each point (its mean"
  echo "less the shipped one there), the largest difference of two points' effects with its"
  echo "standard error, and that difference in seed sds (pooled over the condition and shipped)."
  echo
  printf '| condition |'
  for p in "${points[@]}"; do printf ' %s (deg) |' "$p"; done
  echo ' largest difference of effects (deg) ± se | in seed sd | wall per run (s) |'
  printf '|---|'
  for _ in "${points[@]}"; do printf -- '---|'; done
  echo '---|---|---|'
  awk -F'\t' -v np="${#points[@]}" '
    NR == 1 { next }
    { key = $1 SUBSEP $2
      if (!(key in n)) order[$1] = order[$1] " " $2
      if (!($1 in seen)) { seen[$1] = 1; names[++nc] = $1 }
      n[key]++; s[key] += $4; q[key] += $4 * $4; w[$1] += $5; runs[$1]++ }
    END {
      split(substr(order[names[1]], 2), pts, " ")
      for (c = 1; c <= nc; c++) for (i = 1; i <= np; i++) {
        k = names[c] SUBSEP pts[i]; m[c, i] = s[k] / n[k]
        v[c, i] = (q[k] - n[k] * m[c, i] * m[c, i]) / (n[k] - 1); cnt[c, i] = n[k]
      }
      for (c = 1; c <= nc; c++) {
        line = "| " names[c] " |"; ss = 0; dof = 0
        for (i = 1; i <= np; i++) {
          e = c == 1 ? m[c, i] : m[c, i] - m[1, i]
          se2 = v[c, i] / cnt[c, i] + (c == 1 ? 0 : v[1, i] / cnt[1, i])
          line = line sprintf(" %s%.2f ± %.2f |", c > 1 && e >= 0 ? "+" : "", e, sqrt(se2))
          ss += v[c, i] * (cnt[c, i] - 1) + v[1, i] * (cnt[1, i] - 1)
          dof += cnt[c, i] - 1 + cnt[1, i] - 1
        }
        if (c == 1) { printf "%s – | – | %.1f |\n", line, w[names[c]] / runs[names[c]]; continue }
        best = -1
        for (i = 1; i <= np; i++) for (j = i + 1; j <= np; j++) {
          d = (m[c, i] - m[1, i]) - (m[c, j] - m[1, j]); if (d < 0) d = -d
          if (d > best) {
            best = d
            se = sqrt(v[c, i] / cnt[c, i] + v[1, i] / cnt[1, i] + v[c, j] / cnt[c, j] + v[1, j] / cnt[1, j])
          }
        }
        printf "%s %.2f ± %.2f | %.2f | %.1f |\n", line, best, se, best / sqrt(ss / dof),
          w[names[c]] / runs[names[c]]
      }
    }' "$out/rows.tsv"
} | tee "$out/table.md"
echo "rows: $out/rows.tsv"
