# written by dem2d::plot; run `gnuplot check_eps_ev.gp` to redraw
reset
set encoding utf8
datafile = 'check_eps_ev.dat'
set xlabel 'axial strain [%]'
set ylabel 'volumetric strain (dilation > 0) [%]'
set title 'time-step check: s3_100kPa (4006 grains)'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'check_eps_ev.png'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'eps_dot = 0.292 1/s, eps = 0.1', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'eps_dot = 0.292 1/s, eps = 0.05'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'check_eps_ev.pdf'
plot datafile index 0 using 1:2 with lines lc rgb 0x1b9e77 lw 2 title 'eps_dot = 0.292 1/s, eps = 0.1', datafile index 1 using 1:2 with lines lc rgb 0xd95f02 lw 2 title 'eps_dot = 0.292 1/s, eps = 0.05'
unset output
