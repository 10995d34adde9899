# written by dem2d::plot; run `gnuplot fig_4_13_k0.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_13_k0.dat'
set xlabel 'sigma_v [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'Fig. 4.13a: K0 through a loading-unloading cycle, low friction'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_13_k0.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'cot^2(alpha), mu = 0 (eq. 4.10)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'mu = 0.02, (1) locked loading', datafile index 2 using 1:2 with lines lc rgb 'red' lw 2 title 'mu = 0.02, (2) sliding loading', datafile index 3 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'mu = 0.02, (3) locked unloading', datafile index 4 using 1:2 with lines lc rgb 'orange' lw 2 title 'mu = 0.02, (4) sliding unloading', datafile index 5 using 1:2 with points pt 7 ps 1.2 lw 2 title 'simulation, mu = 0', datafile index 6 using 1:2 with points pt 6 ps 1.5 lw 2 title 'simulation, mu = 0.02'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_13_k0.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'cot^2(alpha), mu = 0 (eq. 4.10)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'mu = 0.02, (1) locked loading', datafile index 2 using 1:2 with lines lc rgb 'red' lw 2 title 'mu = 0.02, (2) sliding loading', datafile index 3 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'mu = 0.02, (3) locked unloading', datafile index 4 using 1:2 with lines lc rgb 'orange' lw 2 title 'mu = 0.02, (4) sliding unloading', datafile index 5 using 1:2 with points pt 7 ps 1.2 lw 2 title 'simulation, mu = 0', datafile index 6 using 1:2 with points pt 6 ps 1.5 lw 2 title 'simulation, mu = 0.02'
unset output
