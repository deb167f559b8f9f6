# Fig. 4: centre-of-mass height (in the diameter 2R, as the paper) against t c/R under
# g = 0.01 c^2/R: model B ensemble mean (437 preset, T = 1e-8 M c^2), model A, model A with
# random spring constants.
#   gnuplot -e "in='DIR/fig04.csv'; out='DIR/fig04.png'" plots/fig04.gp
if (!exists("in")) in = 'fig04.csv'
if (!exists("out")) out = 'fig04.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
# columns: 1 t, 5 y_B_2R, 6 y_A_2R, 7 y_Ad_2R
set xlabel 't c / R'
set ylabel 'centre of mass height / 2R'
set key top right
set grid
set title 'Fig. 4: disk pressed onto the wall by g = 0.01 c^2/R'
plot in using 1:5 every ::1 with lines lw 1.5 lc rgb 'black' title 'model B, N = 437 preset, T = 10^{-8} Mc^2 (mean)', \
     in using 1:6 every ::1 with lines lw 1 lc rgb 'red' title 'model A, T = 0', \
     in using 1:7 every ::1 with lines lw 1 dt 2 lc rgb 'blue' title 'model A, {/Symbol k} uniform in [0.8, 1.2]'
