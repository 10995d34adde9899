# written by dem2d::plot; run `gnuplot fig_5_15a_displacement.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_15a_displacement.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [21.7972388:193.408529]
set yrange [4.02746968:117.352902]
set title 'active: displacement since the start (wall: 0.60 mm)'
unset key
set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')
set cbrange [-0.600326625:0.600326625]
set cblabel 'displacement [mm]'
set style fill solid 1.0 border lc rgb '#606060'

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_15a_displacement.png'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_5_15a_displacement.pdf'
plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
