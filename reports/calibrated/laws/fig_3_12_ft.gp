# written by dem2d::plot; run `gnuplot fig_3_12_ft.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_12_ft.dat'
set xlabel 'time [s]'
set ylabel 'grain-grain tangential force holding grain 1 [N/m]'
set title 'Fig. 3.12: grain-grain tangential force'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_12_ft.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'Coulomb (band of each 1.3 ms)', datafile index 1 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 2 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 3 using 1:2 with lines lw 2 title 'stick-slip', datafile index 4 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_12_ft.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'Coulomb (band of each 1.3 ms)', datafile index 1 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 2 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 3 using 1:2 with lines lw 2 title 'stick-slip', datafile index 4 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um'
unset output
