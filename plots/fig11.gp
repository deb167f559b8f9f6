# Fig. 11(a): final positions of model A after v = 0.22c, T = 0.03 m c^2 (rigid motion removed)
# over the initial circle; the T = 0 impact as a reference.  gnuplot -e "in='DIR/fig11.csv'; out='DIR/fig11.png'" plots/fig11.gp
if (!exists("in")) in = 'fig11.csv'
if (!exists("out")) out = 'fig11.png'
set terminal pngcairo size 800,800 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set grid
# columns: 5 x, 6 y (T = 0.03), 7 x_T0, 8 y_T0 (lengths in R)
set size ratio -1
set parametric
set trange [0:2*pi]
set xrange [-1.3:1.3]
set yrange [-1.3:1.3]
set xlabel 'x / R'
set ylabel 'y / R'
set key top right
set title 'Fig. 11: model A after v_i = 0.22c at T = 0.03 mc^2'
plot in using 7:8 every ::1 with points pt 7 ps 0.25 lc rgb '#bbbbbb' title 'T = 0, same v_i (plastic too at this orientation)', \
     in using 5:6 every ::1 with points pt 7 ps 0.35 lc rgb 'blue' title 'T = 0.03 mc^2', \
     cos(t), sin(t) with lines lw 2 lc rgb 'black' title 'initial circle'
