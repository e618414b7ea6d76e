# docs/optimal_profiles.svg: residual vibration against plant frequency error at the same tau_max = 1 N m, from
# flexarm compare's curves (docs/optimal_profiles.md says which commands write the two CSV files).
# Run from the repository root: gnuplot docs/optimal_profiles.gp
set terminal svg size 800,560 dynamic enhanced font 'sans,12' background rgb 'white'
set output 'docs/optimal_profiles.svg'
set datafile separator ','
set key outside bottom center horizontal maxrows 3 font ',10'
set title 'Residual vibration against plant frequency error (paper arm, 90 deg, tau_{max} = 1 N m)'
set xlabel 'frequency error of every mode [%]'
set ylabel 'residual [% of the unshaped bang-bang, worst mode]'
set xrange [-30:30]
set yrange [0:100]
set grid
clip(y) = y > 100 ? 100 : y
smooth = 'docs/compare_residual.csv'
steps = 'docs/optimal_steps_residual.csv'
plot 5 with lines lc rgb '#999999' dt 3 title 'V = 5 %', \
     smooth using (100*$1):(clip($2)) skip 1 with lines lw 2 lc rgb '#1b9e77' title 'polynomial, degree 19', \
     smooth using (100*$1):(clip($5)) skip 1 with lines lw 2 lc rgb '#d95f02' title 'bang-coast-bang', \
     smooth using (100*$1):(clip($7)) skip 1 with lines lw 2 lc rgb '#7570b3' dt 2 title 'minimum time, smooth', \
     steps using (100*$1):(clip($2)) skip 1 with lines lw 2 lc rgb '#7570b3' title 'minimum time, steps 1 kHz', \
     smooth using (100*$1):(clip($8)) skip 1 with lines lw 2 lc rgb '#e7298a' dt 2 title 'robust min. time, smooth', \
     steps using (100*$1):(clip($3)) skip 1 with lines lw 2 lc rgb '#e7298a' title 'robust min. time, steps 1 kHz', \
     smooth using (100*$1):(clip($10)) skip 1 with lines lw 2 lc rgb '#66a61e' title 'ZVD', \
     smooth using (100*$1):(clip($11)) skip 1 with lines lw 2 lc rgb '#a6761d' title 'EI'
