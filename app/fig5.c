/* Fig. 5: contact time of model A against v for disks of radius R = 20, 40, 60, 70, 80 d0
 * (1459, 5815, 13057, 17761, 23233 points), a0 = 100/d0 (docs/models.md §2 default), theta = 2.5 deg,
 * sym4, T = 0; fit tau c/R = b sqrt(ln(4c/v)) (gsl_fit_mul) per radius and pooled, against
 * the paper's b = 3.21758, the leading-log law b = pi and the exact quasi-static contact
 * time of eq. (2d-quasi) with the contact law of an impact (docs/theory.md §1.1; the paper's ln(4/h)
 * form, di_qs2d_tau_quad, is reported for comparison). Contact time = span of wall
 * force above 1% of its peak (docs/models.md §1); the quasi-static value is also evaluated with the
 * same 1% rule, and R = 20 is rerun with 0.1%, to show how the definition moves b. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_fit.h>

#include "diskimpact/contact_time.h"
#include "diskimpact/describe.h"
#include "diskimpact/hysteresis.h"
#include "diskimpact/table.h"
#include "diskimpact/theory.h"
#include "diskimpact/units.h"
#include "reproduce.h"
#include "reproduce_pool.h"

static const double r_full[] = { 20, 40, 60, 70, 80 };
static const double r_quick[] = { 20, 40, 60 };
static const double v_full[] = { 0.005, 0.01, 0.02, 0.05, 0.1, 0.15 };
static const double v_quick[] = { 0.01, 0.05, 0.15 };
#define QS_N 40001

struct fit5 {
  double b, err;
  int n;
};

/* tau = b x, x = sqrt(ln(4/v)); err = sqrt(cov11) from the scatter (n - 1 degrees of freedom). */
static struct fit5 fit_mul(const double *v, const double *tau, int n)
{
  struct fit5 f = { NAN, NAN, n };
  double *x = malloc(sizeof(double) * (size_t)n);
  if (!x || n < 1) { free(x); return f; }
  for (int i = 0; i < n; i++) x[i] = sqrt(log(4.0 / v[i]));
  double c1, cov11, sumsq;
  gsl_fit_mul(x, 1, tau, 1, (size_t)n, &c1, &cov11, &sumsq);
  f.b = c1;
  f.err = n > 1 ? sqrt(cov11) : NAN;
  free(x);
  return f;
}

/* The 2D law of the quasi-static equation: the contact law of an impact (docs/theory.md §1.1). */
static const struct di_hertz *qs_law(void)
{
  static struct di_hertz hz = { 1.0, 1.0 / M_PI, 1.0 / 3.0, DI_HERTZ_IMPACT };
  return &hz;
}

/* Elastic quasi-static contact time with that law, h = 0 to h = 0 (A = 0, so both end criteria agree). */
static int qs_tau_law(double v, double *tau, struct di_error *err)
{
  struct di_qs_opts o;
  di_qs_default(&o);
  o.law = qs_law();
  struct di_qs_result q;
  int r = di_qs2d_run(v, &o, &q, err);
  *tau = r ? NAN : q.tau;
  return r;
}

/* Quasi-static (A = 0) contact time with the simulation's rule: span where F > frac x peak. */
static int qs_tau_thr(double v, double frac, double *tau, struct di_error *err)
{
  double *h = malloc(sizeof(double) * QS_N), *F = malloc(sizeof(double) * QS_N);
  if (!h || !F) { free(h); free(F); return DI_FAIL(err, DI_ENOMEM, "out of memory"); }
  int r = di_qs2d_curve_law(v, 1.0, QS_N, qs_law(), NULL, h, F, err);
  double t_full = 0.0;
  if (!r) r = qs_tau_law(v, &t_full, err);
  if (!r) {
    double pk = 0;
    for (int i = 0; i < QS_N; i++) pk = fmax(pk, F[i]);
    double thr = frac * pk, dt = t_full / (QS_N - 1), t1 = NAN, t2 = NAN;
    for (int i = 0; i + 1 < QS_N; i++) {
      if (F[i] <= thr && F[i + 1] > thr && isnan(t1)) t1 = dt * (i + (thr - F[i]) / (F[i + 1] - F[i]));
      if (F[i] > thr && F[i + 1] <= thr) t2 = dt * (i + (F[i] - thr) / (F[i] - F[i + 1]));
    }
    *tau = t2 - t1;
  }
  free(h);
  free(F);
  return r;
}

