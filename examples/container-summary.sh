#!/usr/bin/env bash
# Tables of a container study made by examples/container-study.sh (docs/geometry.md). Every
# replicate's final.csv is measured again by `repose measure` (so the study's runs can be read
# with the current measurement), and per folder the script prints the number of replicates,
# the mean angle with its 95 % interval and seed-to-seed std (profile, eight directions), the
# silhouettes' mean and std, the settled fill and final pile height (their ratio < 1: the
# pile formed by flow), and the wall seconds of a one-thread run.
#
# A second table gives every estimator's mean and seed std per folder: the profile's eight
# and four directions, the surface (cone) fit, the silhouettes' line and bell inflection.
#
# For the speed stage (folders speed/<candidate>/v<speed>), a third table gives each
# candidate's trend over 0.2-0.7 m/s: a least-squares line through every replicate's angle,
# its change over the 0.5 m/s with its standard error, and the spread of the speeds' means.
#
# usage: examples/container-summary.sh OUT_DIR [FOLDER_GLOB]   writes OUT_DIR/replicates.csv
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
glob=${2:-*}
repose=${REPOSE:-build/repose}
rows="$out/replicates.csv"
echo "folder,seed,angle,four,cone_fit,image_angle,bell_angle,settled_height,height,wall_seconds" > "$rows"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
while IFS= read -r res; do
  dir=$(dirname "$res")
  folder=${dir#"$out"/}
  folder=${folder%/replicates/*}
  seed=$(basename "$dir")
  rm -rf "$tmp/m"
  "$repose" measure "$dir/final.csv" --axis 0,0 --out "$tmp/m" > /dev/null
  m="$tmp/m/measure.json"
  echo "$folder,$seed,$(jq -r '[.angle.mean, .angle.four_directions, .angle.cone_fit,
      (.image.angle.mean // "nan"), (.image.angle.gaussian.mean // "nan")] | map(tostring) |
      join(",")' "$m"),$(jq -r '[.pile.settled_height, .pile.height, .wall_seconds] |
      map(tostring) | join(",")' "$res")" >> "$rows"
done < <(find "$out" -path "$out/$glob/replicates/*/result.json" -not -path '*/.*' | sort)

# Per folder: mean, 95 % interval (Student t), seed std; silhouettes; heights; cost.
awk -F, '
  function t95(df) {  # two-sided 95 % Student t quantiles
    split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228", t, " ")
    return df <= 10 ? t[df] : 1.96 + 2.4 / df
  }
  NR > 1 && $3 != "nan" && $3 != "null" {
    k = $1
    if (!(k in n)) order[++m] = k
    n[k]++; a[k] += $3; a2[k] += $3 * $3; f[k] += $4; c[k] += $5
    i[k] += $6; i2[k] += $6 * $6; s[k] += $8; h[k] += $9; w[k] += $10
  }
  END {
    print "| folder | n | angle (8 directions) [95 %] | seed std | four | silhouettes (std) | settled / final height (m) | ratio | wall s |"
    print "|---|---|---|---|---|---|---|---|---|"
    for (j = 1; j <= m; j++) {
      k = order[j]; N = n[k]; mean = a[k] / N
      sd = N > 1 ? sqrt((a2[k] - N * mean * mean) / (N - 1)) : 0
      im = i[k] / N; isd = N > 1 ? sqrt((i2[k] - N * im * im) / (N - 1)) : 0
      half = N > 1 ? t95(N - 1) * sd / sqrt(N) : 0
      printf "| %s | %d | %.2f [%.2f, %.2f] | %.2f | %.2f | %.2f (%.2f) | %.4f / %.4f | %.2f | %.1f |\n",
        k, N, mean, mean - half, mean + half, sd, f[k] / N, im, isd, s[k] / N, h[k] / N,
        h[k] / s[k], w[k] / N
    }
  }' "$rows"

echo
awk -F, '
  NR > 1 {
    k = $1
    if (!(k in n)) order[++m] = k
    n[k]++
    for (c = 3; c <= 7; c++) if ($c != "nan" && $c != "null") { s[k, c] += $c; s2[k, c] += $c * $c; q[k, c]++ }
  }
  END {
    print "| folder | n | eight directions | four directions | cone fit | silhouettes line | bell inflection |"
    print "|---|---|---|---|---|---|---|"
    for (j = 1; j <= m; j++) {
      k = order[j]; line = sprintf("| %s | %d |", k, n[k])
      for (c = 3; c <= 7; c++) {
        N = q[k, c]
        if (N < 2) { line = line " – |"; continue }
        mean = s[k, c] / N; sd = sqrt((s2[k, c] - N * mean * mean) / (N - 1))
        line = line sprintf(" %.2f ± %.2f |", mean, sd)
      }
      print line
    }
  }' "$rows"

echo
awk -F, '
  NR > 1 && $1 ~ /^speed\// && $3 != "nan" {
    split($1, part, "/"); c = part[2]; v = substr(part[3], 2) + 0
    if (!(c in n)) order[++m] = c
    for (e = 0; e < 2; e++) {  # 0: profile (8 directions), 1: silhouettes
      y = e == 0 ? $3 : $6
      if (y == "nan") continue
      k = c SUBSEP e
      n[k]++; sx[k] += v; sy[k] += y; sxx[k] += v * v; sxy[k] += v * y; syy[k] += y * y
      ms[k, v] += y; mn[k, v]++
      if (!((k, v) in seen)) { seen[k, v] = 1; speeds[k] = speeds[k] " " v }
    }
    n[c] = 1
  }
  END {
    print "| candidate | estimator | replicates | change over 0.2-0.7 m/s (deg) | spread of the speed means (deg) |"
    print "|---|---|---|---|---|"
    for (j = 1; j <= m; j++) for (e = 0; e < 2; e++) {
      c = order[j]; k = c SUBSEP e; N = n[k]
      if (N < 3) continue
      mx = sx[k] / N; my = sy[k] / N
      Sxx = sxx[k] - N * mx * mx; Sxy = sxy[k] - N * mx * my; Syy = syy[k] - N * my * my
      if (Sxx <= 1e-12) { printf "| %s | %s | %d | none (one speed) | none |\n", c, e == 0 ? "profile" : "silhouettes", N; continue }
      b = Sxy / Sxx; se = sqrt((Syy - b * Sxy) / (N - 2) / Sxx)
      lo = 1e9; hi = -1e9; ns = split(speeds[k], vs, " ")
      for (i = 1; i <= ns; i++) { mean = ms[k, vs[i]] / mn[k, vs[i]]; if (mean < lo) lo = mean; if (mean > hi) hi = mean }
      printf "| %s | %s | %d | %+.2f ± %.2f | %.2f |\n", c, e == 0 ? "profile" : "silhouettes", N, 0.5 * b, 0.5 * se, hi - lo
    }
  }' "$rows"
