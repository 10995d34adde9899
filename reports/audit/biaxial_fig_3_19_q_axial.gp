# written by dem2d::plot; run `gnuplot biaxial_fig_3_19_q_axial.gp` to redraw
reset
set encoding utf8
datafile = 'biaxial_fig_3_19_q_axial.dat'
set xlabel 'axial strain [%]'
set ylabel 'deviatoric stress q = sigma_1 - sigma_3 [kPa]'
set title 'biaxial: fig_3_19_q_axial (dashed: baseline, solid: now)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'biaxial_fig_3_19_q_axial.png'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: sigma_3 = 50 kPa', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: sigma_3 = 100 kPa', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: sigma_3 = 100 kPa', datafile index 4 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: sigma_3 = 150 kPa', datafile index 5 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: sigma_3 = 150 kPa'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'biaxial_fig_3_19_q_axial.svg'
plot datafile index 0 using 1:2 with lines dt 2 lc rgb 'dark-blue' lw 2 title 'baseline: sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lc rgb 'dark-blue' lw 2 title 'now: sigma_3 = 50 kPa', datafile index 2 using 1:2 with lines dt 2 lc rgb 'dark-red' lw 2 title 'baseline: sigma_3 = 100 kPa', datafile index 3 using 1:2 with lines lc rgb 'dark-red' lw 2 title 'now: sigma_3 = 100 kPa', datafile index 4 using 1:2 with lines dt 2 lc rgb 'dark-green' lw 2 title 'baseline: sigma_3 = 150 kPa', datafile index 5 using 1:2 with lines lc rgb 'dark-green' lw 2 title 'now: sigma_3 = 150 kPa'
unset output
