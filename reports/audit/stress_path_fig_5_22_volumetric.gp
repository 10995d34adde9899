# written by dem2d::plot; run `gnuplot stress_path_fig_5_22_volumetric.gp` to redraw
reset
set encoding utf8
datafile = 'stress_path_fig_5_22_volumetric.dat'
set xlabel 'axial strain (CBCT) or lateral strain (BUCT) [%]'
set ylabel 'volumetric strain (dilation > 0) [%]'
set title 'stress_path: fig_5_22_volumetric (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'stress_path_fig_5_22_volumetric.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: CBCT 50 kPa, against axial strain', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: CBCT 50 kPa, against axial strain', datafile index 2 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: BUCT 127.8 kPa, against lateral strain', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: CBCT 100 kPa, against axial strain', datafile index 4 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: CBCT 100 kPa, against axial strain', datafile index 5 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'now: BUCT 265.4 kPa, against lateral strain', datafile index 6 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'baseline: CBCT 150 kPa, against axial strain', datafile index 7 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'now: CBCT 150 kPa, against axial strain', datafile index 8 using 1:2 with lines lc rgb 'black' lw 2 title 'now: BUCT 392.2 kPa, against lateral strain'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'stress_path_fig_5_22_volumetric.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: CBCT 50 kPa, against axial strain', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: CBCT 50 kPa, against axial strain', datafile index 2 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: BUCT 127.8 kPa, against lateral strain', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: CBCT 100 kPa, against axial strain', datafile index 4 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: CBCT 100 kPa, against axial strain', datafile index 5 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'now: BUCT 265.4 kPa, against lateral strain', datafile index 6 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'baseline: CBCT 150 kPa, against axial strain', datafile index 7 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'now: CBCT 150 kPa, against axial strain', datafile index 8 using 1:2 with lines lc rgb 'black' lw 2 title 'now: BUCT 392.2 kPa, against lateral strain'
unset output
