# gnuplot cost_vs_n.gp (from this folder): cost per particle-step against N, dem2d and LAMMPS
set terminal pngcairo size 900,600 font 'sans,11'
set output 'cost_vs_n.png'
set datafile missing '-'
set logscale x
set xrange [3000:110000]
set xtics (4500, 18000, 72000)
set logscale y
set xlabel 'N (grains)'
set ylabel 'wall time per particle-step [ns]'
set key outside right top
set grid
set title 'dem2d vs LAMMPS, same pile, same run (median, bars min-max)'
plot 'cost_vs_n.dat' using 1:2:3:4 with yerrorlines lc rgb '#1f77b4' lw 2 pt 7 title 'dem2d plain, 1 thread', \
     'cost_vs_n.dat' using 1:5:6:7 with yerrorlines lc rgb '#d62728' lw 2 pt 7 title 'dem2d thesis, 1 thread', \
     'cost_vs_n.dat' using 1:8:9:10 with yerrorlines lc rgb '#1f77b4' lw 2 pt 5 dt 3 title 'dem2d plain, 2 threads', \
     'cost_vs_n.dat' using 1:11:12:13 with yerrorlines lc rgb '#d62728' lw 2 pt 5 dt 3 title 'dem2d thesis, 2 threads', \
     'cost_vs_n.dat' using 1:14:15:16 with yerrorlines lc rgb '#1f77b4' lw 2 pt 6 dt 2 title 'LAMMPS hh, 1 rank', \
     'cost_vs_n.dat' using 1:17:18:19 with yerrorlines lc rgb '#d62728' lw 2 pt 6 dt 2 title 'LAMMPS granroll, 1 rank', \
     'cost_vs_n.dat' using 1:20:21:22 with yerrorlines lc rgb '#7f7f7f' lw 1 pt 4 dt 4 title 'LAMMPS hh, 2 ranks', \
     'cost_vs_n.dat' using 1:23:24:25 with yerrorlines lc rgb '#ff7f0e' lw 1 pt 4 dt 4 title 'LAMMPS granroll, 2 ranks'
