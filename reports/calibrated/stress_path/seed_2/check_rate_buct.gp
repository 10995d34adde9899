# written by dem2d::plot; run `gnuplot check_rate_buct.gp` to redraw
reset
set encoding utf8
datafile = 'check_rate_buct.dat'
set xlabel 'lateral strain [%]'
set ylabel 'q [kPa]'
set title 'BUCT from 307 kPa at two unloading rates'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'check_rate_buct.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'r = 2 1/s', datafile index 1 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'r = 1 1/s'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'check_rate_buct.svg'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'r = 2 1/s', datafile index 1 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'r = 1 1/s'
unset output
