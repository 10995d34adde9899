# written by dem2d::plot; run `gnuplot fig_3_09_slip.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_09_slip.dat'
set xlabel 'relative displacement [nm]'
set ylabel 'slip (displacement - spring) [nm]'
set title 'Fig. 3.9: slip of the driven grain'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_09_slip.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic staircase'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_3_09_slip.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'simulation', datafile index 1 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'analytic staircase'
unset output
