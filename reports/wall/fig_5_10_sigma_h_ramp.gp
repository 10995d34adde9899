# written by dem2d::plot; run `gnuplot fig_5_10_sigma_h_ramp.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_10_sigma_h_ramp.dat'
set xlabel 'sigma_v = q_u [kPa]'
set ylabel 'sigma_h [kPa]'
set title 'lateral pressure as g_c rises, walls fixed'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_10_sigma_h_ramp.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'retaining wall', datafile index 1 using 1:2 with lines lw 2 title 'far wall', datafile index 2 using 1:2 with lines lw 2 title 'K = 0.5'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_10_sigma_h_ramp.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'retaining wall', datafile index 1 using 1:2 with lines lw 2 title 'far wall', datafile index 2 using 1:2 with lines lw 2 title 'K = 0.5'
unset output
