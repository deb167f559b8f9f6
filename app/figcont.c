/* reproduce item `continuum` (issue 12, docs/continuum.md): e(v) of model A with the
 * paper's nonlinear springs and with linearised springs, each extrapolated in d0/R at
 * fixed a0 R = 500 (continuum.h), and of model B extrapolated in a0 and N; the
 * telescoping decomposition of the paper-parameter difference
 *   e_A(R=20, nonlinear) - e_B(ref) = [A20nl - A20lin]     nonlinearity at R = 20
 *                                   + [A20lin - Alin_inf]   discreteness (linear lattice)
 *                                   + [Alin_inf - B_N(500)] residual between the two continua (same wall a0 R = 500)
 *                                   + [B_N(500) - B_ref]    mode truncation of model B;
 * and separately the wall's finite stiffness, B_inf (a0 -> inf) - B_N(500), common to both models.
 * Full: R = 20, 40, 60, 80 d0, v = 0.02 .. 0.3c, B on a0 = 250..2000 x K = 30..60 (ref K = 50,
 * a0 = 500, the 1189 preset); quick: R = 20, 40, v = 0.05, 0.2c, B on a0 = 500..2000 x K = 20, 30.
 * DI_CONTINUUM_TASKS=F.csv (scripts/continuum_runs.sh or extrapolate --model lattice --out)
 * reuses saved model-A impacts instead of running them; the CSV header says so. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/continuum.h"
#include "reproduce.h"
#include "diskimpact/table.h"

static const double v_full[] = { 0.02, 0.05, 0.1, 0.15, 0.2, 0.3 }, v_quick[] = { 0.05, 0.2 };
static const double r_full[] = { 20, 40, 60, 80 }, r_quick[] = { 20, 40 };
static const double a_full[] = { 250, 500, 1000, 2000 }, a_quick[] = { 500, 1000, 2000 };
static const int k_full[] = { 30, 40, 50, 60 }, k_quick[] = { 20, 30 };

struct cprog { struct repro_ctx *rc; int off, total; };
static void on_prog(void *ctx, int done, int total)
{
  struct cprog *p = ctx;
  (void)total;
  repro_progress(p->rc, p->off + done, p->total);
}

int figcont_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  const int q = rc->quick;
  const double *v = q ? v_quick : v_full, *R = q ? r_quick : r_full, *a0 = q ? a_quick : a_full;
  const int *K = q ? k_quick : k_full;
  const int nv = q ? 2 : 6, nR = q ? 2 : 4, na = q ? 3 : 4, nk = q ? 2 : 4, Kref = q ? 30 : 50;
  const double a0R = 500.0, dt = 5e-3, a0ref = 500.0;
  const char *tin = getenv("DI_CONTINUUM_TASKS");
  if (tin && !*tin) tin = NULL;
  struct di_cont_task *t = NULL;
  int nt = 0, r = DI_OK;
  struct di_outfile fo = { 0 }, ft = { 0 };
  struct di_cont_fit *fa = calloc((size_t)2 * nv, sizeof *fa);
  struct di_cont_modal *mb = calloc((size_t)nv, sizeof *mb);
  if (!fa || !mb) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  struct cprog pr = { rc, 0, 0 };
  if (tin) {
    if ((r = di_cont_read_tasks(tin, &t, &nt, err))) goto out;
  } else {
    t = calloc((size_t)2 * nR * 6 * nv, sizeof *t);
    if (!t) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
    for (int law = 0; law < 2; law++)
      for (int i = 0; i < nR; i++) {
        double th[6];
        int n = di_cont_default_thetas(R[i], th);
        if (q && R[i] <= 20) n = 2, th[1] = 17.5;   /* quick: 2 orientations at R = 20, 1 at 40 */
        if (q && R[i] > 20) n = 1;
        for (int k = 0; k < n; k++)
          for (int j = 0; j < nv; j++) t[nt++] = (struct di_cont_task){ .R = R[i], .theta_deg = th[k], .v = v[j], .springs = law };
      }
    pr.total = nt + nv;
    if ((r = di_cont_run(t, nt, "sym4", dt, a0R, rc->threads, on_prog, &pr, err))) goto out;
    for (int k = 0; k < nt; k++) t[k].seconds = 0.0;   /* wall time is not reproducible: kept out of the figure's files */
  }
  for (int j = 0; j < nv; j++) {
    for (int law = 0; law < 2; law++)
      if ((r = di_cont_fit(t, nt, law, v[j], &fa[2 * j + law], err))) goto out;
    if ((r = di_cont_modal(v[j], a0, na, K, nk, 1.0 / 3.0, 5e-3, Kref, a0ref, rc->threads, &mb[j], err))) goto out;
    pr.off = nt;
    if (pr.total) repro_progress(rc, nt + j + 1, pr.total);
  }

  if ((r = repro_csv_open(rc, f, &fo,
                          "v,eA_nl_R20,eA_nl_Rmax,eA_nl_inf,eA_nl_err,eA_nl_p,eA_nl_plastic_R20,eA_lin_R20,eA_lin_Rmax,eA_lin_inf,eA_lin_err,eA_lin_p,"
                          "eB_ref,nB_ref,eB_inf,eB_err,d_nonlin_R20,d_discrete_R20,d_continua,d_trunc,d_total_R20,d_nonlin_inf,eB_N_a0ref,eB_N_err,d_wall",
                          err))) goto out;
  FILE *fp = fo.fp;
  fprintf(fp, "# model A: a0 R = %g (a0 = %g/R per d0), wall on all points, sym4 dt %g d0/c, T = 0, radii", a0R, a0R, dt);
  for (int i = 0; i < nR; i++) fprintf(fp, " %g", R[i]);
  fprintf(fp, " d0; orientations: %s; %s\n", q ? "2.5, 17.5 deg at R = 20, 2.5 deg at 40" : "6 at R = 20, 3 at 40, 2 at 60, 1 at 80 (2.5 + 5k deg)",
          tin ? "impacts READ from DI_CONTINUUM_TASKS" : "impacts run here");
  if (tin) fprintf(fp, "# model A tasks file: %s\n", tin);
  fprintf(fp, "# fit: orientation mean at each R, weights 1/sem^2, e = e_inf + b d0/R (err = sqrt(c0_err^2 + (e_inf(p_best) - e_inf)^2), "
              "nan with 2 radii); p_best = exponent of the best e_inf + b (d0/R)^p\n");
  fprintf(fp, "# model B: sigma 1/3, sym4 dt 5e-3 x min(1, 500/a0) R/c, cos parity, K = nmax = kmax in");
  for (int k = 0; k < nk; k++) fprintf(fp, " %d", K[k]);
  fprintf(fp, ", a0 R in");
  for (int k = 0; k < na; k++) fprintf(fp, " %g", a0[k]);
  fprintf(fp, "; a0 -> inf linear in 1/(a0 R) at each K, then N -> inf linear in 1/sqrt(N) (weighted); ref = K %d, a0 R %g; seed 1 (unused, T = 0)\n",
          Kref, a0ref);
  for (int j = 0; j < nv; j++) {
    const struct di_cont_fit *n = &fa[2 * j], *l = &fa[2 * j + 1];
    const struct di_cont_modal *b = &mb[j];
    di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
            v[j], n->mean[0], n->mean[n->nR - 1], n->e_inf, n->e_err, n->p_best, n->flips[0], l->mean[0], l->mean[l->nR - 1], l->e_inf,
            l->e_err, l->p_best, b->e_ref, b->n_ref, b->e_inf, b->e_err, n->mean[0] - l->mean[0], l->mean[0] - l->e_inf,
            l->e_inf - b->e_N, b->e_N - b->e_ref, n->mean[0] - b->e_ref, n->e_inf - l->e_inf, b->e_N, b->e_N_err, b->e_inf - b->e_N);
  }
  if ((r = di_outfile_commit(&fo, err))) goto out;
  /* per-impact table */
  {
    size_t len = strlen(rc->dir) + 32;
    char *path = malloc(len);
    if (!path) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
    snprintf(path, len, "%s/continuum_tasks.csv", rc->dir);
    r = di_outfile_open(&ft, path, err);
    free(path);
    if (r) goto out;
    di_cont_write_tasks_header(ft.fp, rc->argc, rc->argv);
    fprintf(ft.fp, "# reproduce continuum: every model-A impact (a0 = %g/R, sym4 dt %g)%s\n", a0R, dt,
            tin ? " as read from DI_CONTINUUM_TASKS" : "; seconds = 0 (wall time is not reproducible)");
    for (int k = 0; k < nt; k++) di_cont_write_task(ft.fp, &t[k]);
    if ((r = di_outfile_commit(&ft, err))) goto out;
  }

  FILE *P = rc->report;
  fprintf(P, "\n## Continuum limits — which answer is the continuum's (issue 12)\n\n");
  fprintf(P, "**Paper:** model A (R = 20 d0, nonlinear springs) and model B (437/1189 modes) are two discretisations of one elastic disk, "
             "\"almost identical\" above 0.1c.\n\n");
  fprintf(P, "**Ours** (%s): model A at R =", q ? "quick" : "full");
  for (int i = 0; i < fa[1].nR; i++) fprintf(P, " %g%s", fa[1].R[i], fa[1].sem_scaled[i] ? "*" : "");
  fprintf(P, " d0 (* = one orientation), a0 R = %g, both spring laws, extrapolated in d0/R; model B extrapolated in a0 and N (ref = K %d, %d modes, a0 R %g). "
             "Files: `continuum.csv`, `continuum_tasks.csv`%s.\n\n", a0R, Kref, mb[0].n_ref, a0ref, tin ? " (model A impacts read from a saved table)" : "");
  fprintf(P, "| v/c | A nl R=20 | A nl inf (p) | A lin R=20 | A lin inf (p) | B ref | B N->inf (a0 R 500) | B N, a0 -> inf | nonlin. (R=20) | "
             "discrete (lin, R=20) | A lin inf - B N | trunc. B | total A20nl - Bref |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double maxc = 0, maxn = 0;
  for (int j = 0; j < nv; j++) {
    const struct di_cont_fit *n = &fa[2 * j], *l = &fa[2 * j + 1];
    const struct di_cont_modal *b = &mb[j];
    fprintf(P, "| %g | %.5f%s | %.5f ± %.5f (%.2f) | %.5f | %.5f ± %.5f (%.2f) | %.5f | %.5f ± %.5f | %.5f ± %.5f | %+.5f | %+.5f | %+.5f | %+.5f | %+.5f |\n",
            v[j], n->mean[0], n->flips[0] ? " (plastic)" : "", n->e_inf, n->e_err, n->p_best, l->mean[0], l->e_inf, l->e_err, l->p_best,
            b->e_ref, b->e_N, b->e_N_err, b->e_inf, b->e_err, n->mean[0] - l->mean[0], l->mean[0] - l->e_inf, l->e_inf - b->e_N,
            b->e_N - b->e_ref, n->mean[0] - b->e_ref);
    if (!n->flips[0]) maxn = fmax(maxn, fabs(n->mean[0] - l->mean[0]));
    maxc = fmax(maxc, fabs(l->e_inf - b->e_N));
  }
  fprintf(P, "\n- Linear-spring model A and model B, both extrapolated: max |e_Alin,inf - e_B,N->inf (same wall)| = %.5f over these speeds%s.\n", maxc,
          q ? " (quick: 2 radii, no error bars)" : "");
  fprintf(P, "- Nonlinearity of the springs at R = 20 (elastic impacts): up to %.5f.\n", maxn);
out:
  if (r) { di_outfile_abort(&fo); di_outfile_abort(&ft); }
  free(t); free(fa); free(mb);
  return r;
}
