#!/usr/bin/env bash
# The measurement's estimators on DEM-made surfaces of known slope: rough cones draped with a
# sample material (`repose cone`, src/scenes/draped_cone.hpp), several angles and seeds, one
# one-thread run at a time. Writes into OUT:
#   runs.tsv       one row per run: angle, seed, the poured layer's own slope and depths, the
#                  five estimators, wall seconds
#   summary.md     per angle and estimator: bias (mean measured - cone angle) with its 95 %
#                  interval, seed sd, n; the same over all angles
#   stability.tsv  build/measure-stability on every final.csv (axis shifted 0.1 d in eight
#                  directions, directions turned 7.5-37.5 deg): the largest change per run
#   a<ANGLE>/s<SEED>/  each run's final.csv, cone.json, profile.csv
#
# usage: bench/draped-cones.sh [OUT=runs/draped-cones-<timestamp>]
#   SCENARIO=P-Steel   the preset or .toml whose material is poured (C-Steel: coke)
#   ANGLES="15 20 25 30 35 40"   SEEDS=5   DRAPE=1 (d)   CONE_HEIGHT=6 (d)
#   SET="key=value ..."          --set options for the scenario (e.g. contact.rolling=edem_rvd)
#   REPOSE=build/repose  STABILITY=build/measure-stability
# The same OUT again runs only what is missing.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$ROOT/bench/common.sh"
show_help_if_asked "$0" "${1:-}"
OUT=${1:-$ROOT/runs/draped-cones-$(date +%Y%m%d-%H%M%S)}
SCENARIO=${SCENARIO:-P-Steel}
ANGLES=${ANGLES:-15 20 25 30 35 40}
SEEDS=${SEEDS:-5}
DRAPE=${DRAPE:-1}
CONE_HEIGHT=${CONE_HEIGHT:-6}
REPOSE=${REPOSE:-$ROOT/build/repose}
STABILITY=${STABILITY:-$ROOT/build/measure-stability}
sets=()
for kv in ${SET:-}; do sets+=(--set "$kv"); done
[[ -x $REPOSE && -x $STABILITY ]] || { echo "build repose and measure-stability first" >&2; exit 2; }
mkdir -p "$OUT"

for angle in $ANGLES; do
  for ((seed = 1; seed <= SEEDS; ++seed)); do
    dir=$OUT/a$angle/s$seed
    [[ -f $dir/cone.json ]] && continue
    mkdir -p "$OUT/a$angle"
    echo "[$(date +%T)] cone $angle deg, seed $seed" >&2
    "$REPOSE" cone "$SCENARIO" "${sets[@]}" --angle "$angle" --seed "$seed" --drape "$DRAPE" \
      --cone-height "$CONE_HEIGHT" --threads 1 --out "$dir" > "$OUT/a$angle/s$seed.log"
  done
done

# The stability of every estimator on every surface, about the cone's axis from the plate.
files=()
for angle in $ANGLES; do
  for ((seed = 1; seed <= SEEDS; ++seed)); do files+=("$OUT/a$angle/s$seed/final.csv"); done
done
"$STABILITY" --keep-frozen --base-z 0 --axis 0,0 "${files[@]}" > "$OUT/stability.tsv"

/usr/bin/python3 - "$OUT" $ANGLES <<'EOF'
import json, math, sys, pathlib
out = pathlib.Path(sys.argv[1]); angles = sys.argv[2:]
names = [("profile", "profile (64 directions), the headline"), ("four_directions", "four-direction profile"),
         ("surface_fit", "surface (cone) fit"), ("silhouettes_line", "silhouettes' line"),
         ("bell_inflection", "bell inflection")]
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 15: 2.131, 20: 2.086, 25: 2.060, 30: 2.042}
def t975(dof):
    keys = sorted(k for k in T975 if k <= dof)
    return T975[keys[-1]] if keys else float("nan")
def stats(v):
    v = [x for x in v if x is not None and math.isfinite(x)]
    n = len(v)
    if n == 0: return (float("nan"),) * 3 + (0,)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else float("nan")
    return m, sd, t975(n - 1) * sd / math.sqrt(n) if n > 1 else float("nan"), n
rows, err = [], {k: {} for k, _ in names}
for a in angles:
    for f in sorted((out / f"a{a}").glob("s*/cone.json")):
        j = json.load(open(f))
        e = j["estimators"]
        rows.append([a, j["seed"], j["drape"]["angle"], j["drape"]["depth_top"], j["drape"]["depth_foot"]]
                    + [e[k]["angle"] for k, _ in names] + [j["wall_seconds"]])
        for k, _ in names: err[k].setdefault(a, []).append(e[k]["error"])
with open(out / "runs.tsv", "w") as t:
    t.write("angle\tseed\tdrape_slope\tdrape_depth_top_m\tdrape_depth_foot_m\t"
            + "\t".join(k for k, _ in names) + "\twall_seconds\n")
    for r in rows: t.write("\t".join("" if x is None else str(x) for x in r) + "\n")
fmt = lambda m, h: f"{m:+.2f} ± {h:.2f}" if math.isfinite(h) else f"{m:+.2f}"
with open(out / "summary.md", "w") as s:
    s.write("Bias (mean measured − cone angle) ± its 95 % half-interval, and the seed sd, in degrees\n\n")
    s.write("| estimator | " + " | ".join(f"{a}°" for a in angles) + " | all angles |\n")
    s.write("|---|" + "---|" * (len(angles) + 1) + "\n")
    for k, label in names:
        cells = []
        for a in angles:
            m, sd, h, n = stats(err[k].get(a, []))
            cells.append(f"{fmt(m, h)} (sd {sd:.2f})")
        m, sd, h, n = stats([x for a in angles for x in err[k].get(a, [])])
        cells.append(f"{fmt(m, h)} (sd {sd:.2f}, n {n})")
        s.write(f"| {label} | " + " | ".join(cells) + " |\n")
    s.write("\nThe poured layer's own slope minus the cone angle (its top in the cone's frame):\n\n")
    for a in angles:
        v = [r[2] - float(a) for r in rows if r[0] == a and r[2] is not None]
        m, sd, h, n = stats(v)
        s.write(f"- {a}°: {fmt(m, h)} (sd {sd:.2f}, n {n})\n")
print((out / "summary.md").read_text())
EOF
