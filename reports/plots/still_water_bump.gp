# speed versus error of still_water_bump: rerun with `gnuplot still_water_bump.gp` in this folder
set terminal pngcairo noenhanced size 900,600
set output "still_water_bump.png"
set logscale xy
set format y '%.0e'
set xlabel 'wall time [s]'
set ylabel 'error (units in validation.md)'
set title "still_water_bump: error against wall time, one point per dx"
set key below vertical
set grid
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
plot "still_water_bump.dat" index 0 using 1:2 with linespoints pt 7 lw 2 title "still water max |u|/sqrt(gH)", \
     "still_water_bump.dat" index 0 using 1:2:(sprintf('dx %s', stringcolumn(3))) with labels offset 1,0.7 font ',8' notitle, \
     "still_water_bump.dat" index 1 using 1:2 with linespoints pt 7 lw 2 title "still water max |p - rho g (H - y)|/(rho g H)", \
     "still_water_bump.dat" index 2 using 1:2 with linespoints pt 7 lw 2 title "still water surface spread / dx"
