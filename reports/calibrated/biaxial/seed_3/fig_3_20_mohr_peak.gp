# written by dem2d::plot; run `gnuplot fig_3_20_mohr_peak.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_20_mohr_peak.dat'
set size ratio -1
set xrange [0:470.083]
set yrange [0:210.428]
set xlabel 'normal stress sigma [kPa]'
set ylabel 'shear stress tau [kPa]'
set title 'Mohr circles at peak'
set grid
set key below

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_20_mohr_peak.png'
plot datafile index 0 using 1:2 with lines lw 2 dt 1 lc rgb '#1b9e77' title 'sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lw 2 dt 1 lc rgb '#d95f02' title 'sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#7570b3' title 'sigma_3 = 150 kPa', datafile index 3 using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'envelope: phi = 29.43 deg, c = -1.73 kPa', datafile index 4 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_3_20_mohr_peak.pdf'
plot datafile index 0 using 1:2 with lines lw 2 dt 1 lc rgb '#1b9e77' title 'sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lw 2 dt 1 lc rgb '#d95f02' title 'sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#7570b3' title 'sigma_3 = 150 kPa', datafile index 3 using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'envelope: phi = 29.43 deg, c = -1.73 kPa', datafile index 4 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle
unset output
