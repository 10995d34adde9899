# written by dem2d::plot; run `gnuplot fig_5_19b_active_layers.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_19b_active_layers.dat'
set xlabel 'lateral pressure [kPa]'
set ylabel 'height above the wall base [mm]'
set title 'active'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_19b_active_layers.png'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with linespoints pt 7 lw 2 title 'S_a/H = 0.001'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_19b_active_layers.svg'
plot datafile index 0 using 1:2 with linespoints pt 7 lw 2 title 'at rest', datafile index 1 using 1:2 with linespoints pt 7 lw 2 title 'S_a/H = 0.001'
unset output
