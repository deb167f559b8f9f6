/* Fig. 2: coefficient of restitution e(v) of model A (1459 points, a0 = 25/d0 = 500/R,
 * orientations theta = pi n/72, error bar = standard deviation over orientations) and
 * model B (N = 437 and 1189 presets, a0 = 500/R), T = 0. Checks the paper's statements:
 * A and B agree for v > 0.1c, each decreases smoothly, no plastic deformation for
 * v <= 0.2c, and B converges in N. Plastic impacts (residual flipped triangles,
 * docs/models.md §2) are counted per speed and also excluded in a separate "elastic" mean. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/ensemble.h"
#include "diskimpact/extrapolate.h"
#include "diskimpact/table.h"
#include "diskimpact/units.h"
#include "reproduce.h"
#include "fig2.h"

static const double v_full[] = { 0.005, 0.01, 0.02, 0.03, 0.05, 0.07, 0.08, 0.1, 0.12, 0.14,
                                 0.15, 0.16, 0.18, 0.19, 0.2, 0.21, 0.22, 0.25, 0.28, 0.3 };
static const double v_quick[] = { 0.01, 0.02, 0.05, 0.08, 0.1, 0.12, 0.15, 0.18, 0.2, 0.22, 0.25, 0.3 };
static const int n_full[] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };  /* theta = pi n/72 */
static const int n_quick[] = { 3, 6, 9, 12 };

/* One sweep's spec, bodies, speeds and rows (run later in the figure's pool, fig2_jobs.c). */
static int sweep(struct repro_ctx *rc, const struct di_body_params *bp, const char *scheme, double dt,
                 const double *v, int nv, const double *theta, int nth, struct di_sweep_spec *s,
                 struct di_body ***bodies, struct di_sweep_row **rows, double **vint, struct di_error *err)
{
  repro_spec(rc, s, bp, scheme, dt);
  s->theta = theta;
  s->ntheta = nth;
  s->nv = nv;
  *rows = NULL;
  *vint = NULL;
  int r = di_sweep_bodies(s, bodies, err);
  if (r) return r;
  *vint = malloc(sizeof(double) * (size_t)nv);
  *rows = calloc((size_t)di_sweep_ntasks(s), sizeof **rows);
  if (!*vint || !*rows) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  const double c = di_body_units((*bodies)[0]).speed;
  for (int i = 0; i < nv; i++) (*vint)[i] = v[i] * c;
  s->v = *vint;
  return DI_OK;
}

/* Per-speed statistics of one sweep (ensemble.h), contact times in R/c. */
static int stats_of(const struct di_sweep_spec *s, const struct di_sweep_row *rows, int iv, const struct di_body *b,
                    struct di_ensemble *st, struct di_error *err)
{
  struct di_ensemble_opts o;
  di_ensemble_opts_default(&o);
  o.time_unit = di_body_units(b).time;
  return di_ensemble_speed(s, rows, iv, &o, st, err);
}

/* Number of rises e[i+1] > e[i] (+ tol) over i in [0, n-1) restricted to v <= vmax, and the largest rise. */
static int rises(const double *v, const double *e, int n, double vmax, double *maxrise)
{
  int k = 0;
  *maxrise = 0.0;
  for (int i = 0; i + 1 < n; i++) {
    if (v[i + 1] > vmax || !isfinite(e[i]) || !isfinite(e[i + 1])) continue;
    double d = e[i + 1] - e[i];
    if (d > 1e-12) k++;
    if (d > *maxrise) *maxrise = d;
  }
  return k;
}


/* Where does the A-B difference at v = 0.1c come from? Model B extrapolated in 1/sqrt(N)
 * (K = nmax = kmax = 30..60, a0 = 500/R) and, in full mode, model A at fixed a0 R = 500 for
 * R = 20, 40, 60 d0 (theta = 2.5 deg) extrapolated in 1/R (di_linfit, gsl_fit_linear). */
