# written by dem2d::plot; run `gnuplot fig_5_19a_passive_layers.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_19a_passive_layers.dat'
set xlabel 'lateral pressure [kPa]'
set ylabel 'height above the wall base [mm]'
set title 'passive'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_19a_passive_layers.png'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with linespoints pt 7 lw 2 title 'S_p/H = 0.01', datafile index 2 using 1:2 with linespoints pt 7 lw 2 title 'S_p/H = 0.03'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_19a_passive_layers.svg'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with linespoints pt 7 lw 2 title 'S_p/H = 0.01', datafile index 2 using 1:2 with linespoints pt 7 lw 2 title 'S_p/H = 0.03'
unset output