/* Fig. 5's pool: job j = (radius j / nv, speed j % nv). */
struct f5_pool {
  struct repro_ctx *rc;
  struct di_sweep_spec s[8];
  struct di_body *b[8];
  double v[8][8];          /* internal units */
  double frac_alt;
  struct di_impact_result res[8][8];
  double tau_alt[8];       /* R = 20 (radius 0): contact time with frac_alt, internal units */
  int status[8][8];
  char msg[8][8][512];
  int nv;
  long done, total;
};

/* The 0.1% contact time of an R = 20 impact, from the same force history (impact.c pushes
 * (0, F0) and then (t, F) after every step, the observer sees the same values). */
static void f5_observe(void *ctx, const struct di_body *b, const struct di_state *s, const struct di_wall *w, double ycom,
                       double vycom, double h)
{
  di_ctime_push(ctx, s->t, w->force);
}

static int f5_job(void *ctx, int j, struct di_error *err)
{
  struct f5_pool *P = ctx;
  const int jr = j / P->nv, i = j % P->nv;
  struct di_impact_opts o = P->s[jr].impact;   /* as di_sweep_task_run: speed i, task index i */
  o.v = P->v[jr][i];
  o.task = (uint64_t)i;
  struct di_ctime h;
  if (jr == 0) {
    if (di_ctime_init(&h, P->frac_alt, 0)) return DI_FAIL(err, DI_ENOMEM, "out of memory for the force history");
    o.observe = f5_observe;
    o.observe_ctx = &h;
    o.observe_stride = 1;
  }
  struct di_error e = { 0 };
  P->status[jr][i] = di_impact_run(P->b[jr], &o, &P->res[jr][i], &e);
  if (P->status[jr][i]) snprintf(P->msg[jr][i], sizeof P->msg[jr][i], "%s", e.msg);
  if (jr == 0) {
    if (!P->status[jr][i]) P->tau_alt[i] = di_ctime_span(&h);
    di_ctime_free(&h);
  }
  return DI_OK;
}

static void f5_done(void *ctx, int j, int status)
{
  struct f5_pool *P = ctx;
  repro_progress(P->rc, ++P->done, P->total);
}

