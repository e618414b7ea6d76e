# docs/two-link-residual.svg: the modal residual at T against T and against the elbow's start angle, from the CSV
# files docs/two_link_residual.sh writes. Run from the repository root: gnuplot docs/two_link_residual.gp
set terminal svg size 800,640 dynamic enhanced font 'sans,12' background rgb 'white'
set output 'docs/two-link-residual.svg'
set datafile separator ','
set multiplot layout 2,1 title 'Laboratory arm, +90/+90 deg, run open loop by CVODE on the nonlinear model'
set logscale y
set format y '10^{%L}'
set yrange [1e-10:1]
set grid
set key top right
set ylabel 'modal residual at T / peak deflection'
set xlabel 'T [s] (elbow from 0 deg)'
plot 'docs/two_link_residual_time.csv' using 1:3 skip 1 with linespoints lw 2 lc rgb '#d95f02' title 'planned on the linearised arm', \
     '' using 1:2 skip 1 with linespoints lw 2 lc rgb '#1b9e77' title 'planned on the nonlinear arm (CVODE floor at rtol 1e-10)'
set xlabel "elbow's start angle [deg] (T = 2 s)"
plot 'docs/two_link_residual_elbow.csv' using 1:3 skip 1 with linespoints lw 2 lc rgb '#d95f02' title 'planned on the linearised arm', \
     '' using 1:2 skip 1 with linespoints lw 2 lc rgb '#1b9e77' title 'planned on the nonlinear arm'
unset multiplot
