# written by dem2d::plot; run `gnuplot fig_3_19_q_axial.gp` to redraw
reset
set encoding utf8
datafile = 'fig_3_19_q_axial.dat'
set xlabel 'axial strain [%]'
set ylabel 'deviatoric stress q = sigma_1 - sigma_3 [kPa]'
set title 'deviatoric stress against axial strain'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_3_19_q_axial.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'sigma_3 = 150 kPa'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_3_19_q_axial.pdf'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'sigma_3 = 50 kPa', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'sigma_3 = 100 kPa', datafile index 2 using 1:2 with lines lc rgb 0x7570b3 lw 2 title 'sigma_3 = 150 kPa'
unset output
