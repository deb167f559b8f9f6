/* Figs. 8 and 9: the critical velocity v_cr(T) of model A (1459 points, a0 = 100/d0, theta = 0,
 * sym4, 10 thermal samples, seed 1) by bracket + bisection (diskimpact/critical.h).
 * Operational definitions, both computed:
 *  - "edrop" (primary: the paper's "critical velocity above which the COR decreases abruptly",
 *    Fig. 8): the lowest v at which <e(T)> < e0(v) - 3 sem, e0 the T = 0 value;
 *  - "flips" (Fig. 9's caption, "critical velocity causing the plastic deformation"): the
 *    lowest v at which half of the samples end the impact with >= 1 flipped triangle.
 * Fig. 8: e at v = x v_cr (edrop) for x on a log grid 0.5..2, every T; the collapse is
 * measured by the spread over T of e at fixed x, against the spread at fixed v (each curve
 * interpolated in ln v). Fig. 9: v_cr/c = a T/T0 + b by gsl_fit_linear (errors from the
 * scatter) for each criterion. The searches are shared: computed by whichever of fig8/fig9
 * runs first, kept for the other. The section-6 exponent of e ~ v^-alpha above v_cr is
 * fitted per T from the scan points with x > 1 (di_fit_power). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/critical.h"
#include "diskimpact/table.h"
#include "diskimpact/lattice.h"
#include "diskimpact/theory.h"
#include "reproduce.h"

#define F89_MAXT 8
#define F89_MAXX 12

struct f89 {
  int quick;
  int nT, nx, samples;
  double T[F89_MAXT], x[F89_MAXX], tol, radius, bracket_hi;
  int have[2], have_scan;       /* [DI_CRIT_FLIPS], [DI_CRIT_EDROP] searched; scan done */
  struct di_critical_result res[2][F89_MAXT];
  struct di_critical_eval scan[F89_MAXT][F89_MAXX];
  double t_search[2], t_scan;
  int npoints;
};

static struct f89 g89;

