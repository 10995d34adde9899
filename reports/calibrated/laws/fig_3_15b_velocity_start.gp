# written by dem2d::plot; run `gnuplot fig_3_15b_velocity_start.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_15b_velocity_start.dat'
set xlabel 'time after the plate stops [ms]'
set ylabel 'down-slope velocity [mm/s]'
set title 'Fig. 3.15: the first milliseconds (transition, stick-slip, steady sliding)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_15b_velocity_start.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 2 lw 2 title 'g (sin b - mu_k cos b): mean friction mu_k Fn', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'g (sin b - (2 mu_k - mu_s) cos b): steady sliding'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_15b_velocity_start.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 2 lw 2 title 'g (sin b - mu_k cos b): mean friction mu_k Fn', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'g (sin b - (2 mu_k - mu_s) cos b): steady sliding'
unset output
