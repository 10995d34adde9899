# written by dem2d::plot; run `gnuplot fig_4_4_k0_cycle.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_4_k0_cycle.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'K0 through one cycle 10 - 100 - 10 kPa (thesis Fig. 4.4)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_4_k0_cycle.png'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'DEM loading (Love-Weber)', datafile index 1 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'DEM unloading (Love-Weber)', datafile index 2 using 1:2 with lines dt 3 lc rgb 'dark-green' lw 2 title 'walls, loading', datafile index 3 using 1:2 with lines dt 3 lc rgb 'dark-orange' lw 2 title 'walls, unloading', datafile index 4 using 1:2 with lines lc rgb 'gray' lw 2 title 'half rate', datafile index 5 using 1:2 with lines lc rgb 'gray' lw 2 notitle, datafile index 6 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'Jaky / Mayne-Kulhawy (eq. 4.3), phi = 30', datafile index 7 using 1:2 with lines dt 2 lc rgb 'dark-grey' lw 2 title 'Mayne-Kulhawy, phi = 29.8 (biaxial study)', datafile index 8 using 1:2 with lines dt 4 lc rgb 'dark-violet' lw 2 title 'Zeng-Ni (eq. 4.4), a = 0.9, b = 0.8', datafile index 9 using 1:2 with lines lc rgb 'magenta' lw 2 title 'Zeng-Ni fitted, a = 0.920, b = 1.013'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_4_k0_cycle.svg'
plot datafile index 0 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'DEM loading (Love-Weber)', datafile index 1 using 1:2 with lines lc rgb 'dark-orange' lw 2 title 'DEM unloading (Love-Weber)', datafile index 2 using 1:2 with lines dt 3 lc rgb 'dark-green' lw 2 title 'walls, loading', datafile index 3 using 1:2 with lines dt 3 lc rgb 'dark-orange' lw 2 title 'walls, unloading', datafile index 4 using 1:2 with lines lc rgb 'gray' lw 2 title 'half rate', datafile index 5 using 1:2 with lines lc rgb 'gray' lw 2 notitle, datafile index 6 using 1:2 with lines dt 2 lc rgb 'black' lw 2 title 'Jaky / Mayne-Kulhawy (eq. 4.3), phi = 30', datafile index 7 using 1:2 with lines dt 2 lc rgb 'dark-grey' lw 2 title 'Mayne-Kulhawy, phi = 29.8 (biaxial study)', datafile index 8 using 1:2 with lines dt 4 lc rgb 'dark-violet' lw 2 title 'Zeng-Ni (eq. 4.4), a = 0.9, b = 0.8', datafile index 9 using 1:2 with lines lc rgb 'magenta' lw 2 title 'Zeng-Ni fitted, a = 0.920, b = 1.013'
unset output
