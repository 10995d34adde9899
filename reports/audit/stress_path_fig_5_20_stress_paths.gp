# written by dem2d::plot; run `gnuplot stress_path_fig_5_20_stress_paths.gp` to redraw
reset
set encoding utf8
datafile = 'stress_path_fig_5_20_stress_paths.dat'
set xlabel 'p = (sigma_1 + sigma_3) / 2 [kPa]'
set ylabel 'q = sigma_1 - sigma_3 [kPa]'
set title 'stress_path: fig_5_20_stress_paths (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'stress_path_fig_5_20_stress_paths.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: CBCT 50 kPa (OA)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: CBCT 50 kPa (OA)', datafile index 2 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: BUCT 127.8 kPa (OE)', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: CBCT 100 kPa (OA)', datafile index 4 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: CBCT 100 kPa (OA)', datafile index 5 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'now: BUCT 265.4 kPa (OE)', datafile index 6 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'baseline: CBCT 150 kPa (OA)', datafile index 7 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'now: CBCT 150 kPa (OA)', datafile index 8 using 1:2 with lines lc rgb 'black' lw 2 title 'now: BUCT 392.2 kPa (OE)'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'stress_path_fig_5_20_stress_paths.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: CBCT 50 kPa (OA)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: CBCT 50 kPa (OA)', datafile index 2 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: BUCT 127.8 kPa (OE)', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: CBCT 100 kPa (OA)', datafile index 4 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: CBCT 100 kPa (OA)', datafile index 5 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'now: BUCT 265.4 kPa (OE)', datafile index 6 using 1:2 with lines dt 2 lc rgb 'dark-violet' lw 2 title 'baseline: CBCT 150 kPa (OA)', datafile index 7 using 1:2 with lines lc rgb 'dark-violet' lw 2 title 'now: CBCT 150 kPa (OA)', datafile index 8 using 1:2 with lines lc rgb 'black' lw 2 title 'now: BUCT 392.2 kPa (OE)'
unset output
