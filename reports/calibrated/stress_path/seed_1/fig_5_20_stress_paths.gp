# written by dem2d::plot; run `gnuplot fig_5_20_stress_paths.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_20_stress_paths.dat'
set xlabel 'p = (sigma_1 + sigma_3) / 2 [kPa]'
set ylabel 'q = sigma_1 - sigma_3 [kPa]'
set title 'measured stress paths (thesis Fig. 5.20)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_20_stress_paths.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'CBCT 50 kPa (OA)', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x1b9e77 lw 2 title 'BUCT 147.0 kPa (OE)', datafile index 2 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'CBCT 100 kPa (OA)', datafile index 3 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT 301.5 kPa (OE)', datafile index 4 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT 150 kPa (OA)', datafile index 5 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT 452.4 kPa (OE)'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_20_stress_paths.svg'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'CBCT 50 kPa (OA)', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x1b9e77 lw 2 title 'BUCT 147.0 kPa (OE)', datafile index 2 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'CBCT 100 kPa (OA)', datafile index 3 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT 301.5 kPa (OE)', datafile index 4 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT 150 kPa (OA)', datafile index 5 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT 452.4 kPa (OE)'
unset output
