# written by dem2d::plot; run `gnuplot fig_4_8b_rose_contacts_after.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_8b_rose_contacts_after.dat'
set size ratio -1
unset border
unset tics
unset key
set title 'contacts per 10 deg of normal direction (0 deg: normal along x), at rest after the cycle'
set xrange [-494.4:494.4]
set yrange [-494.4:494.4]
set object 1 circle at 0,0 size 103 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 2 '103' at 99.4903601,26.6583616 left tc rgb '#606060' font ',10'
set object 3 circle at 0,0 size 206 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 4 '206' at 198.98072,53.3167233 left tc rgb '#606060' font ',10'
set object 5 circle at 0,0 size 309 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 6 '309' at 298.47108,79.9750849 left tc rgb '#606060' font ',10'
set object 7 circle at 0,0 size 412 fs empty border lc rgb '#b0b0b0' dt 2 lw 1 back
set label 8 '412' at 397.96144,106.633447 left tc rgb '#606060' font ',10'
set arrow 9 from 0,0 to 412,0 nohead lc rgb '#c0c0c0' lw 1 back
set label 10 '0°' at 453.2,0 center
set arrow 11 from 0,0 to 356.802466,206 nohead lc rgb '#c0c0c0' lw 1 back
set label 12 '30°' at 392.482713,226.6 center
set arrow 13 from 0,0 to 206,356.802466 nohead lc rgb '#c0c0c0' lw 1 back
set label 14 '60°' at 226.6,392.482713 center
set arrow 15 from 0,0 to 2.52277241e-14,412 nohead lc rgb '#c0c0c0' lw 1 back
set label 16 '90°' at 2.77504965e-14,453.2 center
set arrow 17 from 0,0 to -206,356.802466 nohead lc rgb '#c0c0c0' lw 1 back
set label 18 '120°' at -226.6,392.482713 center
set arrow 19 from 0,0 to -356.802466,206 nohead lc rgb '#c0c0c0' lw 1 back
set label 20 '150°' at -392.482713,226.6 center
set arrow 21 from 0,0 to -412,5.04554481e-14 nohead lc rgb '#c0c0c0' lw 1 back
set label 22 '180°' at -453.2,5.55009929e-14 center
set arrow 23 from 0,0 to -356.802466,-206 nohead lc rgb '#c0c0c0' lw 1 back
set label 24 '210°' at -392.482713,-226.6 center
set arrow 25 from 0,0 to -206,-356.802466 nohead lc rgb '#c0c0c0' lw 1 back
set label 26 '240°' at -226.6,-392.482713 center
set arrow 27 from 0,0 to -7.56831722e-14,-412 nohead lc rgb '#c0c0c0' lw 1 back
set label 28 '270°' at -8.32514894e-14,-453.2 center
set arrow 29 from 0,0 to 206,-356.802466 nohead lc rgb '#c0c0c0' lw 1 back
set label 30 '300°' at 226.6,-392.482713 center
set arrow 31 from 0,0 to 356.802466,-206 nohead lc rgb '#c0c0c0' lw 1 back
set label 32 '330°' at 392.482713,-226.6 center

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_8b_rose_contacts_after.png'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_8b_rose_contacts_after.svg'
plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid 0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5
unset output
