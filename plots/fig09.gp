# Fig. 9: v_cr/c against T/T0 (model A), both criteria, with the linear fits.
#   gnuplot -e "in='DIR/fig09.csv'; out='DIR/fig09.png'" plots/fig09.gp
if (!exists("in")) in = 'fig09.csv'
if (!exists("out")) out = 'fig09.png'
set terminal pngcairo size 900,650 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set grid
# columns: 1 T, 2 vcr_edrop, 3 lo, 4 hi, 6 vcr_flips, 7 lo, 8 hi, 10 fit_edrop, 11 fit_flips
set xlabel 'T / T_0'
set ylabel 'v_{cr} / c'
set key top right
set title 'Fig. 9: critical velocity, model A (bars = final bisection bracket)'
plot in using 1:2:3:4 every ::1 with yerrorbars pt 7 lc rgb 'black' title 'edrop: <e> < e_0 - 3 sem', \
     in using 1:10 every ::1 with lines lc rgb 'black' notitle, \
     in using 1:6:7:8 every ::1 with yerrorbars pt 5 lc rgb 'red' title 'flips: half the samples plastic', \
     in using 1:11 every ::1 with lines lc rgb 'red' notitle
