# written by dem2d::plot; run `gnuplot fig_3_16_gsd.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_16_gsd.dat'
set xlabel 'd [mm]'
set ylabel 'cumulative area fraction'
set title 'grain size distribution'
set xrange [0.98:2.02]
set yrange [0:1.05]
set grid
set key top left box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_16_gsd.png'
plot datafile index 1 using 1:2 with lines lw 3 lc rgb '#e08214' title 'target h(x), Voivret et al. 2007', datafile index 0 using 1:2 with steps lw 1.5 lc rgb '#2d004b' title 'sample (4006 grains)'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_3_16_gsd.pdf'
plot datafile index 1 using 1:2 with lines lw 3 lc rgb '#e08214' title 'target h(x), Voivret et al. 2007', datafile index 0 using 1:2 with steps lw 1.5 lc rgb '#2d004b' title 'sample (4006 grains)'
unset output
