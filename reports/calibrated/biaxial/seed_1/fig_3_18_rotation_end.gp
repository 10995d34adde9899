# written by dem2d::plot; run `gnuplot fig_3_18_rotation_end.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_18_rotation_end.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [-3.17594485:90.6120805]
set yrange [44.083634:134.442942]
set title 's3_100kPa: accumulated rotation at eps_a = 30.0 %'
unset key
set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')
set cbrange [-5.31954071:5.31954071]
set cblabel 'accumulated rotation [rad]'
set style fill solid 1.0 border lc rgb '#606060'

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_18_rotation_end.png'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_3_18_rotation_end.pdf'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