/* Every impact: tau, e, energy error, flips into row blocks j < nr (radius j) and nr (R = 20, threshold thr_alt). */
static int f5_run(struct repro_ctx *rc, const double *radii, int nr, const double *v, int nv, double a0, double theta,
                  double thr_alt, double *tau, double *ee, double *eerr, int *flips, int *npts, struct di_error *err)
{
  struct f5_pool *P = calloc(1, sizeof *P);
  double *cost = malloc(sizeof(double) * (size_t)(nr * nv));
  int r = 0;
  if (!P || !cost) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  if (radii[0] != 20.0 || nr > 8 || nv > 8) { r = DI_FAIL(err, DI_EINVAL, "fig5: the radii must start at 20 d0 (at most 8 radii and 8 speeds)"); goto out; }
  P->rc = rc;
  P->nv = nv;
  P->frac_alt = thr_alt;
  P->total = (long)nr * nv;
  for (int j = 0; j < nr; j++) {
    struct di_body_params bp = { .model = di_model_find("lattice"),
                                 .lattice = { .radius = radii[j], .a0 = a0, .wall = DI_WALL_ALL, .disorder_seed = 1 } };
    repro_spec_a(rc, &P->s[j], &bp);
    di_body_params_set_theta(&P->s[j].body, theta);
    if ((r = di_body_create(&P->s[j].body, &P->b[j], err))) goto out;
    npts[j] = di_body_size(P->b[j]);
    for (int i = 0; i < nv; i++) {
      P->v[j][i] = v[i] * di_body_units(P->b[j]).speed;
      /* points x steps: the contact ~3.2 sqrt(ln 4c/v) R/c plus the approach and the departure through the wall's range */
      cost[j * nv + i] = npts[j] * radii[j] * (3.2 * sqrt(log(4.0 / v[i])) + 0.6 / (radii[j] * v[i]));
    }
  }
  npts[nr] = npts[0];
  struct repro_pool pool = { .n = nr * nv, .cost = cost, .threads = rc->threads, .run = f5_job, .done = f5_done, .ctx = P, .name = "fig5" };
  if ((r = repro_pool_run(&pool, err))) goto out;
  for (int j = 0; j <= nr && !r; j++) {
    const int jr = j < nr ? j : 0;
    const double tu = di_body_units(P->b[jr]).time;
    for (int i = 0; i < nv; i++) {
      const struct di_impact_result *q = &P->res[jr][i];
      if (P->status[jr][i]) {
        r = DI_FAIL(err, P->status[jr][i], "R = %g d0, v = %g: %s", radii[jr], v[i], P->msg[jr][i]);
        break;
      }
      tau[j * nv + i] = (j < nr ? q->contact_time : P->tau_alt[i]) / tu;
      ee[j * nv + i] = q->e;
      eerr[j * nv + i] = q->energy_error;
      flips[j * nv + i] = q->defects;
    }
  }
out:
  if (P)
    for (int j = 0; j < nr; j++) di_body_free(P->b[j]);
  free(P);
  free(cost);
  return r;
}

