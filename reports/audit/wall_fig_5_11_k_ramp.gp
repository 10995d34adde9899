# written by dem2d::plot; run `gnuplot wall_fig_5_11_k_ramp.gp` to redraw
reset
set encoding utf8
datafile = 'wall_fig_5_11_k_ramp.dat'
set xlabel 'sigma_v = q_u [kPa]'
set ylabel 'K'
set title 'wall: fig_5_11_k_ramp (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'wall_fig_5_11_k_ramp.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: K = sigma_h / q_u', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: K = sigma_h / q_u'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'wall_fig_5_11_k_ramp.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: K = sigma_h / q_u', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: K = sigma_h / q_u'
unset output
