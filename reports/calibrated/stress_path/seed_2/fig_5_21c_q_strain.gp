# written by dem2d::plot; run `gnuplot fig_5_21c_q_strain.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_21c_q_strain.dat'
set xlabel 'axial strain (CBCT) or lateral strain (BUCT) [%]'
set ylabel 'deviatoric stress q = sigma_1 - sigma_3 [kPa]'
set title 'CBCT at 150 kPa and the BUCT from its sigma_1 at failure'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_21c_q_strain.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT, sigma_3 = 150 kPa: q against axial strain', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT, sigma_0 = 437.5 kPa (our CBCT peak): q against lateral strain', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'BUCT, sigma_0 = 452 kPa (thesis): q against lateral strain'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'fig_5_21c_q_strain.svg'
plot datafile index 0 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'CBCT, sigma_3 = 150 kPa: q against axial strain', datafile index 1 using 1:2 with lines dt 2 lc rgb 0x7570b3 lw 2 title 'BUCT, sigma_0 = 437.5 kPa (our CBCT peak): q against lateral strain', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'BUCT, sigma_0 = 452 kPa (thesis): q against lateral strain'
unset output
