set datafile separator ','
set xlabel 'lift speed (m/s)'; set ylabel 'angle of repose (deg)'; set grid
set key outside right; set key noenhanced
set multiplot layout 2,2
set title 'study friction, profile method (mean over seeds)' noenhanced
plot '< grep "^study,medium-cylinder," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#9467bd' title 'medium-cylinder', '< grep "^study,neck-funnel," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#0072b2' title 'neck-funnel', '< grep "^study,squat-cylinder," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#009e73' title 'squat-cylinder', '< grep "^study,tall-cylinder," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#d55e00' title 'tall-cylinder', '< grep "^study,wide-funnel," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#e6ab02' title 'wide-funnel'
set title 'study friction, image method (mean over seeds)' noenhanced
plot '< grep "^study,medium-cylinder," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#9467bd' title 'medium-cylinder', '< grep "^study,neck-funnel," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#0072b2' title 'neck-funnel', '< grep "^study,squat-cylinder," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#009e73' title 'squat-cylinder', '< grep "^study,tall-cylinder," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#d55e00' title 'tall-cylinder', '< grep "^study,wide-funnel," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#e6ab02' title 'wide-funnel'
set title 'low friction, profile method (mean over seeds)' noenhanced
plot '< grep "^low,neck-funnel," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#0072b2' title 'neck-funnel', '< grep "^low,squat-cylinder," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#009e73' title 'squat-cylinder', '< grep "^low,tall-cylinder," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#d55e00' title 'tall-cylinder', '< grep "^low,wide-funnel," geometry.csv' using 3:5 with linespoints lw 2 lc rgb '#e6ab02' title 'wide-funnel'
set title 'low friction, image method (mean over seeds)' noenhanced
plot '< grep "^low,neck-funnel," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#0072b2' title 'neck-funnel', '< grep "^low,squat-cylinder," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#009e73' title 'squat-cylinder', '< grep "^low,tall-cylinder," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#d55e00' title 'tall-cylinder', '< grep "^low,wide-funnel," geometry.csv' using 3:8 with linespoints lw 2 lc rgb '#e6ab02' title 'wide-funnel'
unset multiplot
