# written by dem2d::plot; run `gnuplot fig_3_14_friction_tanb.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_14_friction_tanb.dat'
set xlabel 'time [s]'
set ylabel 'Fs / P,  tan(beta)'
set title 'Fig. 3.14a: friction force and tan(beta), plate turned at 0.5 rad/s then held'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_14_friction_tanb.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'Fs / P (simulation)', datafile index 1 using 1:2 with lines lw 2 title 'tan(beta)', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic sin(beta) (Fs = P sin beta)', datafile index 3 using 1:2 with lines dt 2 lc rgb 'gray' lw 2 title 'mu_s', datafile index 4 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn / P, steady sliding'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_14_friction_tanb.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'Fs / P (simulation)', datafile index 1 using 1:2 with lines lw 2 title 'tan(beta)', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic sin(beta) (Fs = P sin beta)', datafile index 3 using 1:2 with lines dt 2 lc rgb 'gray' lw 2 title 'mu_s', datafile index 4 using 1:2 with lines dt 2 lw 2 title '(2 mu_k - mu_s) Fn / P, steady sliding'
unset output