static void spec_of(struct repro_ctx *rc, const struct f89 *E, struct di_critical_spec *cs, const double *theta)
{
  di_critical_spec_default(cs);
  cs->ens.body.model = di_model_find("lattice");
  cs->ens.body.lattice = (struct di_lattice_params){ .radius = E->radius, .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  di_impact_opts_default(&cs->ens.impact);
  cs->ens.impact.scheme = di_scheme_find("sym4");
  cs->ens.impact.dt = cs->ens.impact.scheme->dt_default;
  cs->ens.impact.seed = 1;
  cs->ens.theta = theta;
  cs->ens.ntheta = 1;
  cs->ens.samples = E->samples;
  cs->ens.threads = rc->threads;
  /* internal units of model A: c = 1 */
  cs->v_lo = 0.05;
  cs->v_hi = E->bracket_hi;
  cs->v_min = 0.02;
  cs->v_max = 1.0;
  cs->tol = E->tol;
}

static void setup(struct repro_ctx *rc, struct f89 *E)
{
  if (E->nT && E->quick == rc->quick) return;
  memset(E, 0, sizeof *E);
  E->quick = rc->quick;
  if (rc->quick) {
    static const double Tq[] = { 0.02, 0.035, 0.05 };
    E->nT = 3;
    memcpy(E->T, Tq, sizeof Tq);
    E->samples = 4;
    E->tol = 0.01;
    E->radius = 10.0;       /* quick: a disk of R = 10 d0 (367 points), ~8x cheaper per impact; same code path */
    E->bracket_hi = 0.15;   /* at R = 10 d0 the T = 0 reference e0 is itself plastic by 0.3c: edrop needs e0 elastic at v_hi */
    E->nx = 5;
  } else {
    E->nT = 7;
    for (int i = 0; i < E->nT; i++) E->T[i] = 0.02 + 0.005 * i;
    E->samples = 10;
    E->tol = 0.0025;
    E->radius = 20.0;
    E->bracket_hi = 0.3;
    E->nx = 10;
  }
  for (int k = 0; k < E->nx; k++) E->x[k] = 0.5 * pow(4.0, k / (double)(E->nx - 1));
}

/* Search v_cr for every T with the criterion crit; with scan, also e at x v_cr (edrop only). */
static int ensure(struct repro_ctx *rc, struct f89 *E, int crit, int scan, struct di_error *err)
{
  setup(rc, E);
  if (E->have[crit] && (!scan || E->have_scan)) return DI_OK;
  const double theta0 = 0.0;
  struct di_critical_spec cs;
  spec_of(rc, E, &cs, &theta0);
  cs.criterion = crit;
  struct di_body **b = NULL;
  int r = di_sweep_bodies(&cs.ens, &b, err);
  if (r) return r;
  E->npoints = di_body_size(b[0]);
  double t0 = repro_now();
  for (int i = 0; !E->have[crit] && i < E->nT; i++) {
    repro_progress(rc, i, 2L * E->nT);
    cs.ens.impact.temperature = E->T[i];
    if ((r = di_critical_find(&cs, b, &E->res[crit][i], err))) goto out;
  }
  if (!E->have[crit]) E->t_search[crit] = repro_now() - t0;
  E->have[crit] = 1;
  if (scan && !E->have_scan) {
    t0 = repro_now();
    for (int i = 0; i < E->nT; i++) {
      repro_progress(rc, E->nT + i, 2L * E->nT);
      cs.ens.impact.temperature = E->T[i];
      double v[F89_MAXX];
      const struct di_critical_result *q = &E->res[crit][i];
      for (int k = 0; k < E->nx; k++) v[k] = E->x[k] * (q->bracketed ? q->v_cr : NAN);
      if (!q->bracketed) continue;
      if ((r = di_critical_scan(&cs, b, v, E->nx, E->scan[i], err))) goto out;
    }
    E->t_scan = repro_now() - t0;
    E->have_scan = 1;
  }
  repro_progress(rc, 2L * E->nT, 2L * E->nT);
out:
  di_sweep_bodies_free(&cs.ens, b);
  return r;
}

static const char *crit_def(int crit)
{
  return crit == DI_CRIT_EDROP ? "lowest v with <e(T)> < e0(v) - 3 sem (e0: T = 0), \"edrop\""
                               : "lowest v at which >= 1/2 of the samples end with >= 1 flipped triangle, \"flips\"";
}

static void csv_params(FILE *fp, const struct f89 *E)
{
  di_tprintf(fp, "# model A: lattice, radius %.17g d0 (%d points), a0 100 /d0, wall all, theta 0, sym4, dt 0.005 sqrt(m/kappa), seed 1, "
              "%d samples per T (stream (1, k)), COM drift removed\n", E->radius, E->npoints, E->samples);
  di_tprintf(fp, "# v_cr search: bracket 0.05,%.17g c expanded within 0.02,1 c, bisection to %.17g c, v_cr = midpoint; common random numbers\n",
          E->bracket_hi, E->tol);
  di_tprintf(fp, "# edrop: %s; flips: %s\n", crit_def(DI_CRIT_EDROP), crit_def(DI_CRIT_FLIPS));
  di_tprintf(fp, "# T in T0 = m c^2 (velocities Maxwellian, variance T/m per component); v in c\n");
}

/* ---------------- Fig. 8 ---------------- */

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
  int r = ensure(rc, E, DI_CRIT_EDROP, 1, err);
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
  csv_params(fp, E);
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
  di_tprintf(R, "**Ours** (%s): model A, R = %g d0 (%d points%s), a0 = 100/d0, theta = 0, sym4, %d samples per point, T/T0 =",
          rc->quick ? "quick" : "full", E->radius, E->npoints, rc->quick ? "; quick mode uses the smaller disk, the paper's is R = 20 d0, 1459 points" : "",
          E->samples);
  for (int i = 0; i < E->nT; i++) di_tprintf(R, " %g", E->T[i]);
  di_tprintf(R, ". v_cr = %s, bisected to %g c (search %.0f s, scan %.0f s). Scan x = v/v_cr =", crit_def(DI_CRIT_EDROP), E->tol,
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

/* ---------------- Fig. 9 ---------------- */

int fig9_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct f89 *E = &g89;
  int r = ensure(rc, E, DI_CRIT_EDROP, 0, err);
  if (!r) r = ensure(rc, E, DI_CRIT_FLIPS, 0, err);
  if (r) return r;
  double a[2], b[2], sa[2], sb[2], cab[2], chi[2];
  int n[2];
  for (int c = 0; c < 2; c++) {
    double T[F89_MAXT], v[F89_MAXT];
    n[c] = 0;
    for (int i = 0; i < E->nT; i++)
      if (E->res[c][i].bracketed) { T[n[c]] = E->T[i]; v[n[c]++] = E->res[c][i].v_cr; }
    a[c] = b[c] = sa[c] = sb[c] = cab[c] = chi[c] = NAN;
    struct di_error e2 = { 0 };
    if (n[c] >= 2) di_critical_fit_linear(T, v, n[c], &a[c], &b[c], &sa[c], &sb[c], &cab[c], &e2);
    /* rms residual of the fit against the bisection half-width */
    double ss = 0;
    for (int i = 0; i < n[c]; i++) ss += (v[i] - a[c] * T[i] - b[c]) * (v[i] - a[c] * T[i] - b[c]);
    chi[c] = n[c] ? sqrt(ss / n[c]) : NAN;
  }
  /* the fits, printed on the plot */
  for (int c = 0; c < 2; c++)
    if (isfinite(a[c]) && isfinite(b[c]))
      repro_gp_var(rc, "a_%s=%.6g; a_%s_err=%.3g; b_%s=%.6g; b_%s_err=%.3g", c == DI_CRIT_EDROP ? "edrop" : "flips", a[c],
                   c == DI_CRIT_EDROP ? "edrop" : "flips", sa[c], c == DI_CRIT_EDROP ? "edrop" : "flips", b[c],
                   c == DI_CRIT_EDROP ? "edrop" : "flips", sb[c]);
  struct di_outfile fo = { 0 };
  if ((r = repro_csv_open(rc, f, &fo, "T,vcr_edrop,lo_edrop,hi_edrop,evals_edrop,vcr_flips,lo_flips,hi_flips,evals_flips,fit_edrop,fit_flips", err))) return r;
  FILE *fp = fo.fp;
  csv_params(fp, E);
  for (int c = 1; c >= 0; c--)
    di_tprintf(fp, "# fit %s: v_cr/c = a T/T0 + b (gsl_fit_linear, unweighted, errors from the scatter): a %.17g +- %.17g, b %.17g +- %.17g, "
                "cov %.17g, rms residual %.17g c, n %d\n", c == DI_CRIT_EDROP ? "edrop" : "flips", a[c], sa[c], b[c], sb[c], cab[c], chi[c], n[c]);
  for (int i = 0; i < E->nT; i++) {
    const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][i], *p = &E->res[DI_CRIT_FLIPS][i];
    di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%d,%.17g,%.17g\n", E->T[i], q->bracketed ? q->v_cr : NAN, q->v_lo, q->v_hi,
            q->nevals, p->bracketed ? p->v_cr : NAN, p->v_lo, p->v_hi, p->nevals, a[1] * E->T[i] + b[1], a[0] * E->T[i] + b[0]);
  }
  if ((r = di_outfile_commit(&fo, err))) return r;
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 9 — critical velocity against temperature (model A)\n\n");
  di_tprintf(R, "**Paper:** \"the critical velocity seems to obey a linear function of T\", v_cr/c = a T/T0 + b fitted between T/T0 = 0.02 "
             "and 0.05 (the values of a and b are not printed); \"the data is not on the function for both slow and fast impacts\".\n\n");
  di_tprintf(R, "**Ours** (%s): same ensembles as Fig. 8 (R = %g d0, %d points, %d samples, theta = 0, a0 = 100/d0), bisection to %g c. Two operational "
             "definitions: **edrop** = %s — the paper's \"abrupt decrease of COR\", used for Fig. 8; **flips** = %s — the plastic onset "
             "(Fig. 9's caption). Search time: edrop %.0f s, flips %.0f s.\n\n", rc->quick ? "quick" : "full", E->radius, E->npoints, E->samples, E->tol,
          crit_def(DI_CRIT_EDROP), crit_def(DI_CRIT_FLIPS), E->t_search[DI_CRIT_EDROP], E->t_search[DI_CRIT_FLIPS]);
  di_tprintf(R, "| T/T0 | v_cr/c edrop [bracket] | v_cr/c flips [bracket] |\n|---|---|---|\n");
  for (int i = 0; i < E->nT; i++) {
    const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][i], *p = &E->res[DI_CRIT_FLIPS][i];
    di_tprintf(R, "| %g | %.4f [%.4f, %.4f] | %.4f [%.4f, %.4f] |\n", E->T[i], q->v_cr, q->v_lo, q->v_hi, p->v_cr, p->v_lo, p->v_hi);
  }
  for (int c = 1; c >= 0; c--)
    di_tprintf(R, "\n- Fit (%s, %d temperatures): **v_cr/c = (%.3f ± %.3f) T/T0 + (%.4f ± %.4f)**; rms residual %.4f c against a bisection "
               "half-width %.4f c. %s", c == DI_CRIT_EDROP ? "edrop" : "flips", n[c], a[c], sa[c], b[c], sb[c], chi[c], E->tol / 2,
            !(n[c] >= 3) ? "Too few temperatures for errors." :
            chi[c] < E->tol ? "**Agrees**: linear within the resolution of the search (rms residual below the final bracket width)." :
                                  "Linear only roughly: the residuals exceed the bracket width (the largest residuals show which T leave the line; the paper too says the data leave it for slow and fast impacts).");
  di_tprintf(R, "\n- Slope: v_cr %s with T (a = %.3f edrop, %.3f flips); the paper's text gives no sign or values, only the linear "
             "form — a hotter lattice flipping at lower speed is the physical expectation.\n",
          a[1] < 0 && a[0] < 0 ? "decreases" : "does not decrease under both criteria", a[1], a[0]);
  return DI_OK;
}
