# written by dem2d::plot; run `gnuplot fig_4_6b_anisotropy.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_6b_anisotropy.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'F = Phi_xx / Phi_yy (> 1: more normals along x)'
set title 'Degree of fabric anisotropy (thesis Fig. 4.6b)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_6b_anisotropy.png'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'loading', datafile index 1 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'unloading', datafile index 2 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'F = 1'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_6b_anisotropy.svg'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'loading', datafile index 1 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'unloading', datafile index 2 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'F = 1'
unset output
