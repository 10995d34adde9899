# written by dem2d::plot; run `gnuplot fig_4_9a_rose_fn_initial.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_9a_rose_fn_initial.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'mean normal force [N/m] per 10 deg of normal direction (0 deg: normal along x), at rest before loading'
set xrange [-16.8369724:16.8369724]
set yrange [-16.8369724:16.8369724]
set object 1 circle at 0,0 size 3.50770258 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '3.51' at 3.38818051,0.907860231 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 7.01540515 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '7.02' at 6.77636102,1.81572046 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 10.5231077 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '10.5' at 10.1645415,2.72358069 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 14.0308103 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '14' at 13.552722,3.63144092 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 14.0308103,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 15.4338913,0 center
set arrow 11 from 0,0 to 12.1510382,7.01540515 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 13.366142,7.71694567 center
set arrow 13 from 0,0 to 7.01540515,12.1510382 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 7.71694567,13.366142 center
set arrow 15 from 0,0 to 8.59139346e-16,14.0308103 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 9.45053281e-16,15.4338913 center
set arrow 17 from 0,0 to -7.01540515,12.1510382 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -7.71694567,13.366142 center
set arrow 19 from 0,0 to -12.1510382,7.01540515 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -13.366142,7.71694567 center
set arrow 21 from 0,0 to -14.0308103,1.71827869e-15 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -15.4338913,1.89010656e-15 center
set arrow 23 from 0,0 to -12.1510382,-7.01540515 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -13.366142,-7.71694567 center
set arrow 25 from 0,0 to -7.01540515,-12.1510382 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -7.71694567,-13.366142 center
set arrow 27 from 0,0 to -2.57741804e-15,-14.0308103 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -2.83515984e-15,-15.4338913 center
set arrow 29 from 0,0 to 7.01540515,-12.1510382 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 7.71694567,-13.366142 center
set arrow 31 from 0,0 to 12.1510382,-7.01540515 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 13.366142,-7.71694567 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_9a_rose_fn_initial.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_9a_rose_fn_initial.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
