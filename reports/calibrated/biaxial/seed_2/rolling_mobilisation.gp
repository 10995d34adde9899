# written by dem2d::plot; run `gnuplot rolling_mobilisation.gp` to redraw
reset
set encoding utf8
datafile = 'rolling_mobilisation.dat'
set xlabel '|M| / (lambda Fn)'
set ylabel 'contacts [%] per bin of 0.05'
set title 's3_100kPa: rolling mobilisation of the loaded grain-grain contacts'
set grid
set key box opaque

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'rolling_mobilisation.png'
plot datafile index 0 using 1:2 with linespoints lc rgb 0x1b9e77 lw 2 title 'peak (eps_a = 4.3 %)', datafile index 1 using 1:2 with linespoints lc rgb 0xd95f02 lw 2 title 'end (eps_a = 30.0 %)'
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'rolling_mobilisation.pdf'
plot datafile index 0 using 1:2 with linespoints lc rgb 0x1b9e77 lw 2 title 'peak (eps_a = 4.3 %)', datafile index 1 using 1:2 with linespoints lc rgb 0xd95f02 lw 2 title 'end (eps_a = 30.0 %)'
unset output
