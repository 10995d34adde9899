# written by dem2d::plot; run `gnuplot fig_4_11b_assembly_100kPa.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_11b_assembly_100kPa.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [-2.45493957:2.45493957]
set yrange [-0.318454167:10.3005375]
set title 'Fig. 4.11: at 100 kPa, mu = 0.4'
unset key
set style fill solid 1.0 border lc rgb '#404040'
unset colorbox

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_11b_assembly_100kPa.png'
plot datafile index 0 using 1:2:3 with circles lc rgb '#d9c9a3' lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_11b_assembly_100kPa.svg'
plot datafile index 0 using 1:2:3 with circles lc rgb '#d9c9a3' lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
