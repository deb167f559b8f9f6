# Fig. 5: contact time tau c/R of model A against v/c for the radii computed (Rs, passed by
# reproduce), the fit b (ln(4c/v))^{1/2} to them (fit_b, fit_b_err), the paper's fit
# 3.21758 (ln(4c/v))^{1/2}, the leading-log law pi (ln(4c/v))^{1/2} and the exact
# quasi-static contact time. Only the 1%-threshold rows are plotted.
#   gnuplot -e "in='DIR/fig05.csv'; out='DIR/fig05.png'; Rs='20 40 60'; fit_b=3.2; fit_b_err=0.01" plots/fig05.gp
if (!exists("in")) in = 'fig05.csv'
if (!exists("fmt")) fmt = 'png'
if (!exists("plotdir")) { plotdir = ARG0; i = strlen(plotdir); while (i > 0 && plotdir[i:i] ne "/") { i = i - 1 }; plotdir = i > 1 ? plotdir[1:i-1] : "." }
if (!exists("out")) out = 'fig05.'.fmt
if (!exists("Rs")) Rs = "20 40 60 70 80"
aspect = 0.72
load plotdir.'/terminal.gp'
# columns: 1 R, 2 n_points, 3 v, 4 threshold, 5 tau, 9 tau_qs_exact, 10 tau_qs_thr
set logscale x
set xlabel 'v_i / c'
set ylabel 'contact time {/Symbol t} c / R'
set key top right maxrows 5 width -2
set offsets 0, 0, graph 0.75, 0   # headroom for the key (5 rows: the radii in one column, the curves in the other)
set title 'Fig. 5: contact time, model A'
f_paper(v) = 3.21758 * sqrt(log(4.0 / v))
f_law(v) = pi * sqrt(log(4.0 / v))
set xrange [0.004:0.25]
if (exists("fit_b")) {
  f_fit(v) = fit_b * sqrt(log(4.0 / v))
  set label 1 sprintf('pooled fit: b = %.3f ± %.3f', fit_b, fit_b_err) at graph 0.04, graph 0.08
  plot for [R in Rs] in using (($1 == R+0 && $4 == 0.01) ? $3 : 1/0):5 with points pt 7 title sprintf('R = %s d_0', R), \
       f_fit(x) with lines lw 1.5 lc rgb '#7b2cbf' title 'fit b (ln 4c/v)^{1/2}', \
       f_paper(x) with lines lw 1.5 dt 4 lc rgb 'red' title 'paper, b = 3.21758', \
       f_law(x) with lines lw 1 lc rgb 'gray40' title 'b = {/Symbol p}', \
       in using (($1 == 20 && $4 == 0.01) ? $3 : 1/0):9 with lines lw 1.5 dt 3 lc rgb 'black' title 'quasi-static (A = 0)'
} else {
  plot for [R in Rs] in using (($1 == R+0 && $4 == 0.01) ? $3 : 1/0):5 with points pt 7 title sprintf('R = %s d_0', R), \
       f_paper(x) with lines lw 1.5 dt 4 lc rgb 'red' title 'paper, b = 3.21758', \
       f_law(x) with lines lw 1 lc rgb 'gray40' title 'b = {/Symbol p}', \
       in using (($1 == 20 && $4 == 0.01) ? $3 : 1/0):9 with lines lw 1.5 dt 3 lc rgb 'black' title 'quasi-static (A = 0)'
}
