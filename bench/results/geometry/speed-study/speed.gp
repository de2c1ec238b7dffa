# Angle of repose against lift speed: each run (points) and the mean over seeds
# (line); the band of the spread shaded. Data: speed.csv, speed-mean.csv.
set datafile separator ','
set title 'P-Steel: angle against lift speed' noenhanced
set xlabel 'lift speed (m/s)'
set ylabel 'angle of repose (deg)'
set grid
set key top right
set object 1 rect from first 0.2, graph 0 to first 0.7, graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid 1.0 noborder
plot 'speed.csv' skip 1 using 1:3 with points pt 7 ps 0.8 lc rgb '#888888' title 'runs (seeds)', \
     'speed-mean.csv' skip 1 using 1:3:4 with yerrorlines lw 2 pt 5 lc rgb '#1f4e9c' title 'profile method: mean +- std over seeds', \
     'speed-mean.csv' skip 1 using 1:7 with linespoints lw 2 pt 9 lc rgb '#c0392b' title 'silhouettes: mean over seeds'