static int continuum_check(struct repro_ctx *rc, const struct f2_cont *C, FILE *R, struct di_error *err)
{
  double xb[4], yb[4];
  int r;
  for (int i = 0; i < 4; i++) {
    yb[i] = C->e[i];
    xb[i] = 1.0 / sqrt((double)C->size[i]);
  }
  struct di_linfit fb, fa;
  if ((r = di_linfit(xb, yb, NULL, 4, &fb, err))) return r;
  di_tprintf(R, "- Continuum check at v = 0.1c, a0 R = 500: model B (sym4) e = %.5f, %.5f, %.5f, %.5f for K = 30..60 (N = %.0f..%.0f), "
             "extrapolated linearly in 1/sqrt(N): e_B(N -> inf) = **%.4f ± %.1e**.", yb[0], yb[1], yb[2], yb[3],
          1 / (xb[0] * xb[0]), 1 / (xb[3] * xb[3]), fb.c0, fb.c0_err);
  if (rc->quick) {
    di_tprintf(R, " (Model A at larger R with the same a0 R: full mode only.)\n");
    return DI_OK;
  }
  double xa[3], ya[3];
  for (int i = 0; i < 3; i++) {
    ya[i] = C->e[F2_NB + i];
    xa[i] = 1.0 / C->bp[F2_NB + i].lattice.radius;
  }
  if ((r = di_linfit(xa, ya, NULL, 3, &fa, err))) return r;
  di_tprintf(R, " Model A (%s dt %g, theta = 2.5°, a0 = 500/R): e = %.5f, %.5f, %.5f for R = 20, 40, 60 d0, extrapolated linearly in d0/R: "
             "e_A(R -> inf) = **%.4f ± %.1e**. The lattice discreteness accounts for %.4f of the R = 20 difference e_A - e_B1189 at 0.1c; "
             "the continuum limits still differ by %.4f ± %.4f.\n",
          rc->schemeA->name, rc->dtA, ya[0], ya[1], ya[2], fa.c0, fa.c0_err, ya[0] - fa.c0, fa.c0 - fb.c0, hypot(fa.c0_err, fb.c0_err));
  return DI_OK;
}

