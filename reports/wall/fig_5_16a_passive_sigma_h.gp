# written by dem2d::plot; run `gnuplot fig_5_16a_passive_sigma_h.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_16a_passive_sigma_h.dat'
set xlabel 'S / H'
set ylabel 'sigma_h [kPa]'
set title 'passive'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_16a_passive_sigma_h.png'
plot datafile index 0 using 1:2 with lines lw 2 title '5.0e-04 m/s'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_16a_passive_sigma_h.svg'
plot datafile index 0 using 1:2 with lines lw 2 title '5.0e-04 m/s'
unset output
