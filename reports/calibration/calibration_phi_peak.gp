# written by dem2d::plot; run `gnuplot calibration_phi_peak.gp` to redraw
reset
set encoding utf8
datafile = 'calibration_phi_peak.dat'
set xlabel 'materials.sand.psi [-]'
set ylabel 'phi_peak [deg]'
set key outside right top box
set grid
set xrange [0.1475:0.2025]
set title 'calibration of materials.sand.psi on the biaxial phi_peak (3 seeds, full size)'
set arrow from 0.17218415094339604,graph 0 to 0.17218415094339604,graph 1 nohead dt 3 lc rgb 0x666666
set label 'root 0.1722' at 0.17218415094339604,graph 0.05 offset 1,0

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'calibration_phi_peak.png'
plot datafile index 0 using 1:2:3:4 with yerrorbars pt 7 lc rgb 0x1b9e77 title 'ensemble mean, 95 % interval', datafile index 1 using 1:2 with points pt 1 lc rgb 0x7570b3 title 'each seed', 29.86 with lines dt 2 lw 2 lc rgb 0xd95f02 title 'thesis: phi_peak = 29.86'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'calibration_phi_peak.svg'
plot datafile index 0 using 1:2:3:4 with yerrorbars pt 7 lc rgb 0x1b9e77 title 'ensemble mean, 95 % interval', datafile index 1 using 1:2 with points pt 1 lc rgb 0x7570b3 title 'each seed', 29.86 with lines dt 2 lw 2 lc rgb 0xd95f02 title 'thesis: phi_peak = 29.86'
unset output
