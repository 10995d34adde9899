# written by dem2d::plot; run `gnuplot buct_phi_lateral_strain.gp` to redraw
reset
set encoding utf8
datafile = 'buct_phi_lateral_strain.dat'
set xlabel 'lateral strain the BUCT circles are read at [%]'
set ylabel 'friction angle of the envelope [deg]'
set title 'BUCT envelope read at fixed lateral strains (circles: mean over +-0.125 %)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'buct_phi_lateral_strain.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'BUCT, our sigma_0', datafile index 1 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT, thesis sigma_0', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'thesis BUCT: 25 deg', datafile index 3 using 1:2 with lines dt 4 lc rgb 0x7570b3 lw 2 title 'our CBCT peak: 30.4 deg', datafile index 4 using 1:2 with lines dt 5 lc rgb 0x7570b3 lw 2 title 'our CBCT residual: 18.5 deg'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'buct_phi_lateral_strain.svg'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'BUCT, our sigma_0', datafile index 1 using 1:2 with lines dt 2 lc rgb 0xd95f02 lw 2 title 'BUCT, thesis sigma_0', datafile index 2 using 1:2 with lines dt 3 lc rgb 'black' lw 2 title 'thesis BUCT: 25 deg', datafile index 3 using 1:2 with lines dt 4 lc rgb 0x7570b3 lw 2 title 'our CBCT peak: 30.4 deg', datafile index 4 using 1:2 with lines dt 5 lc rgb 0x7570b3 lw 2 title 'our CBCT residual: 18.5 deg'
unset output
