# written by dem2d::plot; run `gnuplot fig_5_15b_rotation.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_15b_rotation.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [21.7972388:193.408529]
set yrange [4.02746968:117.352902]
set title 'passive: rotation since the start, S/H = 0.050'
unset key
set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')
set cbrange [-0.185335316:0.185335316]
set cblabel 'accumulated rotation [rad]'
set style fill solid 1.0 border lc rgb '#606060'

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_15b_rotation.png'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_5_15b_rotation.pdf'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
