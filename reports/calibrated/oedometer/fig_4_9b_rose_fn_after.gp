# written by dem2d::plot; run `gnuplot fig_4_9b_rose_fn_after.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_9b_rose_fn_after.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'mean normal force [N/m] per 10 deg of normal direction (0 deg: normal along x), at rest after the cycle'
set xrange [-26.3598749:26.3598749]
set yrange [-26.3598749:26.3598749]
set object 1 circle at 0,0 size 5.4916406 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '5.49' at 5.30451749,1.42134118 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 10.9832812 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '11' at 10.609035,2.84268235 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 16.4749218 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '16.5' at 15.9135525,4.26402353 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 21.9665624 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '22' at 21.2180699,5.68536471 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 21.9665624,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 24.1632187,0 center
set arrow 11 from 0,0 to 19.0236011,10.9832812 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 20.9259612,12.0816093 center
set arrow 13 from 0,0 to 10.9832812,19.0236011 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 12.0816093,20.9259612 center
set arrow 15 from 0,0 to 1.34506402e-15,21.9665624 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 1.47957042e-15,24.1632187 center
set arrow 17 from 0,0 to -10.9832812,19.0236011 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -12.0816093,20.9259612 center
set arrow 19 from 0,0 to -19.0236011,10.9832812 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -20.9259612,12.0816093 center
set arrow 21 from 0,0 to -21.9665624,2.69012803e-15 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -24.1632187,2.95914084e-15 center
set arrow 23 from 0,0 to -19.0236011,-10.9832812 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -20.9259612,-12.0816093 center
set arrow 25 from 0,0 to -10.9832812,-19.0236011 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -12.0816093,-20.9259612 center
set arrow 27 from 0,0 to -4.03519205e-15,-21.9665624 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -4.43871126e-15,-24.1632187 center
set arrow 29 from 0,0 to 10.9832812,-19.0236011 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 12.0816093,-20.9259612 center
set arrow 31 from 0,0 to 19.0236011,-10.9832812 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 20.9259612,-12.0816093 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_9b_rose_fn_after.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_9b_rose_fn_after.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