int fig2_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  const double *v = rc->quick ? v_quick : v_full;
  const int nv = rc->quick ? (int)(sizeof v_quick / sizeof *v) : (int)(sizeof v_full / sizeof *v);
  const int *nn = rc->quick ? n_quick : n_full;
  const int nth = rc->quick ? (int)(sizeof n_quick / sizeof *n_quick) : (int)(sizeof n_full / sizeof *n_full);
  /* model A: the figures' integrator (rc->schemeA, default rkn4 at dt 0.02; docs/reproduce.md
   * "Model A's integrator": closer to the converged e than sym4 at 5e-3, which agreed with the
   * paper's RK4 to |de| <= 4.9e-11 on every impact without flipped triangles) */
  const char *schemeA = rc->schemeA->name;
  double theta[12];
  for (int i = 0; i < nth; i++) theta[i] = M_PI * nn[i] / 72.0;
  const struct di_scheme *scB = di_scheme_find("sym4");
  const double dtA = rc->dtA, dtB = scB->dt_default;

  struct di_body_params bpA, bpB[2];
  memset(&bpA, 0, sizeof bpA);
  bpA.model = di_model_find("lattice");
  bpA.lattice = (struct di_lattice_params){ .radius = 20.0, .a0 = 25.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  const int nmk[2] = { 30, 50 };
  for (int m = 0; m < 2; m++) {
    memset(&bpB[m], 0, sizeof bpB[m]);
    bpB[m].model = di_model_find("modal");
    bpB[m].modal = (struct di_modal_params){ .nmax = nmk[m], .kmax = nmk[m], .sigma = 1.0 / 3.0, .a0 = 500.0 };
  }
  struct di_sweep_spec sA, sB[2];
  struct di_body **bA = NULL, **bB[2] = { NULL, NULL };
  struct di_sweep_row *rA = NULL, *rB[2] = { NULL, NULL };
  double *vA = NULL, *vB[2] = { NULL, NULL };
  struct di_outfile fo = { 0 }, ft = { 0 };
  struct di_ensemble *stA = calloc((size_t)nv, sizeof *stA), *stB[2] = { calloc((size_t)nv, sizeof *stA), calloc((size_t)nv, sizeof *stA) };
  double *eA = malloc(sizeof(double) * nv), *eAel = malloc(sizeof(double) * nv), *eB[2] = { malloc(sizeof(double) * nv), malloc(sizeof(double) * nv) };
  int r = 0;
  memset(&sA, 0, sizeof sA);
  memset(sB, 0, sizeof sB);
  if (!stA || !stB[0] || !stB[1] || !eA || !eAel || !eB[0] || !eB[1]) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  double theta0 = 0.0;
  if ((r = sweep(rc, &bpA, schemeA, dtA, v, nv, theta, nth, &sA, &bA, &rA, &vA, err))) goto out;
  for (int m = 0; m < 2; m++)
    if ((r = sweep(rc, &bpB[m], "sym4", dtB, v, nv, &theta0, 1, &sB[m], &bB[m], &rB[m], &vB[m], err))) goto out;
  struct f2_cont cont;
  f2_cont_setup(rc, &cont);
  {
    const struct f2_sweep sw[3] = { { &sA, bA, rA }, { &sB[0], bB[0], rB[0] }, { &sB[1], bB[1], rB[1] } };
    if ((r = f2_run_all(rc, sw, 3, &cont, err))) goto out;
  }
  int nmodes[2] = { di_body_size(bB[0][0]), di_body_size(bB[1][0]) };
  const double tuA = di_body_units(bA[0]).time;
  int plastic_total = 0, plastic_le02 = 0, failed = 0, tasksA = nv * nth;
  double v_first_plastic = NAN;
  for (int i = 0; i < nv; i++) {
    if ((r = stats_of(&sA, rA, i, bA[0], &stA[i], err))) goto out;
    for (int m = 0; m < 2; m++)
      if ((r = stats_of(&sB[m], rB[m], i, bB[m][0], &stB[m][i], err))) goto out;
    eA[i] = stA[i].e_mean;
    eAel[i] = stA[i].elastic_mean;
    for (int m = 0; m < 2; m++) eB[m][i] = stB[m][i].e_mean;
    plastic_total += stA[i].n_plastic;
    if (v[i] <= 0.2 + 1e-12) plastic_le02 += stA[i].n_plastic;
    if (stA[i].n_plastic && !isfinite(v_first_plastic)) v_first_plastic = v[i];
    failed += stA[i].n_failed + stB[0][i].n_failed + stB[1][i].n_failed;
  }

  /* ---- CSV: one row per speed ---- */
  if ((r = repro_csv_open(rc, f, &fo, "v,eA_mean,eA_std,eA_n,eA_failed,eA_plastic,eA_plastic_during,eA_elastic_mean,eA_elastic_std,"
                                    "eA_min,eA_max,tauA_mean,eB437,eB1189,tauB437,tauB1189,energy_error_max", err))) goto out;
  FILE *fp = fo.fp;
  di_tprintf(fp, "# model A: lattice, radius 20 d0 (%d points), a0 25 /d0 (= 500/R), wall all, integrator %s, dt %.17g sqrt(m/kappa), "
              "T 0, seed 1, orientations theta = pi n/72 with n =", di_body_size(bA[0]), schemeA, dtA);
  for (int i = 0; i < nth; i++) di_tprintf(fp, " %d", nn[i]);
  di_tprintf(fp, "\n# model B: modal, presets 437 (nmax 30, kmax 30 -> %d modes) and 1189 (nmax 50, kmax 50 -> %d modes), a0 500 /R, "
              "sigma 1/3, integrator sym4, dt %.17g R/c, T 0\n", nmodes[0], nmodes[1], dtB);
  di_tprintf(fp, "# protocol: impact.h defaults (start/end where wall energy = 1e-12 KE, contact = wall force > 0.01 peak); "
              "plastic = flipped triangles remaining after the impact; eA_elastic_* = over the impacts without them\n");
  di_tprintf(fp, "# units: v in c, tau in R/c\n");
  for (int i = 0; i < nv; i++) {
    const struct di_ensemble *a = &stA[i];
    double eemax = fmax(a->energy_error_max, fmax(stB[0][i].energy_error_max, stB[1][i].energy_error_max));
    di_tprintf(fp, "%.17g,%.17g,%.17g,%d,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[i], a->e_mean,
            a->e_std, a->n, a->n_failed, a->n_plastic, a->n_plastic_during, a->elastic_mean, a->elastic_std, a->e_min, a->e_max,
            a->tau_mean, stB[0][i].e_mean, stB[1][i].e_mean, stB[0][i].tau_mean, stB[1][i].tau_mean, eemax);
  }
  /* per-task model-A rows, for the plastic flags */
  {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s_tasks.csv", rc->dir, f->stem);
    if ((r = di_outfile_open(&ft, path, err))) goto out;
    di_table_begin(ft.fp, "v,theta,status,e,contact_time,energy_error,flips_after,flips_max", rc->argc, rc->argv);
    di_tprintf(ft.fp, "# model A tasks of %s.csv (same parameters); theta in degrees, contact_time in R/c\n", f->stem);
    for (int k = 0; k < tasksA; k++) {
      const struct di_sweep_row *x = &rA[k];
      di_tprintf(ft.fp, "%.17g,%.17g,%s,%.17g,%.17g,%.17g,%d,%d\n", v[x->iv], di_theta_deg(theta[x->itheta]),
              x->status ? "failed" : "ok", x->res.e, x->res.contact_time / tuA, x->res.energy_error, x->res.defects,
              x->res.defects_max);
    }
  }

  /* ---- report ---- */
  double dhi = 0, dhi_el = 0, dlo = 0, d437 = 0, vdhi = NAN, vdlo = NAN;
  for (int i = 0; i < nv; i++) {
    double d = fabs(eA[i] - eB[1][i]);
    if (v[i] > 0.1 + 1e-12) {
      if (d > dhi) { dhi = d; vdhi = v[i]; }
      if (isfinite(eAel[i]) && fabs(eAel[i] - eB[1][i]) > dhi_el) dhi_el = fabs(eAel[i] - eB[1][i]);
    } else if (d > dlo) { dlo = d; vdlo = v[i]; }
    if (fabs(eB[0][i] - eB[1][i]) > d437) d437 = fabs(eB[0][i] - eB[1][i]);
  }
  double mr[4];
  int nr[4] = { rises(v, eA, nv, 1.0, &mr[0]), rises(v, eAel, nv, 0.2 + 1e-12, &mr[1]), rises(v, eB[0], nv, 1.0, &mr[2]),
                rises(v, eB[1], nv, 1.0, &mr[3]) };
  /* largest drop between neighbouring speeds (a kink shows up here) */
  double dropA = 0, dropB = 0, vdropA = NAN;
  for (int i = 0; i + 1 < nv; i++) {
    if (eA[i] - eA[i + 1] > dropA) { dropA = eA[i] - eA[i + 1]; vdropA = v[i + 1]; }
    if (eB[1][i] - eB[1][i + 1] > dropB) dropB = eB[1][i] - eB[1][i + 1];
  }
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 2 — coefficient of restitution e(v)\n\n");
  di_tprintf(R, "**Paper:** model A (1459 points, a0 = 25/d0, RK4, 12 orientations) and model B (437 and 1189 modes); "
             "\"when v_i is larger than 0.1c the COR of model A is almost identical to that of model B\", \"each line "
             "decreases smoothly\", a \"significant difference between the two models at low impact velocity\", and "
             "\"no plastic deformations for v_i <= 0.2c\".\n\n");
  di_tprintf(R, "**Ours** (%s; model A %s dt %g, %d orientations n =", rc->quick ? "quick" : "full", schemeA, dtA, nth);
  for (int i = 0; i < nth; i++) di_tprintf(R, " %d", nn[i]);
  di_tprintf(R, "; model B presets give %d and %d modes by the first-principles count, docs/modal.md). "
             "Files: `%s.csv` (per speed), `%s_tasks.csv` (per model-A impact).\n\n", nmodes[0], nmodes[1], f->stem, f->stem);
  di_tprintf(R, "| v/c | e_A mean ± std | plastic/n | e_A elastic-only | e_B 437 | e_B 1189 | e_A - e_B1189 |\n|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < nv; i++)
    di_tprintf(R, "| %g | %.5f ± %.5f | %d/%d | %.5f | %.5f | %.5f | %+.5f |\n", v[i], eA[i], stA[i].e_std, stA[i].n_plastic, stA[i].n,
            eAel[i], eB[0][i], eB[1][i], eA[i] - eB[1][i]);
  di_tprintf(R, "\n- A vs B for v > 0.1c: max |e_A - e_B1189| = **%.4f** (at v = %gc; elastic-only A: %.4f). For v <= 0.1c: max = **%.4f** (at %gc).",
          dhi, vdhi, dhi_el, dlo, vdlo);
  di_tprintf(R, " **%s**: the paper has the models agreeing above 0.1c and differing at low v; we find them %s.\n",
          dhi < dlo ? "Agrees" : "Disagrees",
          dhi < dlo ? "closer above 0.1c than below" : "closer at low v than above 0.1c (the opposite ordering)");
  di_tprintf(R, "- Convergence of B in N: max |e_B437 - e_B1189| = %.2g.\n", d437);
  di_tprintf(R, "- Smooth decrease: rises between neighbouring speeds — A (all impacts) %d (largest %.2g), A elastic-only for v <= 0.2c %d "
             "(largest %.2g), B437 %d, B1189 %d. Largest drop between neighbours: A %.4f (to v = %gc), B1189 %.4f.\n",
          nr[0], mr[0], nr[1], mr[1], nr[2], nr[3], dropA, vdropA, dropB);
  di_tprintf(R, "- Plastic impacts (flipped triangles left after the impact): **%d of %d** model-A impacts; %d of them at v <= 0.2c; "
             "first at v = %gc. Paper: none for v <= 0.2c — %s.\n",
          plastic_total, tasksA, plastic_le02, v_first_plastic,
          plastic_le02 ? "**disagrees** (at T = 0, some orientations flip at or below 0.2c)" : "agrees");
  if (failed) di_tprintf(R, "- %d impacts failed numerically (see the CSV).\n", failed);
  r = continuum_check(rc, &cont, R, err);
out:
  if (r) {
    di_outfile_abort(&fo);
    di_outfile_abort(&ft);
  } else if ((r = di_outfile_commit(&fo, err)) == DI_OK) {
    r = di_outfile_commit(&ft, err);
  }
  di_sweep_bodies_free(&sA, bA);
  for (int m = 0; m < 2; m++) {
    di_sweep_bodies_free(&sB[m], bB[m]);
    free(rB[m]);
    free(vB[m]);
    free(stB[m]);
    free(eB[m]);
  }
  free(rA);
  free(vA);
  free(stA);
  free(eA);
  free(eAel);
  return r;
}
