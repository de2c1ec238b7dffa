#!/usr/bin/env bash
# Output folders as a user names them: a command never deletes what it did not create (a
# user's NAME.partial, folder or file, survives a good and a failed run), `--out DIR/` is
# DIR, a path that cannot be a new folder (`.`, `..`, empty) is refused at once with exit 2
# naming --out, and `repose measure` never writes over a run's own profile.csv.
# Usage: output_folders.sh REPOSE SOURCE_DIR
set -euo pipefail
repose=$1
src=$2
photo="$src/docs/image/lab-pile.jpg"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# 50 pellets spread into one layer: only the height band finds a "flank" in it, which the
# folder checks below need (compare reads the silhouette angle).
tiny=(--set sample.count=50 --set protocol.settle_time=0.2 --set protocol.final_time=0.2
  --set protocol.lift_max_time=0.3 --set measure.flank=band --set output.vtk=false --threads 1
  --quiet)
# A fixed step of 97 % of the pellets' Rayleigh time (allowed, with a warning) is too coarse
# for their contacts: the run blows up within a few hundred steps (exit 3).
failing=(--set time_step=2.5e-4 --set sample.count=100 --set container.inner_diameter=0.05
  --set container.height=0.3 --set protocol.lift_distance=0.1)

fail() { echo "$*"; exit 1; }
# no_staging_left DIR: no hidden staging folder of ours is left in DIR.
no_staging_left() { ! ls -A "$1" | grep -q '\.partial-' || fail "staging folder left in $1: $(ls -A "$1")"; }
# expect_refused NAME FRAGMENT ARGS...: exit 2 and FRAGMENT in the message.
expect_refused() {
  local name=$1 fragment=$2
  shift 2
  set +e
  "$@" > /dev/null 2> "$dir/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { cat "$dir/err"; fail "$name: exit $rc, expected 2"; }
  grep -qF -- "$fragment" "$dir/err" || { cat "$dir/err"; fail "$name: message lacks '$fragment'"; }
}

# A user's mydata.partial (a folder) survives a run into mydata/ (trailing separator).
mkdir "$dir/mydata.partial"
echo precious > "$dir/mydata.partial/notes.txt"
"$repose" run P-Steel "${tiny[@]}" --out "$dir/mydata/" > /dev/null
[ "$(cat "$dir/mydata.partial/notes.txt")" = precious ] || fail "run deleted mydata.partial/"
[ -s "$dir/mydata/result.json" ] || fail "run --out mydata/: no mydata/result.json"
[ ! -e "$dir/mydata/.partial" ] || fail "run --out mydata/: results left in mydata/.partial"
no_staging_left "$dir"

# ... and a failed run: exit 3, nothing of the user's lost, nothing of ours left.
echo precious > "$dir/failed.partial"
set +e
"$repose" run P-Steel "${tiny[@]}" "${failing[@]}" --out "$dir/failed" > /dev/null 2> "$dir/err"
rc=$?
set -e
[ "$rc" -eq 3 ] || { cat "$dir/err"; fail "failing run: exit $rc, expected 3"; }
[ "$(cat "$dir/failed.partial")" = precious ] || fail "failed run deleted the file failed.partial"
[ ! -e "$dir/failed" ] || fail "failed run left its folder"
no_staging_left "$dir"

# photo (StagedFolder, as compare): a plain file NAME.partial survives.
echo precious > "$dir/lab.partial"
"$repose" photo "$photo" --mm-per-px 0.7 --out "$dir/lab//" > /dev/null
[ "$(cat "$dir/lab.partial")" = precious ] || fail "photo deleted the file lab.partial"
[ -s "$dir/lab/photo.json" ] || fail "photo --out lab//: no lab/photo.json"
no_staging_left "$dir"

# Paths that cannot be a new output folder: refused before any work, in every command.
mkdir "$dir/cwd"
cd "$dir/cwd"
for out in . .. "" ./ "$dir/cwd/.."; do
  expect_refused "run --out '$out'" "--out" "$repose" run P-Steel "${tiny[@]}" --out "$out"
done
# The other commands share the check (output_folder_path, which StagedFolder uses): one path
# each, and an empty name once.
expect_refused "photo --out ." "--out '.'" "$repose" photo "$photo" --mm-per-px 0.7 --out .
expect_refused "speed-study --out .." "--out '..'" \
  "$repose" speed-study P-Steel --speeds 0.3 --seeds 1 --set sample.count=50 --quiet --out ..
expect_refused "compare --out ''" "--out ''" \
  "$repose" compare "$dir/mydata" "$dir/lab/photo.json" --out ""
expect_refused "measure --out ." "--out '.'" "$repose" measure "$dir/mydata/final.csv" --out .
expect_refused "bench --out DIR/" "--out" "$repose" bench --sizes 300 --steps 5 --out "$dir/cwd/"
[ -z "$(ls -A "$dir/cwd")" ] || fail "refused commands wrote into the current folder: $(ls -A)"
cd "$dir"
no_staging_left "$dir"

# measure never writes over the run's profile.csv: by default it writes RUN/measure/, and a
# second time it refuses (exit 2, naming the folder) rather than overwrite.
cp "$dir/mydata/profile.csv" "$dir/profile-before.csv"
"$repose" measure "$dir/mydata/final.csv" > /dev/null
cmp -s "$dir/mydata/profile.csv" "$dir/profile-before.csv" || fail "measure overwrote the run's profile.csv"
[ ! -e "$dir/mydata/measure.json" ] || fail "measure wrote into the run folder"
[ -s "$dir/mydata/measure/measure.json" ] && [ -s "$dir/mydata/measure/profile.csv" ] ||
  fail "measure: no measure/measure.json and measure/profile.csv"
expect_refused "measure again" "$dir/mydata/measure" "$repose" measure "$dir/mydata/final.csv"
no_staging_left "$dir/mydata"
echo "output folders: ok"
