# written by dem2d::plot; run `gnuplot buct_control.gp` to redraw
reset
set encoding utf8
datafile = 'buct_control.dat'
set xlabel 'time since the start of unloading [s]'
set ylabel 'stress [kPa]'
set title 'BUCT from 301.5 kPa: stress control until failure, then the capped lateral speed'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'buct_control.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'target of the lateral walls', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'sigma_3 measured (lateral walls)', datafile index 2 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'sigma_1 measured (platens)', datafile index 3 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'lateral strain x 1000 kPa'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'buct_control.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'target of the lateral walls', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'sigma_3 measured (lateral walls)', datafile index 2 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'sigma_1 measured (platens)', datafile index 3 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'lateral strain x 1000 kPa'
unset output
