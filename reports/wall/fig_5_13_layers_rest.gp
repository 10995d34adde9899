# written by dem2d::plot; run `gnuplot fig_5_13_layers_rest.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_13_layers_rest.dat'
set xlabel 'lateral pressure [kPa]'
set ylabel 'height above the wall base [mm]'
set title 'at rest, q_u = 30.6 kPa'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_13_layers_rest.png'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with lines lw 2 title 'mean'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_13_layers_rest.svg'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with lines lw 2 title 'mean'
unset output
