# written by dem2d::plot; run `gnuplot fig_5_18a_passive_k.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_18a_passive_k.dat'
set xlabel 'S / H'
set ylabel 'K_p = sigma_h / q_u'
set title 'passive'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_18a_passive_k.png'
plot datafile index 0 using 1:2 with lines lw 2 title '5.0e-04 m/s'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_18a_passive_k.svg'
plot datafile index 0 using 1:2 with lines lw 2 title '5.0e-04 m/s'
unset output
