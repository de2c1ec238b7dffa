#!/usr/bin/env bash
# Checkpoints and clean stops of `repose run`, and of a sweep:
# - a run killed with SIGKILL after a checkpoint, resumed on another thread count, stopped
#   again with SIGTERM (exit 143, the checkpoint kept and named) and resumed once more, ends
#   with the result.json numbers and the final.csv of an uninterrupted run, to the last bit;
# - Ctrl-C (SIGINT) of a run without checkpoints exits 130, says that nothing is kept, and
#   leaves no folder, hidden or not;
# - --resume is refused (exit 2, nothing changed) for a complete run, a run without a
#   checkpoint, another scenario, a damaged checkpoint and a checkpoint of another build;
# - a sweep with checkpoints stopped with SIGTERM exits 143, keeps its finished runs and the
#   stopped runs' checkpoints, leaves no staging folder, and the same command completes it
#   with the tables of an uninterrupted sweep.
# Usage: checkpoint.sh REPOSE
set -euo pipefail
repose=$1
dir=$(mktemp -d)
trap 'kill -9 "${pid:-0}" 2> /dev/null || true; rm -rf "$dir"' EXIT
cd "$dir"
fail() { echo "FAIL: $1"; exit 1; }
# About 5 s of simulation on one thread: long enough to stop it on the way.
scenario=(P-Steel --set sample.count=1000 --set container.kind=cylinder
  --set container.inner_diameter=0.10 --set container.height=0.30)
# result.json without what depends on the clock or the thread count.
numbers() {
  jq -S 'del(.wall_seconds, .particle_steps_per_second, .phases[].wall_seconds, .threads)' "$1"
}
wait_for() {  # a file matching the glob, up to 60 s
  for _ in $(seq 600); do
    compgen -G "$1" > /dev/null && return 0
    sleep 0.1
  done
  fail "no $1 after 60 s"
}
expect_exit() {  # code, log, what: the background run $pid ended with that code
  local rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq "$1" ] || { cat "$2"; fail "$3: exit $rc, not $1"; }
}
expect_refusal() {  # expected message fragment, then the command
  local want=$1
  shift
  set +e
  "$@" > out.log 2>&1
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { cat out.log; fail "exit $rc, not 2: $*"; }
  grep -qF -- "$want" out.log || { cat out.log; fail "no '$want' in the message of: $*"; }
}

"$repose" run "${scenario[@]}" --threads 1 --quiet --out whole > /dev/null

# SIGKILL after the first checkpoint.
"$repose" run "${scenario[@]}" --threads 1 --quiet --out ck --checkpoint-every 0.3 > /dev/null &
pid=$!
wait_for '.ck.partial-*/checkpoint.bin'
kill -9 "$pid"
wait "$pid" 2> /dev/null || true
[ ! -e ck ] || fail "a killed run left its output folder"

# Resumed on two threads, stopped with SIGTERM after its next checkpoint.
cp .ck.partial-*/checkpoint.bin first.bin
"$repose" run --resume ck --threads 2 --quiet > resume.log 2>&1 &
pid=$!
for _ in $(seq 600); do
  cmp -s first.bin .ck.partial-*/checkpoint.bin || break
  sleep 0.1
done
kill -TERM "$pid"
expect_exit 143 resume.log SIGTERM
grep -q "stopped by SIGTERM at t = .* in phase '.*'; the checkpoint is kept in '.ck.partial-" \
  resume.log || { cat resume.log; fail "SIGTERM: no message naming the kept checkpoint"; }
grep -qF 'repose run --resume ck' resume.log || fail "SIGTERM: no resume command"
[ ! -e ck ] || fail "a stopped run wrote its output folder"
ls .ck.partial-*/checkpoint.bin > /dev/null || fail "the checkpoint was not kept"
[ -z "$(find . -name '*.tmp*')" ] || fail "temporary files stay"

# Refusals, each leaving the checkpoint as it is.
md5sum .ck.partial-*/checkpoint.bin > kept.md5
expect_refusal "is of another scenario" \
  "$repose" run --resume ck "${scenario[@]}" --set pairs.pellet-steel.mu_s=0.1
