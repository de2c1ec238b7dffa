#!/usr/bin/env bash
# Runs libFuzzer targets one after another for a fixed time each and prints, per target, the
# executions, executions per second and what it found. Usage:
#   fuzz/run.sh BUILD_DIR SECONDS TARGET...
# Each target starts from its seed corpus (fuzz/corpus/TARGET, read only) and the inputs it
# learns go to BUILD_DIR/corpus/TARGET; a crash, a leak, a sanitizer report, a timeout
# (-timeout) or an out-of-memory (-rss_limit_mb) is written to BUILD_DIR/findings/ and makes
# the script exit 1 after the last target.
set -uo pipefail
build=$1 seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build/findings" "$build/logs"
status=0
rows=()
for t in "$@"; do
  bin="$build/fuzz/fuzz_$t"
  corpus="$build/corpus/$t"
  log="$build/logs/$t.log"
  mkdir -p "$corpus"
  dict=()
  [[ -f "$here/dict/$t.dict" ]] && dict=(-dict="$here/dict/$t.dict")
  echo "fuzz_$t: ${seconds} s"
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$t-" "${dict[@]}" "$corpus" "$here/corpus/$t" \
    > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  learned=$(find "$corpus" -type f | wc -l)
  if [[ $rc -eq 0 ]]; then
    result="no finding"
  else
    result="FINDING (exit $rc): $(grep -m1 -E 'ERROR: |runtime error|Test unit written' "$log")"
    status=1
    tail -n 60 "$log"
  fi
  rows+=("$(printf '%-22s %12s %10s %9s  %s' "fuzz_$t" "${execs:-?}" "${rate:-?}" "$learned" "$result")")
done
printf '\n%-22s %12s %10s %9s  %s\n' target executions "exec/s" learned result
printf '%s\n' "${rows[@]}"
exit $status
