# Fig. 6: <e(T)> - e(0) against v/c, model B (437 preset, T = 1e-8 M c^2), error bars = sem;
# both parities (854 modes) and the cos-only model.  gnuplot -e "in='DIR/fig06.csv'; out='DIR/fig06.png'" plots/fig06.gp
if (!exists("in")) in = 'fig06.csv'
if (!exists("out")) out = 'fig06.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set grid
# columns: 1 v, 4 e_shift, 5 e_sem, 6 e_std, 14 cos_e_shift
set logscale x
set xlabel 'v_i / c'
set ylabel '<e(T)> - e(0)'
set key bottom right
set title 'Fig. 6: mean shift of e at T = 10^{-8} Mc^2 (model B, N = 437 preset)'
plot in using 1:4:5 every ::1 with yerrorbars pt 7 lc rgb 'black' title 'both parities (854 modes), +- sem', \
     in using 1:14 every ::1 with points pt 6 lc rgb 'red' title 'cos parity only', \
     0 with lines dt 3 lc rgb 'gray' title 'e(T) = e(0)'
