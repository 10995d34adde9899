# written by dem2d::plot; run `gnuplot laws_fig_3_11_height.gp` to redraw
reset
set encoding utf8
datafile = 'laws_fig_3_11_height.dat'
set xlabel 'time [s]'
set ylabel 'height of grain 1 above the floor, y1 - r [mm]'
set title 'laws: fig_3_11_height (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'laws_fig_3_11_height.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: Coulomb', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: Coulomb', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: visco-plastic', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: visco-plastic', datafile index 4 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: stick-slip', datafile index 5 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: stick-slip'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'laws_fig_3_11_height.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: Coulomb', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: Coulomb', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: visco-plastic', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: visco-plastic', datafile index 4 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: stick-slip', datafile index 5 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: stick-slip'
unset output
