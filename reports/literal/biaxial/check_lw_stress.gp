# written by dem2d::plot; run `gnuplot check_lw_stress.gp` to redraw
reset
set encoding utf8
datafile = 'check_lw_stress.dat'
set xlabel 'axial strain [%]'
set ylabel 'stress [kPa]'
set title 's3_100kPa: wall stresses and the Love-Weber stress'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'check_lw_stress.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'q from the walls (interval mean)', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 's1 - s2, Love-Weber (eq. 4.7, at the row)', datafile index 2 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'sigma_3 from the lateral walls', datafile index 3 using 1:2 with lines lc rgb 0xe7298a lw 2 title 's2, Love-Weber'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'check_lw_stress.pdf'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'q from the walls (interval mean)', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 's1 - s2, Love-Weber (eq. 4.7, at the row)', datafile index 2 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'sigma_3 from the lateral walls', datafile index 3 using 1:2 with lines lc rgb 0xe7298a lw 2 title 's2, Love-Weber'
unset output
