# written by dem2d::plot; run `gnuplot fig_3_11_height.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_11_height.dat'
set xlabel 'time [s]'
set ylabel 'height of grain 1 above the floor, y1 - r [mm]'
set title 'Fig. 3.11: two grains in a tray (r = 5 mm)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_11_height.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'Coulomb', datafile index 1 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 2 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 3 using 1:2 with lines lw 2 title 'stick-slip', datafile index 4 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um', datafile index 5 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'floor'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_11_height.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'Coulomb', datafile index 1 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 2 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 3 using 1:2 with lines lw 2 title 'stick-slip', datafile index 4 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um', datafile index 5 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'floor'
unset output
