#!/usr/bin/env bash
# bench/protocol-check.sh [--seeds N] [--name NAME] GROUP... -- KEY=VALUE...
#
# Whether a change to the protocol moves the angle: each GROUP's preset as shipped and with
# every KEY=VALUE set (as --set), N seeds each (default 10), two runs at a time, and a table
# of the two means with their 95 % intervals, the difference, the steps and the wall per run.
# A change keeps the angle when, for every group, the means lie within 0.5 deg and the two
# intervals overlap (the last column). Rows go to runs/protocol-check-<time>/rows.tsv and
# the table to table.md there.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
show_help_if_asked "$0" "${1:-}"
install_missing jq:jq
seeds=10
name=protocol-check
groups=()
while (($#)); do
  case $1 in
    --seeds) seeds=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --) shift; break ;;
    *) groups+=("$1"); shift ;;
  esac
done
((${#groups[@]})) && (($#)) || { echo "usage: $0 [--seeds N] GROUP... -- KEY=VALUE..." >&2; exit 2; }
sets=()
for kv in "$@"; do sets+=(--set "$kv"); done
repose=${REPOSE:-$here/../build/repose}
out=runs/$name-$(date +%Y%m%d-%H%M%S)
mkdir -p "$out"
printf 'group\tvariant\tseed\tangle\tsteps\twall_seconds\n' > "$out/rows.tsv"
for g in "${groups[@]}"; do
  for variant in shipped changed; do
    extra=()
    [[ $variant == changed ]] && extra=("${sets[@]}")
    "$repose" run "$g" --replicates "$seeds" --jobs 2 --set output.vtk=false "${extra[@]}" \
      --out "$out/$g-$variant" > /dev/null
    replicate_rows "$out/$g-$variant" '.scenario.seed, .angle.mean, .steps, .wall_seconds' \
      "$g" "$variant" >> "$out/rows.tsv"
  done
done
# The means and 95 % intervals are the replicates' own (result.json of each variant).
{
  echo "Change: $*"
  echo
  echo "| group | shipped (deg) [95 %] | changed (deg) [95 %] | difference | steps per run | wall per run (s) | angle kept |"
  echo "|---|---|---|---|---|---|---|"
  for g in "${groups[@]}"; do
    per_run() {  # VARIANT COLUMN: the mean of a rows.tsv column over the variant's seeds
      awk -F'\t' -v g="$g" -v v="$1" -v c="$2" '$1 == g && $2 == v { s += $c; n++ } END { print s / n }' "$out/rows.tsv"
    }
    jq -rn --slurpfile a "$out/$g-shipped/result.json" --slurpfile b "$out/$g-changed/result.json" \
      --arg g "$g" --argjson s0 "$(per_run shipped 5)" --argjson s1 "$(per_run changed 5)" \
      --argjson w0 "$(per_run shipped 6)" --argjson w1 "$(per_run changed 6)" '
      ($a[0].angle) as $x | ($b[0].angle) as $y | ($y.mean - $x.mean) as $d |
      (($x.ci95[0] <= $y.ci95[1]) and ($y.ci95[0] <= $x.ci95[1])) as $overlap |
      def f: . * 100 | round / 100 | tostring;
      "| \($g) | \($x.mean | f) [\($x.ci95[0] | f), \($x.ci95[1] | f)] (n \($x.n)) | \($y.mean | f) [\($y.ci95[0] | f), \($y.ci95[1] | f)] (n \($y.n)) | \($d | f) | \($s0 | round) -> \($s1 | round) (\((($s1 / $s0 - 1) * 100) | round) %) | \($w0 * 10 | round / 10) -> \($w1 * 10 | round / 10) | \(if ($d | fabs) <= 0.5 and $overlap then "yes" else "no" end) |"'
  done
} | tee "$out/table.md"
echo "rows: $out/rows.tsv"
