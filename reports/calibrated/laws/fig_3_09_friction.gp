# written by dem2d::plot; run `gnuplot fig_3_09_friction.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_09_friction.dat'
set xlabel 'relative displacement [nm]'
set ylabel 'friction force Fs [N/m]'
set title 'Fig. 3.9: driven grain, V = 1e-5 m/s, stick-slip law'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_09_friction.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic sawtooth (eq. 3.5-3.8)', datafile index 2 using 1:2 with lines dt 2 lw 2 title 'mu_s Fn', datafile index 3 using 1:2 with lines dt 2 lw 2 title 'mu_k Fn (mean)', datafile index 4 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_09_friction.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic sawtooth (eq. 3.5-3.8)', datafile index 2 using 1:2 with lines dt 2 lw 2 title 'mu_s Fn', datafile index 3 using 1:2 with lines dt 2 lw 2 title 'mu_k Fn (mean)', datafile index 4 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn'
unset output
