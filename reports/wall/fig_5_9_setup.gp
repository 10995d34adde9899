# written by dem2d::plot; run `gnuplot fig_5_9_setup.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_9_setup.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [21.7972388:193.408529]
set yrange [4.02746968:117.352902]
set title 'backfill and chain at rest, q_u = 30.6 kPa'
unset key
set style fill solid 1.0 border lc rgb '#404040'
unset colorbox

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_9_setup.png'
plot datafile index 0 using 1:2:3 with circles lc rgb '#d9c9a3' lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_5_9_setup.pdf'
plot datafile index 0 using 1:2:3 with circles lc rgb '#d9c9a3' lw 0.5, datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'
unset output
