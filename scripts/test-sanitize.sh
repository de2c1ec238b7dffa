#!/usr/bin/env bash
# Runs the tests of the sanitized build (make test-sanitize), the ones labelled `slow` left
# out. Every sanitizer report goes to a file in BUILD_DIR/sanitizer-reports/ rather than to
# the test's output, so that a report is seen even from a test that expects its program to
# fail or that hides its stderr; any report fails the run. Usage:
#   scripts/test-sanitize.sh BUILD_DIR JOBS
set -uo pipefail
build=$(cd "$1" && pwd) jobs=$2
reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="log_path=$reports/asan:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:detect_leaks=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
export REPOSE_SANITIZED=1
start=$(date +%s)
cd "$build" && ctest --output-on-failure -j "$jobs" -LE slow
rc=$?
echo "sanitized tests: $(($(date +%s) - start)) s"
if compgen -G "$reports/*" > /dev/null; then
  echo "sanitizer reports:"
  for f in "$reports"/*; do
    echo "== $f"
    cat "$f"
  done
  rc=1
fi
exit $rc
