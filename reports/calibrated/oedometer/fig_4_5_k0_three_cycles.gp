# written by dem2d::plot; run `gnuplot fig_4_5_k0_three_cycles.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_5_k0_three_cycles.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'K0 through three cycles 10 - 200 - 10 kPa (thesis Fig. 4.5)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_5_k0_three_cycles.png'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'cycle 1 loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'cycle 1 unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'cycle 2 loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'cycle 2 unloading', datafile index 4 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'cycle 3 loading', datafile index 5 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'cycle 3 unloading'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_5_k0_three_cycles.svg'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'cycle 1 loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'cycle 1 unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'cycle 2 loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'cycle 2 unloading', datafile index 4 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'cycle 3 loading', datafile index 5 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'cycle 3 unloading'
unset output
