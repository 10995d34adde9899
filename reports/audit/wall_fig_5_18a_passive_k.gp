# written by dem2d::plot; run `gnuplot wall_fig_5_18a_passive_k.gp` to redraw
reset
set encoding utf8
datafile = 'wall_fig_5_18a_passive_k.dat'
set xlabel 'S / H'
set ylabel 'K_p = sigma_h / q_u'
set title 'wall: fig_5_18a_passive_k (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'wall_fig_5_18a_passive_k.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: 5.0e-04 m/s', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: 5.0e-04 m/s', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: 2.5e-04 m/s (rate check)', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: 2.5e-04 m/s (rate check)'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'wall_fig_5_18a_passive_k.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: 5.0e-04 m/s', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: 5.0e-04 m/s', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: 2.5e-04 m/s (rate check)', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: 2.5e-04 m/s (rate check)'
unset output
