# written by dem2d::plot; run `gnuplot fig_5_23_mohr.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_23_mohr.dat'
set size ratio -1
set xrange [0:470.083]
set yrange [0:211.371]
set xlabel 'normal stress sigma [kPa]'
set ylabel 'shear stress tau [kPa]'
set title 'Mohr circles at failure: CBCT (peak) and BUCT (largest q)'
set grid
set key below

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_23_mohr.png'
plot datafile index 0 using 1:2 with lines lw 2 dt 1 lc rgb '#1b9e77' title 'CBCT peak: sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lw 2 dt 1 lc rgb '#d95f02' title 'CBCT peak: sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#7570b3' title 'CBCT peak: sigma_3 = 150 kPa', datafile index 3 using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'CBCT peak: envelope: phi = 29.43 deg, c = -1.73 kPa', datafile index 4 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle, datafile index 5 using 1:2 with lines lw 2 dt 2 lc rgb '#1b9e77' title 'BUCT at q_max: sigma_0 = 142.5 kPa', datafile index 6 using 1:2 with lines lw 2 dt 2 lc rgb '#d95f02' title 'BUCT at q_max: sigma_0 = 290.7 kPa', datafile index 7 using 1:2 with lines lw 2 dt 2 lc rgb '#7570b3' title 'BUCT at q_max: sigma_0 = 435.3 kPa', datafile index 8 using 1:2 with lines lw 2 dt 3 lc rgb 'black' title 'BUCT at q_max: envelope: phi = 29.57 deg, c = -1.98 kPa', datafile index 9 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_23_mohr.svg'
plot datafile index 0 using 1:2 with lines lw 2 dt 1 lc rgb '#1b9e77' title 'CBCT peak: sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lw 2 dt 1 lc rgb '#d95f02' title 'CBCT peak: sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lw 2 dt 1 lc rgb '#7570b3' title 'CBCT peak: sigma_3 = 150 kPa', datafile index 3 using 1:2 with lines lw 2 dt 2 lc rgb 'black' title 'CBCT peak: envelope: phi = 29.43 deg, c = -1.73 kPa', datafile index 4 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle, datafile index 5 using 1:2 with lines lw 2 dt 2 lc rgb '#1b9e77' title 'BUCT at q_max: sigma_0 = 142.5 kPa', datafile index 6 using 1:2 with lines lw 2 dt 2 lc rgb '#d95f02' title 'BUCT at q_max: sigma_0 = 290.7 kPa', datafile index 7 using 1:2 with lines lw 2 dt 2 lc rgb '#7570b3' title 'BUCT at q_max: sigma_0 = 435.3 kPa', datafile index 8 using 1:2 with lines lw 2 dt 3 lc rgb 'black' title 'BUCT at q_max: envelope: phi = 29.57 deg, c = -1.98 kPa', datafile index 9 using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle
unset output
