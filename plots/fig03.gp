# Fig. 3: F_tot against h (model B, 1189 preset) at v = 0.01c (a) and 0.001c (b): own
# compression h_own and approach d = R - y0 (with the wall's give), Hertz and quasi-static.
#   gnuplot -e "in='DIR/fig03.csv'; out='DIR/fig03.png'" plots/fig03.gp
if (!exists("in")) in = 'fig03.csv'
if (!exists("out")) out = 'fig03.png'
set terminal pngcairo size 1200,520 enhanced font ',11'
set output out
set datafile separator ','
set datafile commentschars '#'
set datafile missing NaN
# columns: 1 series, 2 model, 3 v, 4 kind, 5 t, 6 h_own, 7 approach, 8 force, 9 hertz_own
set multiplot layout 1,2
do for [s=0:1] {
  set title (s == 0 ? '(a) v_i = 0.01c' : '(b) v_i = 0.001c')
  set xlabel 'h / R'
  set ylabel 'F_{tot} / (M c^2/R)'
  set key top left
  set grid
  set xrange [0:*]
  plot in using (($1 == s && $4 == 0) ? $6 : 1/0):8 with lines lw 2 title 'simulation vs own compression h_{own}', \
       in using (($1 == s && $4 == 0) ? $7 : 1/0):8 with lines lw 1 dt 2 title 'simulation vs approach R - y_0 (+ wall give)', \
       in using (($1 == s && $4 == 2) ? $6 : 1/0):8 with lines lw 2 lc rgb 'black' title 'Hertz, eq. (hertz)', \
       in using (($1 == s && $4 == 1) ? $6 : 1/0):8 with lines lw 1 dt 3 lc rgb 'red' title 'quasi-static, A fitted to e'
}
unset multiplot
