# written by dem2d::plot; run `gnuplot fig_4_6a_fabric.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_6a_fabric.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'fabric tensor components (eq. 4.8)'
set title 'Fabric through the cycle (thesis Fig. 4.6a)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_6a_fabric.png'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'Phi_xx (normals along x: thesis ''vertical contacts''), loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'Phi_xx, unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'Phi_yy (normals along y: thesis ''horizontal contacts''), loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'Phi_yy, unloading'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_6a_fabric.svg'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'Phi_xx (normals along x: thesis ''vertical contacts''), loading', datafile index 1 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'Phi_xx, unloading', datafile index 2 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'Phi_yy (normals along y: thesis ''horizontal contacts''), loading', datafile index 3 using 1:2 with lines dt 2 lc rgb 'dark-orange' lw 2 title 'Phi_yy, unloading'
unset output