expect_refusal "no checkpoint of that run" "$repose" run --resume elsewhere
expect_refusal "allowed (0, inf)" "$repose" run P-Steel --checkpoint-every 0 --out x
cp "$repose" ./other-build
printf 'x' >> ./other-build  # the same program, another executable
expect_refusal "written by another build" ./other-build run --resume ck
md5sum -c --quiet kept.md5 || fail "a refused resume changed the checkpoint"

# Resumed again (the scenario given again, the same) to the end.
"$repose" run --resume ck "${scenario[@]}" --threads 1 --quiet > /dev/null
[ -z "$(find . -maxdepth 1 -name '.ck.partial-*')" ] || fail "the staging folder stays"
[ ! -e ck/checkpoint.bin ] || fail "the results keep the checkpoint"
diff <(numbers whole/result.json) <(numbers ck/result.json) ||
  fail "the resumed run's result.json differs from the uninterrupted run's"
cmp whole/final.csv ck/final.csv || fail "the resumed run's final.csv differs"
expect_refusal "the run is complete" "$repose" run --resume ck

# A damaged checkpoint.
mkdir .cut.partial-abcdef
head -c 1000 first.bin > .cut.partial-abcdef/checkpoint.bin
expect_refusal "is damaged" "$repose" run --resume cut
rm -rf .cut.partial-abcdef

# Ctrl-C without checkpoints: nothing is kept.
"$repose" run "${scenario[@]}" --threads 1 --quiet --out nock > int.log 2>&1 &
pid=$!
sleep 1
kill -INT "$pid"
expect_exit 130 int.log SIGINT
grep -q "stopped by SIGINT .*; nothing is kept" int.log || { cat int.log; fail "SIGINT: message"; }
[ -z "$(find . -maxdepth 1 -name '*nock*')" ] || fail "SIGINT left a folder"

# A sweep with checkpoints stopped with SIGTERM after its first finished run: the running
# runs keep their checkpoints, and the rerun continues them and ends as an uninterrupted sweep.
sweep=(P-Steel --mu-s 0.3:0.6:0.1 --set sample.count=300 --set container.inner_diameter=0.08
  --set protocol.final_time=0.3 --set output.vtk=false --jobs 2)
"$repose" sweep "${sweep[@]}" --quiet --out sw-whole > /dev/null
"$repose" sweep "${sweep[@]}" --quiet --out sw --checkpoint-every 0.2 > sw.log 2>&1 &
pid=$!
wait_for 'sw/cases/*/*/result.json'
kill -TERM "$pid"
expect_exit 143 sw.log "sweep SIGTERM"
grep -q "stopped by SIGTERM after .* runs; the finished runs are kept (the stopped ones keep a checkpoint" sw.log ||
  { cat sw.log; fail "sweep SIGTERM: message"; }
[ -z "$(find sw -name '*.partial*')" ] || fail "the stopped sweep left a staging folder"
kept=$(find sw/cases -name result.json | wc -l)
[ "$kept" -ge 1 ] && [ "$kept" -lt 4 ] || fail "stopped after $kept of 4 runs"
[ "$(find sw/cases -name '*.checkpoint' | wc -l)" -ge 1 ] || fail "no stopped run kept a checkpoint"
"$repose" sweep "${sweep[@]}" --out sw --checkpoint-every 0.2 > sw2.log
grep -q "4 jobs, $kept already done, $((4 - kept)) run, 0 failed" sw2.log ||
  { cat sw2.log; fail "the rerun did not run exactly the rest"; }
grep -q "ok (continued from its checkpoint)" sw2.log || { cat sw2.log; fail "no run continued"; }
[ -z "$(find sw -name '*.checkpoint')" ] || fail "checkpoints stay after the sweep is complete"
cmp sw/sweep-mean.csv sw-whole/sweep-mean.csv || fail "the resumed sweep's table differs"
echo "checkpoints and stops: ok"
