# written by dem2d::plot; run `gnuplot fig_4_7_normal_bands.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_7_normal_bands.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'grain-grain contacts in the band'
set title 'Contacts by normal direction (thesis Fig. 4.7)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_7_normal_bands.png'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'normals 0-10 deg from x (thesis ''vertical contacts''), loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'normals 0-10 deg, unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'normals 80-90 deg from x (thesis ''horizontal contacts''), loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'normals 80-90 deg, unloading'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_7_normal_bands.svg'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'normals 0-10 deg from x (thesis ''vertical contacts''), loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'normals 0-10 deg, unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'normals 80-90 deg from x (thesis ''horizontal contacts''), loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'normals 80-90 deg, unloading'
unset output
