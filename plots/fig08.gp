# Fig. 8: e against v/v_cr (edrop criterion) for each T/T0, model A, log-log, error bars = sem.
#   gnuplot -e "in='DIR/fig08.csv'; out='DIR/fig08.png'" plots/fig08.gp
if (!exists("in")) in = 'fig08.csv'
if (!exists("out")) out = 'fig08.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set grid
# columns: 1 T, 3 x = v/v_cr, 7 e_mean, 9 e_sem
set logscale xy
set xlabel 'v_i / v_{cr}'
set ylabel 'e'
set key bottom left
set xrange [0.4:2.5]
set yrange [0.1:1.05]
set title 'Fig. 8: e against v/v_{cr}, model A (edrop v_{cr}; bars = sem)'
Ts = "0.02 0.025 0.03 0.035 0.04 0.045 0.05"
plot for [T in Ts] in using (abs($1 - (T+0)) < 1e-9 ? $3 : 1/0):7:9 with yerrorlines pt 7 ps 0.8 title sprintf('T/T_0 = %s', T)
