# written by dem2d::plot; run `gnuplot work_precision.gp` to redraw
reset
set encoding utf8
datafile = 'work_precision.dat'
set xlabel 'wall time of the case [s]'
set ylabel 'median error over the case''s quantities'
set title 'Verification: error against run time'
set grid
set key box opaque
set logscale x
set format x '%g'
set logscale y
set format y '%g'

set terminal pngcairo size 1000,800 noenhanced font ',12'
set output 'work_precision.png'
plot datafile index 0 using 1:2 with linespoints lw 2 title 'conservation', datafile index 1 using 1:2 with linespoints lw 2 title 'normal_collision_restitution', datafile index 2 using 1:2 with linespoints lw 2 title 'normal_rest_on_plane', datafile index 3 using 1:2 with linespoints lw 2 title 'rolling_incline', datafile index 4 using 1:2 with linespoints lw 2 title 'tangential_incline_onset', datafile index 5 using 1:2 with linespoints lw 2 title 'tangential_laws_tray', datafile index 6 using 1:2 with linespoints lw 2 title 'tangential_stick_slip_driven', datafile index 7 using 1:2 with linespoints lw 2 title 'three_grain_k0'
unset output
set terminal svg size 1000,800 noenhanced dynamic font ',12'
set output 'work_precision.svg'
plot datafile index 0 using 1:2 with linespoints lw 2 title 'conservation', datafile index 1 using 1:2 with linespoints lw 2 title 'normal_collision_restitution', datafile index 2 using 1:2 with linespoints lw 2 title 'normal_rest_on_plane', datafile index 3 using 1:2 with linespoints lw 2 title 'rolling_incline', datafile index 4 using 1:2 with linespoints lw 2 title 'tangential_incline_onset', datafile index 5 using 1:2 with linespoints lw 2 title 'tangential_laws_tray', datafile index 6 using 1:2 with linespoints lw 2 title 'tangential_stick_slip_driven', datafile index 7 using 1:2 with linespoints lw 2 title 'three_grain_k0'
unset output
