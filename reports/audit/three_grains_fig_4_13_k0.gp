# written by dem2d::plot; run `gnuplot three_grains_fig_4_13_k0.gp` to redraw
reset
set encoding utf8
datafile = 'three_grains_fig_4_13_k0.dat'
set xlabel 'sigma_v [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'three_grains: fig_4_13_k0 (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'three_grains_fig_4_13_k0.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: simulation, mu = 0', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: simulation, mu = 0', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: simulation, mu = 0.02', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: simulation, mu = 0.02'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'three_grains_fig_4_13_k0.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: simulation, mu = 0', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: simulation, mu = 0', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: simulation, mu = 0.02', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: simulation, mu = 0.02'
unset output
