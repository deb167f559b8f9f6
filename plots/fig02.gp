# Fig. 2: e vs v/c, model A (mean +- std over orientations; plastic impacts included and
# excluded) and model B (437, 1189 presets). Usage:
#   gnuplot -e "in='DIR/fig02.csv'; out='DIR/fig02.png'" plots/fig02.gp
if (!exists("in")) in = 'fig02.csv'
if (!exists("out")) out = 'fig02.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set key autotitle columnhead
set xlabel 'v_i / c'
set ylabel 'e'
set key bottom left
set grid
set title 'Fig. 2: coefficient of restitution (T = 0)'
# columns: 1 v, 2 eA_mean, 3 eA_std, 6 eA_plastic, 8 eA_elastic_mean, 9 eA_elastic_std, 13 eB437, 14 eB1189
plot in using 1:2:3 with yerrorlines lw 1.5 pt 7 title 'model A, all orientations (mean ± std)', \
     in using 1:8:9 with yerrorlines lw 1.5 pt 6 dt 2 title 'model A, elastic impacts only', \
     in using 1:13 with linespoints lw 1.5 pt 5 title 'model B, 437 preset', \
     in using 1:14 with linespoints lw 1.5 pt 4 title 'model B, 1189 preset', \
     in using 1:($6 > 0 ? 0.15 : 1/0):(sprintf('%d', $6)) with labels offset 0,0.5 notitle, \
     in using 1:($6 > 0 ? 0.15 : 1/0) with points pt 2 ps 1.5 lc rgb 'red' title 'plastic impacts (count above)'
