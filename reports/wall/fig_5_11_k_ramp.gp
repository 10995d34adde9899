# written by dem2d::plot; run `gnuplot fig_5_11_k_ramp.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_11_k_ramp.dat'
set xlabel 'sigma_v = q_u [kPa]'
set ylabel 'K'
set title 'K against the chain''s load'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_11_k_ramp.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'K = sigma_h / q_u', datafile index 1 using 1:2 with lines lw 2 title '0.5'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_11_k_ramp.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'K = sigma_h / q_u', datafile index 1 using 1:2 with lines lw 2 title '0.5'
unset output
