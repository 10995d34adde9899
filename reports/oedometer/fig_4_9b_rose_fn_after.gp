# written by dem2d::plot; run `gnuplot fig_4_9b_rose_fn_after.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_9b_rose_fn_after.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'mean normal force [N/m] per 10 deg of normal direction (0 deg: normal along x), at rest after the cycle'
set xrange [-26.624616:26.624616]
set yrange [-26.624616:26.624616]
set object 1 circle at 0,0 size 5.546795 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '5.55' at 5.35779255,1.43561619 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 11.09359 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '11.1' at 10.7155851,2.87123237 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 16.640385 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '16.6' at 16.0733776,4.30684856 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 22.18718 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '22.2' at 21.4311702,5.74246475 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 22.18718,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 24.405898,0 center
set arrow 11 from 0,0 to 19.2146615,11.09359 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 21.1361277,12.202949 center
set arrow 13 from 0,0 to 11.09359,19.2146615 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 12.202949,21.1361277 center
set arrow 15 from 0,0 to 1.35857295e-15,22.18718 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 1.49443024e-15,24.405898 center
set arrow 17 from 0,0 to -11.09359,19.2146615 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -12.202949,21.1361277 center
set arrow 19 from 0,0 to -19.2146615,11.09359 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -21.1361277,12.202949 center
set arrow 21 from 0,0 to -22.18718,2.7171459e-15 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -24.405898,2.98886049e-15 center
set arrow 23 from 0,0 to -19.2146615,-11.09359 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -21.1361277,-12.202949 center
set arrow 25 from 0,0 to -11.09359,-19.2146615 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -12.202949,-21.1361277 center
set arrow 27 from 0,0 to -4.07571885e-15,-22.18718 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -4.48329073e-15,-24.405898 center
set arrow 29 from 0,0 to 11.09359,-19.2146615 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 12.202949,-21.1361277 center
set arrow 31 from 0,0 to 19.2146615,-11.09359 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 21.1361277,-12.202949 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_9b_rose_fn_after.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_9b_rose_fn_after.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
