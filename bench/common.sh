# Shell helpers of the benchmark scripts (sourced, not run): the help text, Debian packages
# that are missing, the rows of a run's replicates, waiting for an idle machine, and the
# settled beds the bed scripts share.

# show_help_if_asked SCRIPT ARG: with ARG -h or --help, prints SCRIPT's header comment (from
# its second line to `set -euo`) and exits.
show_help_if_asked() {
  if [[ $2 == -h || $2 == --help ]]; then
    sed -n '2,/^set -euo/p' "$1" | sed '$d; s/^# \{0,1\}//'
    exit 0
  fi
}

# install_missing CHECK:PACKAGE ...: CHECK is a command, or a path starting with /.
install_missing() {
  local missing=() pair check
  for pair in "$@"; do
    check=${pair%%:*}
    if [[ $check == /* ]]; then [[ -x $check ]] || missing+=("${pair#*:}")
    else command -v "$check" >/dev/null || missing+=("${pair#*:}"); fi
  done
  if ((${#missing[@]})); then
    echo "installing: ${missing[*]}" >&2
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >&2
  fi
}

# replicate_rows FOLDER FIELDS LABEL...: one tab-separated row per replicate of a `repose run
# --replicates` folder: the labels, then the jq FIELDS of its result.json (".angle.mean, ...").
replicate_rows() {
  local folder=$1 fields=$2 f
  shift 2
  for f in "$folder"/replicates/*/result.json; do
    jq -r --args "[\$ARGS.positional[], $fields] | @tsv" "$@" < "$f"
  done
}

# Busy jiffies of the whole machine (all CPUs, steal excluded) since boot, and the tick rate.
busy_jiffies() { awk '/^cpu / { print $2 + $3 + $4 + $7 + $8; exit }' /proc/stat; }
HZ=$(getconf CLK_TCK)
IDLE_WAIT=${IDLE_WAIT:-1800}
# Wait until the machine is idle: other work on a 2-core machine spoils the timing.
wait_idle() {
  local t0=$SECONDS a b
  while :; do
    a=$(busy_jiffies); sleep 3; b=$(busy_jiffies)
    # under 10 % of all CPUs busy over the 3 s
    if awk -v d=$((b - a)) -v hz="$HZ" -v n="$(nproc)" 'BEGIN { exit !(d < 0.1 * 3 * hz * n) }'; then
      return 0
    fi
    if ((SECONDS - t0 > IDLE_WAIT)); then
      echo "warning: machine still busy after ${IDLE_WAIT}s of waiting; running anyway" >&2
      return 0
    fi
    ((SECONDS - t0 < 4)) && echo "  (waiting for the machine to be idle)" >&2
  done
}

# The awk function median(list): the median of the numbers in a space-separated list, for the
# summary tables. Put it in front of an awk program: awk "$AWK_MEDIAN"'...'.
AWK_MEDIAN='
function median(list,    a, n, i, j, t) {
  n = split(list, a, " ")
  for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] + 0 > t + 0; j--) a[j + 1] = a[j]; a[j + 1] = t }
  return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
}
'

# The beds of bench/liggghts-scaling.sh and bench/cache-lines.sh are settled this long, so
# that both scripts load the same saved beds (`repose bench --beds` refuses another time).
BED_SETTLE_TIME=0.3
# settle_beds REPOSE BEDS_DIR OUT_DIR SIZE...: settles and saves the beds missing from
# BEDS_DIR (2 threads), logging to OUT_DIR/beds.log and OUT_DIR/beds.json.
settle_beds() {
  local repose=$1 beds=$2 out=$3
  shift 3
  "$repose" bench --beds "$beds" --sizes "$@" --threads 2 --steps 1 \
    --settle-time "$BED_SETTLE_TIME" --out "$out/beds.json" >"$out/beds.log"
}
