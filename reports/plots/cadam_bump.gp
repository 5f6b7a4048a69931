# speed versus error of cadam_bump: rerun with `gnuplot cadam_bump.gp` in this folder
set terminal pngcairo noenhanced size 900,600
set output "cadam_bump.png"
set logscale xy
set format y '%.0e'
set xlabel 'wall time [s]'
set ylabel 'error (units in validation.md)'
set title "cadam_bump: error against wall time, one point per dx"
set key below vertical
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
plot "cadam_bump.dat" index 0 using 1:2 with linespoints pt 7 lw 2 title "gauge G10 RMSE vs measured (Zhou et al. 2004) [m]", \
     "cadam_bump.dat" index 0 using 1:2:(sprintf('dx %s', stringcolumn(3))) with labels offset 1,0.7 font ',8' notitle, \
     "cadam_bump.dat" index 1 using 1:2 with linespoints pt 7 lw 2 title "gauge G20 RMSE vs measured (Zhou et al. 2004) [m]"
