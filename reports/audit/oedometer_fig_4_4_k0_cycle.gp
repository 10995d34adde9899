# written by dem2d::plot; run `gnuplot oedometer_fig_4_4_k0_cycle.gp` to redraw
reset
set encoding utf8
datafile = 'oedometer_fig_4_4_k0_cycle.dat'
set xlabel 'sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]'
set ylabel 'K0 = sigma_xx / sigma_yy'
set title 'oedometer: fig_4_4_k0_cycle (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'oedometer_fig_4_4_k0_cycle.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: DEM loading (Love-Weber)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: DEM loading (Love-Weber)', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: DEM unloading (Love-Weber)', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: DEM unloading (Love-Weber)'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'oedometer_fig_4_4_k0_cycle.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: DEM loading (Love-Weber)', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: DEM loading (Love-Weber)', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: DEM unloading (Love-Weber)', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: DEM unloading (Love-Weber)'
unset output
