# Fig. 5: contact time tau c/R of model A against v/c for several radii, with the paper's
# fit 3.21758 sqrt(ln(4c/v)), the leading-log law pi sqrt(ln(4c/v)) and the exact
# quasi-static contact time. Only the 1%-threshold rows are plotted.
#   gnuplot -e "in='DIR/fig05.csv'; out='DIR/fig05.png'" plots/fig05.gp
if (!exists("in")) in = 'fig05.csv'
if (!exists("out")) out = 'fig05.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
# columns: 1 R, 2 n_points, 3 v, 4 threshold, 5 tau, 9 tau_qs_exact, 10 tau_qs_thr
set logscale x
set xlabel 'v_i / c'
set ylabel 'contact time  {/Symbol t} c / R'
set key top right
set grid
set title 'Fig. 5: contact time, model A (wall force > 1% of peak)'
f_paper(v) = 3.21758 * sqrt(log(4.0 / v))
f_law(v) = pi * sqrt(log(4.0 / v))
set xrange [0.004:0.2]
plot for [R in "20 40 60 70 80"] in using (($1 == R+0 && $4 == 0.01) ? $3 : 1/0):5 with points pt 7 ps 1.3 title sprintf('R = %s d_0', R), \
     in using (($1 == 20 && $4 == 0.01) ? $3 : 1/0):9 with lines lw 1.5 dt 3 lc rgb 'black' title 'quasi-static, exact (A = 0)', \
     f_paper(x) with lines lw 2 dt 4 lc rgb 'red' title '3.21758 (ln(4c/v))^{1/2} (paper)', \
     f_law(x) with lines lw 1 lc rgb 'gray' title '{/Symbol p} (ln(4c/v))^{1/2}'
