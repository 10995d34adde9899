# written by dem2d::plot; run `gnuplot fig_4_8b_rose_contacts_after.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_8b_rose_contacts_after.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'contacts per 10 deg of normal direction (0 deg: normal along x), at rest after the cycle'
set xrange [-498:498]
set yrange [-498:498]
set object 1 circle at 0,0 size 103.75 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '104' at 100.214804,26.8524759 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 207.5 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '208' at 200.429609,53.7049519 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 311.25 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '311' at 300.644413,80.5574278 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 415 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '415' at 400.859218,107.409904 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 415,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 456.5,0 center
set arrow 11 from 0,0 to 359.400543,207.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 395.340597,228.25 center
set arrow 13 from 0,0 to 207.5,359.400543 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 228.25,395.340597 center
set arrow 15 from 0,0 to 2.54114211e-14,415 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 2.79525632e-14,456.5 center
set arrow 17 from 0,0 to -207.5,359.400543 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -228.25,395.340597 center
set arrow 19 from 0,0 to -359.400543,207.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -395.340597,228.25 center
set arrow 21 from 0,0 to -415,5.08228422e-14 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -456.5,5.59051264e-14 center
set arrow 23 from 0,0 to -359.400543,-207.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -395.340597,-228.25 center
set arrow 25 from 0,0 to -207.5,-359.400543 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -228.25,-395.340597 center
set arrow 27 from 0,0 to -7.62342632e-14,-415 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -8.38576896e-14,-456.5 center
set arrow 29 from 0,0 to 207.5,-359.400543 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 228.25,-395.340597 center
set arrow 31 from 0,0 to 359.400543,-207.5 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 395.340597,-228.25 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_8b_rose_contacts_after.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_8b_rose_contacts_after.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
