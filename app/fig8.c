/* Fig. 8: e against v/v_cr for several T (model A); the searches: fig89.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/critical.h"
#include "diskimpact/table.h"
#include "diskimpact/lattice.h"
#include "diskimpact/theory.h"
#include "reproduce.h"
#include "fig89.h"

/* e(v) of curve i interpolated linearly in ln v between its scan points; NAN outside. */
static double interp(const struct f89 *E, int i, double v)
{
  for (int k = 0; k + 1 < E->nx; k++) {
    double v1 = E->scan[i][k].v, v2 = E->scan[i][k + 1].v;
    if (v >= v1 && v <= v2) {
      double w = log(v / v1) / log(v2 / v1);
      return (1 - w) * E->scan[i][k].e_mean + w * E->scan[i][k + 1].e_mean;
    }
  }
  return NAN;
}

static double sd_of(const double *a, int n)
{
  double m = 0, s = 0;
  for (int i = 0; i < n; i++) m += a[i];
  m /= n;
  for (int i = 0; i < n; i++) s += (a[i] - m) * (a[i] - m);
  return n > 1 ? sqrt(s / (n - 1)) : NAN;
}

int fig8_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct f89 *E = &g89;
  int r = f89_ensure(rc, E, DI_CRIT_EDROP, 1, err);
  if (r) return r;
  struct di_outfile fo = { 0 };
  {   /* the plot's series: the temperatures whose v_cr was bracketed (and hence scanned) */
    char ts[256] = "";
    for (int i = 0; i < E->nT; i++)
      if (E->res[DI_CRIT_EDROP][i].bracketed) snprintf(ts + strlen(ts), sizeof ts - strlen(ts), "%s%.10g", ts[0] ? " " : "", E->T[i]);
    repro_gp_var(rc, "Ts='%s'", ts);
  }
  if ((r = repro_csv_open(rc, f, &fo, "T,v_cr,x,v,n,n_failed,e_mean,e_std,e_sem,e0,p_flip,flips_mean", err))) return r;
  FILE *fp = fo.fp;
  f89_csv_params(rc, fp, E);
  di_tprintf(fp, "# scan: e at v = x v_cr(edrop) for every T; e0 = T = 0 value at the same v; log-log axes in the plot\n");
  for (int i = 0; i < E->nT; i++)
    for (int k = 0; k < E->nx && E->res[DI_CRIT_EDROP][i].bracketed; k++) {
      const struct di_critical_eval *q = &E->scan[i][k];
      di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", E->T[i], E->res[DI_CRIT_EDROP][i].v_cr, E->x[k],
              q->v, q->n, q->nfail, q->e_mean, q->n > 1 ? q->e_std : NAN, q->n > 1 ? q->e_sem : NAN, q->e0, q->p_flip, q->flips_mean);
    }
  /* collapse: spread over T at fixed x, against fixed v */
  double sx[F89_MAXX], semx[F89_MAXX], vals[F89_MAXT];
  int nT = 0, ok[F89_MAXT];
  for (int i = 0; i < E->nT; i++) nT += ok[i] = E->res[DI_CRIT_EDROP][i].bracketed;
  double sx_mean = 0, sx_hi = 0, sem_mean = 0;
  int nhi = 0;
  for (int k = 0; k < E->nx; k++) {
    int m = 0;
    double sem = 0;
    for (int i = 0; i < E->nT; i++)
      if (ok[i]) { vals[m++] = E->scan[i][k].e_mean; sem += E->scan[i][k].e_sem; }
    sx[k] = m > 1 ? sd_of(vals, m) : NAN;
    semx[k] = m ? sem / m : NAN;
    sx_mean += sx[k] / E->nx;
    sem_mean += semx[k] / E->nx;
    if (E->x[k] > 1.0) { sx_hi += sx[k]; nhi++; }
  }
  if (nhi) sx_hi /= nhi;
  /* fixed v: the common v range of all curves, nx points log-spaced */
  double vlo = 0, vhi = INFINITY, sv_mean = 0;
  int nsv = 0;
  for (int i = 0; i < E->nT; i++)
    if (ok[i]) { vlo = fmax(vlo, E->scan[i][0].v); vhi = fmin(vhi, E->scan[i][E->nx - 1].v); }
  if (vhi > vlo)
    for (int k = 0; k < E->nx; k++) {
      double v = vlo * pow(vhi / vlo, k / (double)(E->nx - 1));
      int m = 0;
      for (int i = 0; i < E->nT; i++)
        if (ok[i]) vals[m++] = interp(E, i, v * (1 + 1e-12 * (k == 0) - 1e-12 * (k == E->nx - 1)));
      if (m > 1) { sv_mean += sd_of(vals, m); nsv++; }
    }
  if (nsv) sv_mean /= nsv;
  di_tprintf(fp, "# collapse: mean over x of the sd over T of e at fixed x = %.17g (x > 1: %.17g); at fixed v (interpolated in ln v over "
              "[%.17g, %.17g] c) = %.17g; mean sem of one point = %.17g\n", sx_mean, sx_hi, vlo, vhi, sv_mean, sem_mean);
  if ((r = di_outfile_commit(&fo, err))) return r;

  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 8 — e against v/v_cr for T/T0 = 0.02..0.05 (model A)\n\n");
  di_tprintf(R, "**Paper:** \"COR can be on a universal curve when the impact velocity is scaled by the critical velocity above which the "
             "COR decreases abruptly\" (log-log axes, 10 samples, error bars of the same order at every T).\n\n");
  di_tprintf(R, "**Ours** (%s): model A, R = %g d0 (%d points%s), a0 = 100/d0, theta = 0, %s dt %g, %d samples per point, T/T0 =",
          rc->quick ? "quick" : "full", E->radius, E->npoints, rc->quick ? "; quick mode uses the smaller disk, the paper's is R = 20 d0, 1459 points" : "",
          rc->schemeA->name, rc->dtA, E->samples);
  for (int i = 0; i < E->nT; i++) di_tprintf(R, " %g", E->T[i]);
  di_tprintf(R, ". v_cr = %s, bisected to %g c (search %.0f s, scan %.0f s, summed over the parallel jobs). Scan x = v/v_cr =", f89_crit_def(DI_CRIT_EDROP), E->tol,
          E->t_search[DI_CRIT_EDROP], E->t_scan);
  for (int k = 0; k < E->nx; k++) di_tprintf(R, " %.3g", E->x[k]);
  di_tprintf(R, ".\n\n| T/T0 | v_cr/c | e at x = %.2g | x = 1 | x = %.2g | alpha (x > 1) |\n|---|---|---|---|---|---|\n", E->x[0], E->x[E->nx - 1]);
  int k1 = 0;
  for (int k = 0; k < E->nx; k++) if (fabs(E->x[k] - 1) < fabs(E->x[k1] - 1)) k1 = k;
  double asum = 0, aw = 0;
  for (int i = 0; i < E->nT; i++) {
    if (!ok[i]) { di_tprintf(R, "| %g | no bracket | | | | |\n", E->T[i]); continue; }
    double vv[F89_MAXX], ee[F89_MAXX], al = NAN, ae = NAN, pf;
    int m = 0;
    for (int k = 0; k < E->nx; k++)
      if (E->x[k] > 1.0 && E->scan[i][k].e_mean > 0) { vv[m] = E->scan[i][k].v; ee[m] = E->scan[i][k].e_mean; m++; }
    struct di_error e2 = { 0 };
    if (m >= 3 && di_fit_power(vv, ee, (size_t)m, &al, &ae, &pf, &e2) == 0 && ae > 0) { asum += al / (ae * ae); aw += 1 / (ae * ae); }
    char as[64] = "n/a (fewer than 3 points above v_cr)";
    if (isfinite(al)) snprintf(as, sizeof as, "%.2f ± %.2f", al, ae);
    di_tprintf(R, "| %g | %.4f | %.4f ± %.4f | %.4f ± %.4f | %.4f ± %.4f | %s |\n", E->T[i], E->res[DI_CRIT_EDROP][i].v_cr,
            E->scan[i][0].e_mean, E->scan[i][0].e_sem, E->scan[i][k1].e_mean, E->scan[i][k1].e_sem, E->scan[i][E->nx - 1].e_mean,
            E->scan[i][E->nx - 1].e_sem, as);
  }
  di_tprintf(R, "\n- Collapse: the standard deviation over T of e at fixed v/v_cr is **%.4f** on average (%.4f for x > 1), against "
             "**%.4f** at fixed v (same curves, interpolated in ln v over %.3g..%.3g c); one point's standard error is %.4f on average. ",
          sx_mean, sx_hi, sv_mean, vlo, vhi, sem_mean);
  if (sx_mean < sv_mean && sx_mean < 2 * sem_mean)
    di_tprintf(R, "**Agrees**: scaled by v_cr the curves coincide within about the statistical error (%.1f sem) and better than unscaled "
               "(ratio %.2f).\n", sx_mean / sem_mean, sx_mean / sv_mean);
  else if (sx_mean < sv_mean)
    di_tprintf(R, "**Partly agrees**: scaling by v_cr brings the curves closer (ratio %.2f) but the spread is %.1f times one point's "
               "standard error: not one curve within the statistics.\n", sx_mean / sv_mean, sx_mean / sem_mean);
  else
    di_tprintf(R, "**Disagrees**: scaling by v_cr does not bring the curves closer (ratio %.2f).\n", sx_mean / sv_mean);
  if (aw > 0)
    di_tprintf(R, "- e ~ v^-alpha above v_cr, weighted mean over T: alpha = %.2f ± %.2f (paper 1.2; dimensional plastic theory 1/3). "
               "The range is only x = 1..%.2g; Fig. 11's section fits a wider range at T = 0.03.\n", asum / aw, 1 / sqrt(aw), E->x[E->nx - 1]);
  return DI_OK;
}
