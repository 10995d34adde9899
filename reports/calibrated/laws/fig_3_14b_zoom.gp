# written by dem2d::plot; run `gnuplot fig_3_14b_zoom.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_14b_zoom.dat'
set xlabel 'time after the plate stops [ms]'
set ylabel 'friction force Fs [N/m]'
set title 'Fig. 3.14b: transition, stick-slip and steady sliding at tan(beta) = mu_s'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_14b_zoom.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'Fs (simulation)', datafile index 1 using 1:2 with lines dt 2 lw 2 title 'mu_s Fn', datafile index 2 using 1:2 with lines dt 2 lw 2 title 'mu_k Fn', datafile index 3 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_14b_zoom.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'Fs (simulation)', datafile index 1 using 1:2 with lines dt 2 lw 2 title 'mu_s Fn', datafile index 2 using 1:2 with lines dt 2 lw 2 title 'mu_k Fn', datafile index 3 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn'
unset output
