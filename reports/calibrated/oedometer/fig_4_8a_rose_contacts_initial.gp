# written by dem2d::plot; run `gnuplot fig_4_8a_rose_contacts_initial.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_8a_rose_contacts_initial.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'contacts per 10 deg of normal direction (0 deg: normal along x), at rest before loading'
set xrange [-562.8:562.8]
set yrange [-562.8:562.8]
set object 1 circle at 0,0 size 117.25 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '117' at 113.254803,30.346533 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 234.5 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '234' at 226.509606,60.6930661 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 351.75 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '352' at 339.764409,91.0395991 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 469 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '469' at 453.019213,121.386132 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 469,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 515.9,0 center
set arrow 11 from 0,0 to 406.165914,234.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 446.782506,257.95 center
set arrow 13 from 0,0 to 234.5,406.165914 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 257.95,446.782506 center
set arrow 15 from 0,0 to 2.87179674e-14,469 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 3.15897642e-14,515.9 center
set arrow 17 from 0,0 to -234.5,406.165914 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -257.95,446.782506 center
set arrow 19 from 0,0 to -406.165914,234.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -446.782506,257.95 center
set arrow 21 from 0,0 to -469,5.74359349e-14 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -515.9,6.31795284e-14 center
set arrow 23 from 0,0 to -406.165914,-234.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -446.782506,-257.95 center
set arrow 25 from 0,0 to -234.5,-406.165914 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -257.95,-446.782506 center
set arrow 27 from 0,0 to -8.61539023e-14,-469 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -9.47692926e-14,-515.9 center
set arrow 29 from 0,0 to 234.5,-406.165914 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 257.95,-446.782506 center
set arrow 31 from 0,0 to 406.165914,-234.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 446.782506,-257.95 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_8a_rose_contacts_initial.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_8a_rose_contacts_initial.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
