# speed versus error of lid_driven_cavity: rerun with `gnuplot lid_driven_cavity.gp` in this folder
set terminal pngcairo noenhanced size 900,600
set output "lid_driven_cavity.png"
set logscale xy
set format y '%.0e'
set xlabel 'wall time [s]'
set ylabel 'error (units in validation.md)'
set title "lid_driven_cavity: error against wall time, one point per dx"
set key below vertical
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
plot "lid_driven_cavity.dat" index 0 using 1:2 with linespoints pt 7 lw 2 title "cavity u_rmse (t_end = 30 s)", \
     "lid_driven_cavity.dat" index 0 using 1:2:(sprintf('dx %s', stringcolumn(3))) with labels offset 1,0.7 font ',8' notitle, \
     "lid_driven_cavity.dat" index 1 using 1:2 with linespoints pt 7 lw 2 title "cavity v_rmse (t_end = 30 s)", \
     "lid_driven_cavity.dat" index 2 using 1:2 with linespoints pt 7 lw 2 title "cavity u_rmse (t_end = 40 s)", \
     "lid_driven_cavity.dat" index 3 using 1:2 with linespoints pt 7 lw 2 title "cavity v_rmse (t_end = 40 s)"
