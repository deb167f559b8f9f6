# Fig. 7: standard deviation of e against v/c, model B (437 preset, T = 1e-8 M c^2), log-log.
#   gnuplot -e "in='DIR/fig07.csv'; out='DIR/fig07.png'" plots/fig07.gp
if (!exists("in")) in = 'fig07.csv'
if (!exists("out")) out = 'fig07.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set grid
# columns: 1 v, 6 e_std, 15 cos_e_std
set logscale xy
set xlabel 'v_i / c'
set ylabel '{/Symbol s} = <(e - <e>)^2>^{1/2}'
set key top right
set title 'Fig. 7: fluctuation of e at T = 10^{-8} Mc^2 (model B, N = 437 preset)'
plot in using 1:6 every ::1 with linespoints pt 7 lc rgb 'black' title 'both parities (854 modes)', \
     in using 1:15 every ::1 with points pt 6 lc rgb 'red' title 'cos parity only'
