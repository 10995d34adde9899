# written by dem2d::plot; run `gnuplot fig_4_10_forces.gp` to redraw
reset
set encoding utf8
datafile = 'fig_4_10_forces.dat'
set xlabel 'sigma_v [kPa]'
set ylabel '|Ft| / (mu Fn): 1 sliding, < 1 locked'
set title 'Fig. 4.10: friction force at the grain-grain contacts, loading then unloading'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_4_10_forces.png'
plot datafile index 0 using 1:2 with lines lw 2 title 'quasi-static |Ft| / (mu Fn), mu = 0.02', datafile index 1 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.02', datafile index 2 using 1:2 with lines lw 2 title 'quasi-static |Ft| / (mu Fn), mu = 0.4', datafile index 3 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.4'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_4_10_forces.svg'
plot datafile index 0 using 1:2 with lines lw 2 title 'quasi-static |Ft| / (mu Fn), mu = 0.02', datafile index 1 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.02', datafile index 2 using 1:2 with lines lw 2 title 'quasi-static |Ft| / (mu Fn), mu = 0.4', datafile index 3 using 1:2 with points pt 6 lw 2 title 'simulation, mu = 0.4'
unset output
