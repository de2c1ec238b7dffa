#!/usr/bin/env bash
# One pile test from Python against the same test from the command line, in the same minutes:
# `repose run SCENARIO` and `repose.run(Scenario.preset(SCENARIO))` with the same seed, one
# thread, both writing their folder, back to back on one pinned CPU (this machine's two vCPUs
# differ in speed), their order flipped every round.
#
# usage: bench/python-vs-cli.sh [SCENARIO] [> summary]   (default P-Steel)
#   ROUNDS=…  rounds (default 5)
#   CPU=…     the CPU both run on (default 1)
#   OUT=…     directory for the runs and runs.tsv (default runs/python-vs-cli-<timestamp>)
#   SET=…     more --set options for both, e.g. SET="--set sample.count=500"
#   SUMMARY_ONLY=1  only the summary of OUT's runs.tsv again
#
# runs.tsv has one row per run: the round, the face (cli or python), the process's wall
# seconds (interpreter start and import included), the run's own wall seconds from its
# result.json, and its angle. The summary gives each face's median, the ratio python / cli of
# the medians and the median of the rounds' ratios; the angles must be equal, bit for bit.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
install_missing jq:jq taskset:util-linux
SCENARIO=${1:-P-Steel}
ROUNDS=${ROUNDS:-5}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS must be a positive integer, not '$ROUNDS'" >&2; exit 2; }
CPU=${CPU:-1}
OUT=${OUT:-$ROOT/runs/python-vs-cli-$(date +%Y%m%d-%H%M%S)}
PY=/usr/bin/python3
mkdir -p "$OUT/runs"
read -r -a EXTRA <<<"${SET:-}"
[[ -x $ROOT/build/repose && -d $ROOT/build/python/repose ]] ||
  { echo "build first: make build (the program and build/python/repose)" >&2; exit 2; }

# The --set options as Python calls: sc.set(key, value) with the value's TOML reading.
py_sets=""
for ((k = 0; k < ${#EXTRA[@]}; k++)); do
  [[ ${EXTRA[k]} == --set ]] && continue
  key=${EXTRA[k]%%=*} value=${EXTRA[k]#*=}
  py_sets+="sc.set('$key', __import__('tomllib').loads('v = $value')['v']); "
done

now() { date +%s.%N; }
one() {  # FACE ROUND
  local face=$1 round=$2 dir="$OUT/runs/$1-$2" t0 t1
  t0=$(now)
  if [[ $face == cli ]]; then
    taskset -c "$CPU" "$ROOT/build/repose" run "$SCENARIO" "${EXTRA[@]}" --threads 1 --quiet \
      --out "$dir" > /dev/null
  else
    PYTHONPATH="$ROOT/build/python" taskset -c "$CPU" "$PY" -c "
import repose
sc = repose.Scenario.preset('$SCENARIO'); $py_sets
repose.run(sc, threads=1, out='$dir')"
  fi
  t1=$(now)
  printf '%s\t%s\t%.3f\t%.3f\t%.17g\n' "$round" "$face" "$(echo "$t1 - $t0" | bc)" \
    "$(jq .wall_seconds "$dir/result.json")" "$(jq .angle.mean "$dir/result.json")"
}

if [[ -z ${SUMMARY_ONLY:-} ]]; then
  printf 'round\tface\tprocess_seconds\trun_seconds\tangle\n' > "$OUT/runs.tsv"
  for ((r = 1; r <= ROUNDS; r++)); do
    if ((r % 2)); then order=(cli python); else order=(python cli); fi
    for face in "${order[@]}"; do one "$face" "$r" | tee -a "$OUT/runs.tsv" >&2; done
  done
fi

awk -F'\t' -v scenario="$SCENARIO" -v rounds="$ROUNDS" '
  NR > 1 { n[$2]++; p[$2, n[$2]] = $3; w[$2, n[$2]] = $4; a[$2] = a[$2] == "" ? $5 : a[$2];
           if ($5 != a[$2]) mixed[$2] = 1; angle[$2, n[$2]] = $5 }
  function median(v, f, m,   i, j, t, x) {
    for (i = 1; i <= m; i++) x[i] = v[f, i]
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (x[j] < x[i]) { t = x[i]; x[i] = x[j]; x[j] = t }
    return m % 2 ? x[(m + 1) / 2] : (x[m / 2] + x[m / 2 + 1]) / 2
  }
  END {
    printf "%s, %d rounds, one thread, one pinned CPU\n", scenario, rounds
    printf "face\tprocess s (median)\trun s (median)\n"
    for (f in n) { pm[f] = median(p, f, n[f]); wm[f] = median(w, f, n[f]);
                   printf "%s\t%.2f\t%.2f\n", f, pm[f], wm[f] }
    printf "python / cli: process %.3f, run %.3f (of the medians)\n", pm["python"] / pm["cli"], wm["python"] / wm["cli"]
    for (i = 1; i <= n["cli"]; i++) ratio["r", i] = p["python", i] / p["cli", i]
    printf "python / cli per round, process: median %.3f\n", median(ratio, "r", n["cli"])
    same = a["cli"] == a["python"] && !mixed["cli"] && !mixed["python"]
    printf "angles %s (%s)\n", same ? "equal in every run" : "DIFFER", a["cli"]
  }' "$OUT/runs.tsv" | tee "$OUT/summary.txt"
