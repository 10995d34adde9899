# written by dem2d::plot; run `gnuplot fig_4_12_anisotropy.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_12_anisotropy.dat'
set xlabel 'sigma_v [kPa]'
set ylabel 'F = Phi_xx / Phi_yy'
set title 'Fig. 4.12: structural anisotropy through the cycle'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_12_anisotropy.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'cot^2(alpha), mu = 0 (eq. 4.11)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'mu = 0.02, (1) locked loading', datafile index 2 using 1:2 with lines lc rgb 'red' lw 2 title 'mu = 0.02, (2) sliding loading', datafile index 3 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'mu = 0.02, (3) locked unloading', datafile index 4 using 1:2 with lines lc rgb 'orange' lw 2 title 'mu = 0.02, (4) sliding unloading', datafile index 5 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.4', datafile index 6 using 1:2 with points pt 7 ps 1.2 lw 2 title 'simulation, mu = 0', datafile index 7 using 1:2 with points pt 6 ps 1.5 lw 2 title 'simulation, mu = 0.02', datafile index 8 using 1:2 with points pt 4 ps 1.5 lw 2 title 'simulation, mu = 0.4'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_12_anisotropy.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'cot^2(alpha), mu = 0 (eq. 4.11)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'mu = 0.02, (1) locked loading', datafile index 2 using 1:2 with lines lc rgb 'red' lw 2 title 'mu = 0.02, (2) sliding loading', datafile index 3 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'mu = 0.02, (3) locked unloading', datafile index 4 using 1:2 with lines lc rgb 'orange' lw 2 title 'mu = 0.02, (4) sliding unloading', datafile index 5 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.4', datafile index 6 using 1:2 with points pt 7 ps 1.2 lw 2 title 'simulation, mu = 0', datafile index 7 using 1:2 with points pt 6 ps 1.5 lw 2 title 'simulation, mu = 0.02', datafile index 8 using 1:2 with points pt 4 ps 1.5 lw 2 title 'simulation, mu = 0.4'
unset output
