# written by dem2d::plot; run `gnuplot fig_5_14b_chains_rest.gp` to redraw
reset
set encoding utf8
datafile = 'fig_5_14b_chains_rest.dat'
set size ratio -1
set xlabel 'x [mm]'
set ylabel 'y [mm]'
set xrange [21.7972388:193.408529]
set yrange [4.02746968:117.352902]
set title 'force chains at q_u = 30.6 kPa'
set key below
set style fill solid 1.0 border lc rgb '#c8c8c8'

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'fig_5_14b_chains_rest.png'
plot datafile index 0 using 1:2:3 with circles lc rgb '#eeeeee' lw 0.5 notitle, datafile index 1 using 1:2 with filledcurves closed fc rgb '#a50f15' fs solid 1.0 noborder title 'grain-grain normal force (bar width ∝ fn; mean fn 30.71 N/m, 9889 contacts)', datafile index 2 using 1:2 with lines lw 3 lc rgb 'black' notitle
unset output
set terminal pdfcairo size 10in,8in noenhanced font ',12'
set output 'fig_5_14b_chains_rest.pdf'
plot datafile index 0 using 1:2:3 with circles lc rgb '#eeeeee' lw 0.5 notitle, datafile index 1 using 1:2 with filledcurves closed fc rgb '#a50f15' fs solid 1.0 noborder title 'grain-grain normal force (bar width ∝ fn; mean fn 30.71 N/m, 9889 contacts)', datafile index 2 using 1:2 with lines lw 3 lc rgb 'black' notitle
unset output
