#!/usr/bin/env bash
# Tables and plot of a container study made by examples/geometry-study.sh (docs/geometry.md).
# For every run: the profile-method angle, the silhouette angle (the `image` object of the
# run's result.json), the scatter between the four
# directions, the pile's toe radius and height, and the simulated and wall time. Per
# friction and container: the spread and the trend (a least-squares line) over 0.2-0.7 m/s.
#
# usage: examples/geometry-summary.sh OUT_DIR    writes OUT_DIR/runs.csv, OUT_DIR/geometry.csv,
#        OUT_DIR/geometry.png/.svg (+ geometry.gp) and prints markdown tables
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
runs="$out/runs.csv"
echo "friction,container,speed,seed,angle,angle_std,image_angle,wall_seconds,toe_radius,height,simulated_seconds" > "$runs"
failed="$out/failed.csv"
echo "friction,container,failed" > "$failed"
for unit in "$out"/*/; do
  unit=${unit%/}
  name=$(basename "$unit")
  [ -f "$unit/speed.csv" ] || continue
  friction=${name%%-*}; container=${name#*-}
  echo "$friction,$container,$(jq '[.runs[] | select(.ok == false)] | length' "$unit/study.json")" >> "$failed"
  # Each finished run's folder (cases/<case>/<seed>), as study.json names it.
  for r in $(jq -r '.runs[] | select(.ok) | .folder' "$unit/study.json"); do
    res="$unit/$r/result.json"
    speed=$(jq -r '.scenario.protocol.lift_speed' "$res")
    seed=$(jq -r '.scenario.seed' "$res")
    image=$(jq -r '.image.angle.mean // "nan"' "$res")  # the run's silhouettes
    jq -r --arg f "$friction" --arg c "$container" --arg i "$image" \
      '[$f, $c, .scenario.protocol.lift_speed, .scenario.seed, .angle.mean, .angle.std, $i,
        .wall_seconds, .pile.base_radius, .pile.height, .simulated_seconds] | map(tostring) | join(",")' "$res" >> "$runs"
  done
done

# Per friction, container and speed: means over the seeds.
awk -F, 'NR > 1 {
    k = $1 "," $2 "," $3
    if (!(k in n)) order[++m] = k
    n[k]++; a[k] += $5; a2[k] += $5 * $5; s[k] += $6; im[k] += $7; w[k] += $8; toe[k] += $9; h[k] += $10
  }
  END {
    print "friction,container,speed,runs,angle_mean,angle_std_over_seeds,direction_std_mean,image_angle_mean,wall_seconds_mean,toe_radius_mean,height_mean"
    for (i = 1; i <= m; ++i) {
      k = order[i]; c = n[k]; mean = a[k] / c
      var = c > 1 ? (a2[k] - c * mean * mean) / (c - 1) : 0; if (var < 0) var = 0
      printf "%s,%d,%.3f,%.3f,%.3f,%.3f,%.1f,%.4f,%.4f\n", k, c, mean, sqrt(var), s[k] / c, im[k] / c, w[k] / c, toe[k] / c, h[k] / c
    }
  }' "$runs" > "$out/geometry.tmp"
{ head -1 "$out/geometry.tmp"; tail -n +2 "$out/geometry.tmp" | sort -t, -k1,1r -k2,2 -k3,3n; } > "$out/geometry.csv"
rm "$out/geometry.tmp"

speeds=$(tail -n +2 "$out/geometry.csv" | cut -d, -f3 | sort -n -u | tr '\n' ' ')
for what in profile image; do
  col=$([ $what = profile ] && echo 5 || echo 8)
  echo
  echo "Angle ($what method, mean over seeds, deg) against lift speed (m/s):"
  echo
  printf "| friction | container |"; for v in $speeds; do printf " %s |" "$v"; done; echo " spread 0.2-0.7 | trend 0.2-0.7 |"
  printf "|---|---|"; for v in $speeds; do printf -- "---|"; done; echo "---|---|"
  # The trend: a least-squares line through every run in 0.2-0.7 m/s, its change over the
  # band +- the standard error (seed noise averages out in it).
  rcol=$([ $what = profile ] && echo 5 || echo 7)
  awk -F, -v col=$rcol 'NR > 1 && $3 >= 0.2 - 1e-9 && $3 <= 0.7 + 1e-9 && $col == $col + 0 {
      k = $1 " | " $2; n[k]++; sx[k] += $3; sy[k] += $col; sxx[k] += $3 * $3; sxy[k] += $3 * $col; syy[k] += $col * $col }
    END { for (k in n) if (n[k] >= 3) {
        mx = sx[k] / n[k]; my = sy[k] / n[k]; vxx = sxx[k] - n[k] * mx * mx; vxy = sxy[k] - n[k] * mx * my
        vyy = syy[k] - n[k] * my * my; b = vxy / vxx; ss = vyy - b * vxy; if (ss < 0) ss = 0
        printf "%s\t%+.2f +- %.2f\n", k, 0.5 * b, 0.5 * sqrt(ss / (n[k] - 2) / vxx) } }' "$runs" > "$out/trend-$what.tsv"
  awk -F, -v col=$col -v speeds="$speeds" 'FILENAME ~ /trend-/ { split($0, t, "\t"); trend[t[1]] = t[2]; next }
    FNR > 1 {
      k = $1 " | " $2
      if (!(k in seen)) { seen[k] = 1; keys[++n] = k }
      val[k, $3 + 0] = $col
      if ($3 >= 0.2 - 1e-9 && $3 <= 0.7 + 1e-9) {
        if (!(k in lo) || $col < lo[k]) lo[k] = $col
        if (!(k in hi) || $col > hi[k]) hi[k] = $col
      }
    }
    END {
      ns = split(speeds, v, " ")
      for (i = 1; i <= n; ++i) {
        k = keys[i]; line = "| " k " |"
        for (j = 1; j <= ns; ++j) line = line (((k, v[j] + 0) in val) ? sprintf(" %.2f |", val[k, v[j] + 0]) : " – |")
        printf "%s %.2f | %s |\n", line, hi[k] - lo[k], (k in trend) ? trend[k] : "–"
      }
    }' "$out/trend-$what.tsv" "$out/geometry.csv"
done
echo
echo "Per container (all speeds and seeds): scatter of the angle between the four directions of one pile, toe radius, height, simulated time and wall time of one run (two runs at a time on 2 cores), failed runs:"
echo
echo "| friction | container | direction std (deg) | toe radius (m) | height (m) | simulated s per run | wall s per run | failed runs |"
echo "|---|---|---|---|---|---|---|---|"
awk -F, 'FNR == NR { if (FNR > 1) bad[$1 " | " $2] = $3; next }
  FNR > 1 { k = $1 " | " $2; if (!(k in n)) keys[++m] = k; n[k]++; s[k] += $6; t[k] += $9; h[k] += $10; w[k] += $8; sim[k] += $11 }
  END { for (i = 1; i <= m; ++i) { k = keys[i]; printf "| %s | %.2f | %.3f | %.3f | %.2f | %.0f | %d |\n", k, s[k] / n[k], t[k] / n[k], h[k] / n[k], sim[k] / n[k], w[k] / n[k], bad[k] } }' "$failed" "$runs"

# One colour per container in every panel.
declare -A colour=([tall-cylinder]='#d55e00' [medium-cylinder]='#9467bd' [squat-cylinder]='#009e73'
                   [wide-funnel]='#e6ab02' [neck-funnel]='#0072b2')
{
  echo "set datafile separator ','"
  echo "set xlabel 'lift speed (m/s)'; set ylabel 'angle of repose (deg)'; set grid"
  echo "set key outside right; set key noenhanced"
  echo "set multiplot layout 2,2"
  for f in study low; do
    for what in profile image; do
      col=$([ $what = profile ] && echo 5 || echo 8)
      echo "set title '$f friction, $what method (mean over seeds)' noenhanced"
      plot="plot"
      for c in $(tail -n +2 "$out/geometry.csv" | grep "^$f," | cut -d, -f2 | awk '!s[$0]++'); do
        plot="$plot '< grep \"^$f,$c,\" geometry.csv' using 3:$col with linespoints lw 2 lc rgb '${colour[$c]:-#555555}' title '$c',"
      done
      [ "$plot" = plot ] && plot="plot NaN notitle"  # this friction setting not run (yet)
      echo "${plot%,}"
    done
  done
  echo "unset multiplot"
} > "$out/geometry.gp"
if command -v gnuplot >/dev/null; then
  (cd "$out" && gnuplot -e "set terminal pngcairo size 1500,900 font 'sans,10'; set output 'geometry.png'" geometry.gp \
     && gnuplot -e "set terminal svg size 1500,900 font 'sans,10'; set output 'geometry.svg'" geometry.gp)
fi
echo
echo "wrote $runs, $out/geometry.csv, $out/geometry.gp$( [ -f "$out/geometry.png" ] && echo ', geometry.png, geometry.svg')"
