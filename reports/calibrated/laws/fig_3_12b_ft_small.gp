# written by dem2d::plot; run `gnuplot fig_3_12b_ft_small.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_12b_ft_small.dat'
set xlabel 'time [s]'
set ylabel 'grain-grain tangential force holding grain 1 [N/m]'
set title 'Fig. 3.12b: visco-plastic and spring laws'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_12b_ft_small.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 1 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 2 using 1:2 with lines lw 2 title 'stick-slip', datafile index 3 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_12b_ft_small.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'visco-plastic', datafile index 1 using 1:2 with lines lw 2 title 'visco-elastic', datafile index 2 using 1:2 with lines lw 2 title 'stick-slip', datafile index 3 using 1:2 with lines lw 2 title 'visco-plastic, e = 20.3713 um'
unset output
