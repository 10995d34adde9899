# written by dem2d::plot; run `gnuplot fig_5_22_volumetric.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_22_volumetric.dat'
set xlabel 'axial strain (CBCT) or lateral strain (BUCT) [%]'
set ylabel 'volumetric strain (dilation > 0) [%]'
set title 'volumetric strain, CBCT and BUCT'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_22_volumetric.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'CBCT 50 kPa, against axial strain', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x1b9e77 lw 2 title 'BUCT 147.0 kPa, against lateral strain', datafile index 2 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'CBCT 100 kPa, against axial strain', datafile index 3 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT 301.5 kPa, against lateral strain', datafile index 4 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT 150 kPa, against axial strain', datafile index 5 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT 452.4 kPa, against lateral strain'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_22_volumetric.svg'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'CBCT 50 kPa, against axial strain', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x1b9e77 lw 2 title 'BUCT 147.0 kPa, against lateral strain', datafile index 2 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'CBCT 100 kPa, against axial strain', datafile index 3 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT 301.5 kPa, against lateral strain', datafile index 4 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT 150 kPa, against axial strain', datafile index 5 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT 452.4 kPa, against lateral strain'
unset output