int fig5_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  const double *radii = rc->quick ? r_quick : r_full, *v = rc->quick ? v_quick : v_full;
  const int nr = rc->quick ? 3 : 5, nv = rc->quick ? 3 : 6;
  const double a0 = 100.0, theta = M_PI / 72.0, thr_alt = 1e-3;
  const double dt = rc->dtA;   /* model A's integrator of the figures (rc->schemeA) */
  int r = 0;
  struct di_outfile fo = { 0 };
  double *tau = calloc((size_t)(nr + 1) * nv, sizeof *tau), *ee = calloc((size_t)(nr + 1) * nv, sizeof *ee);
  double *eerr = calloc((size_t)(nr + 1) * nv, sizeof *eerr);
  int *flips = calloc((size_t)(nr + 1) * nv, sizeof *flips), *npts = calloc((size_t)nr + 1, sizeof *npts);
  double *tq = calloc((size_t)nv, sizeof *tq), *tq1 = calloc((size_t)nv, sizeof *tq1), *tq01 = calloc((size_t)nv, sizeof *tq01);
  double *tqp = calloc((size_t)nv, sizeof *tqp);
  if (!tau || !ee || !eerr || !flips || !npts || !tq || !tq1 || !tq01 || !tqp) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  for (int i = 0; i < nv; i++) {
    double hs;
    if ((r = di_qs2d_tau_quad(v[i], &tqp[i], &hs, err))) goto out;   /* the paper's ln(4/h) law, for comparison */
    if ((r = qs_tau_law(v[i], &tq[i], err))) goto out;
    if ((r = qs_tau_thr(v[i], 0.01, &tq1[i], err))) goto out;
    if ((r = qs_tau_thr(v[i], thr_alt, &tq01[i], err))) goto out;
  }
  /* every impact of every radius in one pool, the largest disks first (before: one sweep per radius,
   * each ending with a core idle); the R = 20 block with the 0.1% threshold (block nr) is the same
   * impacts as R = 20 with 1% (the threshold only reads the force history): measured on them */
  if ((r = f5_run(rc, radii, nr, v, nv, a0, theta, thr_alt, tau, ee, eerr, flips, npts, err))) goto out;
  struct fit5 fr[8], fall, fq = fit_mul(v, tq, nv), fq1 = fit_mul(v, tq1, nv), fq01 = fit_mul(v, tq01, nv), fqp = fit_mul(v, tqp, nv);
  for (int j = 0; j <= nr; j++) fr[j] = fit_mul(v, tau + j * nv, nv);
  {
    double *va = malloc(sizeof(double) * (size_t)(nr * nv));
    if (!va) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
    for (int k = 0; k < nr * nv; k++) va[k] = v[k % nv];
    fall = fit_mul(va, tau, nr * nv);
    free(va);
  }
  {   /* the plot shows the radii computed and the pooled fit */
    char rs[128] = "";
    for (int j = 0; j < nr; j++) snprintf(rs + strlen(rs), sizeof rs - strlen(rs), "%s%g", j ? " " : "", radii[j]);
    repro_gp_var(rc, "Rs='%s'", rs);
    if (isfinite(fall.b)) repro_gp_var(rc, "fit_b=%.6g; fit_b_err=%.3g", fall.b, fall.err);
  }
  if ((r = repro_csv_open(rc, f, &fo, "R,n_points,v,threshold,tau,e,energy_error,flips_after,tau_qs_exact,tau_qs_thr,tau_law,tau_paper", err))) goto out;
  FILE *fp = fo.fp;
  di_tprintf(fp, "# model A: lattice, radii");
  for (int j = 0; j < nr; j++) di_tprintf(fp, " %g", radii[j]);
  di_tprintf(fp, " d0, a0 %.17g /d0, wall all, theta %.17g deg, integrator %s, dt %.17g sqrt(m/kappa), T 0, seed 1\n", a0,
          di_theta_deg(theta), rc->schemeA->name, dt);
  di_tprintf(fp, "# contact time = span of wall force above threshold x peak (threshold column); R = 20 rerun with %g; "
              "tau_qs_exact = eq. (2d-quasi) with the contact law of an impact (docs/theory.md 1.1), A = 0, from h = 0 to h = 0; tau_qs_thr = same with the threshold rule\n", thr_alt);
  di_tprintf(fp, "# units: v in c, tau in R/c; tau_law = pi sqrt(ln(4c/v)), tau_paper = 3.21758 sqrt(ln(4c/v))\n");
  for (int j = 0; j <= nr; j++)
    for (int i = 0; i < nv; i++)
      di_tprintf(fp, "%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g\n", j < nr ? radii[j] : 20.0, npts[j], v[i],
              j < nr ? 0.01 : thr_alt, tau[j * nv + i], ee[j * nv + i], eerr[j * nv + i], flips[j * nv + i], tq[i],
              j < nr ? tq1[i] : tq01[i], di_contact_time_law(v[i]), di_contact_time_fit(v[i]));
  for (int j = 0; j < nr; j++) di_tprintf(fp, "# fit R %g: b %.17g err %.17g n %d\n", radii[j], fr[j].b, fr[j].err, fr[j].n);
  di_tprintf(fp, "# fit pooled: b %.17g err %.17g n %d\n# fit quasi-static exact: b %.17g err %.17g; with 1%% rule: b %.17g err %.17g\n",
          fall.b, fall.err, fall.n, fq.b, fq.err, fq1.b, fq1.err);

  int nflips = 0;
  for (int k = 0; k < (nr + 1) * nv; k++) nflips += flips[k] > 0;
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 5 — contact time against impact speed (model A, several radii)\n\n");
  di_tprintf(R, "**Paper:** the quasi-static contact time tau = (pi R/c) sqrt(ln(4c/v_i)) is confirmed by model A for R = 40, 60, 70, "
             "80 d0; the fit gives tau c/R = 3.21758 sqrt(ln(4c/v_i)) ~ pi sqrt(ln(4c/v_i)).\n\n");
  di_tprintf(R, "**Ours** (%s): a0 = %g/d0, theta = 2.5°, %s dt %g, v/c =", rc->quick ? "quick" : "full", a0, rc->schemeA->name, dt);
  for (int i = 0; i < nv; i++) di_tprintf(R, " %g", v[i]);
  di_tprintf(R, ". Contact time = span of wall force above 1%% of its peak (docs/models.md §1). Fit tau c/R = b sqrt(ln(4c/v)) by gsl_fit_mul, "
             "error = sqrt(cov11) from the scatter.\n\n| R (d0) | points | b ± err | (b - 3.21758)/err | b / pi |\n|---|---|---|---|---|\n");
  for (int j = 0; j < nr; j++)
    di_tprintf(R, "| %g | %d | %.4f ± %.4f | %+.1f | %.4f |\n", radii[j], npts[j], fr[j].b, fr[j].err, (fr[j].b - 3.21758) / fr[j].err,
            fr[j].b / M_PI);
  di_tprintf(R, "| pooled | | **%.4f ± %.4f** | %+.1f | %.4f |\n", fall.b, fall.err, (fall.b - 3.21758) / fall.err, fall.b / M_PI);
  di_tprintf(R, "| quasi-static exact (h = 0 to 0), law of an impact | | %.4f ± %.4f | | %.4f |\n", fq.b, fq.err, fq.b / M_PI);
  di_tprintf(R, "| quasi-static exact, the paper's ln(4R/h) law | | %.4f ± %.4f | | %.4f |\n", fqp.b, fqp.err, fqp.b / M_PI);
  di_tprintf(R, "| quasi-static, 1%% rule | | %.4f ± %.4f | | %.4f |\n", fq1.b, fq1.err, fq1.b / M_PI);
  di_tprintf(R, "| R = 20, 0.1%% rule | %d | %.4f ± %.4f | | %.4f |\n", npts[nr], fr[nr].b, fr[nr].err, fr[nr].b / M_PI);
  di_tprintf(R, "| quasi-static, 0.1%% rule | | %.4f ± %.4f | | %.4f |\n\n", fq01.b, fq01.err, fq01.b / M_PI);
  double spread = 0;
  for (int j = 0; j < nr; j++) spread = fmax(spread, fabs(fr[j].b - fall.b));
  di_tprintf(R, "- Pooled b = %.4f vs the paper's 3.21758: difference %+.4f (%.1f%%); vs pi: %+.1f%%; vs the exact quasi-static "
             "%.4f: %+.1f%%. Largest deviation of one radius from the pooled b: %.4f. %s\n",
          fall.b, fall.b - 3.21758, 100 * (fall.b / 3.21758 - 1), 100 * (fall.b / M_PI - 1), fq.b, 100 * (fall.b / fq.b - 1), spread,
          fabs(fall.b / 3.21758 - 1) < 0.05 ? "**Agrees** with the paper within 5%." : "**Disagrees** with the paper by more than 5%.");
  di_tprintf(R, "- Definition matters: the 1%% rule cuts the force tails, so b depends on the threshold — R = 20 gives b = %.4f (1%%) and "
             "%.4f (0.1%%), the quasi-static curve %.4f (1%%), %.4f (0.1%%) and %.4f (full contact). The law sqrt(ln(4c/v)) itself "
             "is only the leading log: the residual scatter (err above) measures how well the form fits.\n",
          fr[0].b, fr[nr].b, fq1.b, fq01.b, fq.b);
  di_tprintf(R, "- Plastic flips in these impacts: %d of %d.\n", nflips, (nr + 1) * nv);
out:
  if (r) di_outfile_abort(&fo);
  else r = di_outfile_commit(&fo, err);
  free(tau); free(ee); free(eerr); free(flips); free(npts); free(tq); free(tq1); free(tq01); free(tqp);
  return r;
}
