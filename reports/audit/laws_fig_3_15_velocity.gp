# written by dem2d::plot; run `gnuplot laws_fig_3_15_velocity.gp` to redraw
reset
set encoding utf8
datafile = 'laws_fig_3_15_velocity.dat'
set xlabel 'time after the plate stops [ms]'
set ylabel 'down-slope velocity [mm/s]'
set title 'laws: fig_3_15_velocity (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'laws_fig_3_15_velocity.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: simulation', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: simulation'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'laws_fig_3_15_velocity.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: simulation', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: simulation'
unset output
