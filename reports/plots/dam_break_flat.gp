# speed versus error of dam_break_flat: rerun with `gnuplot dam_break_flat.gp` in this folder
set terminal pngcairo noenhanced size 900,600
set output "dam_break_flat.png"
set logscale xy
set format y '%.0e'
set xlabel 'wall time [s]'
set ylabel 'error (units in validation.md)'
set title "dam_break_flat: error against wall time, one point per dx"
set key below vertical
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
plot "dam_break_flat.dat" index 0 using 1:2 with linespoints pt 7 lw 2 title "front RMSE Z vs Koshizuka & Oka 1996", \
     "dam_break_flat.dat" index 0 using 1:2:(sprintf('dx %s', stringcolumn(3))) with labels offset 1,0.7 font ',8' notitle, \
     "dam_break_flat.dat" index 1 using 1:2 with linespoints pt 7 lw 2 title "front RMSE Z vs Martin & Moyce 1952, a = 1.125 in", \
     "dam_break_flat.dat" index 2 using 1:2 with linespoints pt 7 lw 2 title "front RMSE Z vs Martin & Moyce 1952, a = 2.25 in"
