# Sourced by the command-line tests: expect_refused_run NAME FRAGMENT COMMAND... runs COMMAND
# with --out "$dir/bad" and fails the test unless it exits 2, its stderr holds FRAGMENT and
# nothing was made at "$dir/bad" (bad input is refused before anything is created).
expect_refused_run() {
  local name=$1 fragment=$2
  shift 2
  set +e
  "$@" --out "$dir/bad" > /dev/null 2> "$dir/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "$name: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
  grep -qF -- "$fragment" "$dir/err" || { echo "$name: message lacks '$fragment'"; cat "$dir/err"; exit 1; }
  [ ! -e "$dir/bad" ] || { echo "$name: left a folder"; exit 1; }
}
