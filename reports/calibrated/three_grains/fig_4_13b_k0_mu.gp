# written by dem2d::plot; run `gnuplot fig_4_13b_k0_mu.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_13b_k0_mu.dat'
set xlabel 'sigma_v [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'Fig. 4.13b: K0 loops for several friction coefficients'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_13b_k0_mu.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'quasi-static, mu = 0', datafile index 1 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.02', datafile index 2 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.05', datafile index 3 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.1', datafile index 4 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.2', datafile index 5 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.4', datafile index 6 using 1:2 with points pt 4 lw 2 title 'simulation, mu = 0', datafile index 7 using 1:2 with points pt 5 lw 2 title 'simulation, mu = 0.02', datafile index 8 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.05', datafile index 9 using 1:2 with points pt 7 lw 2 title 'simulation, mu = 0.1', datafile index 10 using 1:2 with points pt 8 lw 2 title 'simulation, mu = 0.2', datafile index 11 using 1:2 with points pt 9 lw 2 title 'simulation, mu = 0.4'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_13b_k0_mu.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'quasi-static, mu = 0', datafile index 1 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.02', datafile index 2 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.05', datafile index 3 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.1', datafile index 4 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.2', datafile index 5 using 1:2 with lines lw 2 title 'quasi-static, mu = 0.4', datafile index 6 using 1:2 with points pt 4 lw 2 title 'simulation, mu = 0', datafile index 7 using 1:2 with points pt 5 lw 2 title 'simulation, mu = 0.02', datafile index 8 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.05', datafile index 9 using 1:2 with points pt 7 lw 2 title 'simulation, mu = 0.1', datafile index 10 using 1:2 with points pt 8 lw 2 title 'simulation, mu = 0.2', datafile index 11 using 1:2 with points pt 9 lw 2 title 'simulation, mu = 0.4'
unset output
