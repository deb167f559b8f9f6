/* Figs. 6 and 7: model B (N = 437 preset: nmax = kmax = 30), T = 1e-8 M c^2, 120 Gibbs samples
 * per speed (the paper's convention: sqrt(M) omega Q/sqrt(2), P/sqrt(2M) normal with variance
 * T, i.e. 2T per mode, docs/thermal.md §1). Fig. 6: <e(T)> - e(0) against v; Fig. 7: the
 * standard deviation sigma = sqrt(<(e - <e>)^2>) and the fraction of samples with e > 1.
 * At T > 0 a sample is not mirror-symmetric, so the body holds both parities (854 modes,
 * docs/thermal.md §2); the paper's cos-only model (424 modes by our count) is run too with a
 * third of the samples, to show what the other parity changes. e(0): cos parity, T = 0 (the
 * other parity is not excited at T = 0). Both figures share one ensemble: it is computed by
 * whichever of fig6/fig7 runs first and kept for the other (same mode, same process). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/ensemble.h"
#include "diskimpact/modal.h"
#include "diskimpact/units.h"
#include "diskimpact/table.h"
#include "diskimpact/theory.h"
#include "reproduce.h"

#define F67_T 1e-8
#define F67_MAXV 16

static const double v_quick[] = { 0.005, 0.02, 0.08, 0.3 };

struct f67_stat {
  int n, nfail, ngt1;
  double mean, sd, sem, min, max, eerr;
};

struct f67 {
  int valid, quick;
  int nv, samples, samples_cos, modes_all, modes_cos;
  double v[F67_MAXV], e0[F67_MAXV];
  struct f67_stat all[F67_MAXV], cos[F67_MAXV];
  double elapsed;
};

static struct f67 g_ens;

/* The samples of speed iv (ensemble.h) as the figure's table needs them. */
static int stat_of(const struct di_sweep_row *rows, int iv, int m, struct f67_stat *st, struct di_error *err)
{
  struct di_ensemble_opts o;
  di_ensemble_opts_default(&o);
  struct di_ensemble x;
  int r = di_ensemble_rows(rows + (size_t)iv * m, m, &o, &x, err);
  *st = (struct f67_stat){ .n = x.n, .nfail = x.n_failed, .ngt1 = x.n_gt1, .mean = x.e_mean, .sd = x.e_std, .sem = x.e_sem,
                           .min = x.e_min, .max = x.e_max, .eerr = x.energy_error_max };
  return r;
}

/* One model-B sweep at speeds v (c) with the given parity, temperature and samples. */
static int run_sweep(struct repro_ctx *rc, int parity, double T, int samples, const double *v, int nv, struct di_sweep_row **rows,
                     int *modes, long done0, long total, struct di_error *err)
{
  struct di_sweep_spec s;
  struct di_body_params bp = { .model = di_model_find("modal"),
                               .modal = { .nmax = 30, .kmax = 30, .sigma = 1.0 / 3.0, .a0 = 500.0, .parity = parity } };
  repro_spec(rc, &s, &bp, "sym4", 0.0);
  s.impact.temperature = T;
  const double theta0 = 0.0;
  s.theta = &theta0;
  s.ntheta = 1;
  s.samples = samples;
  s.nv = nv;
  struct di_body **b = NULL;
  double vi[F67_MAXV];
  int r = di_sweep_bodies(&s, &b, err);
  if (r) return r;
  const double c = di_body_units(b[0]).speed;
  for (int i = 0; i < nv; i++) vi[i] = v[i] * c;
  s.v = vi;
  *modes = di_body_size(b[0]);
  *rows = calloc((size_t)di_sweep_ntasks(&s), sizeof **rows);
  if (!*rows) r = DI_FAIL(err, DI_ENOMEM, "out of memory");
  else r = repro_sweep(rc, &s, b, *rows, done0, total, err);
  di_sweep_bodies_free(&s, b);
  return r;
}

static int ensemble(struct repro_ctx *rc, struct f67 *E, struct di_error *err)
{
  if (E->valid && E->quick == rc->quick) return DI_OK;
  memset(E, 0, sizeof *E);
  E->quick = rc->quick;
  if (rc->quick) {
    E->nv = (int)(sizeof v_quick / sizeof *v_quick);
    memcpy(E->v, v_quick, sizeof v_quick);
    E->samples = 12;
  } else {
    E->nv = 12;   /* log grid 0.002 .. 0.3 c */
    for (int i = 0; i < E->nv; i++) E->v[i] = 0.002 * pow(0.3 / 0.002, i / (double)(E->nv - 1));
    E->samples = 120;
  }
  E->samples_cos = E->samples / 3;
  const long total = (long)E->nv * (1 + E->samples + E->samples_cos);
  double t0 = repro_now();
  struct di_sweep_row *r0 = NULL, *rA = NULL, *rC = NULL;
  int m0, r;
  if ((r = run_sweep(rc, DI_MODAL_COS, 0.0, 1, E->v, E->nv, &r0, &m0, 0, total, err))) goto out;
  if ((r = run_sweep(rc, DI_MODAL_ALL, F67_T, E->samples, E->v, E->nv, &rA, &E->modes_all, E->nv, total, err))) goto out;
  if ((r = run_sweep(rc, DI_MODAL_COS, F67_T, E->samples_cos, E->v, E->nv, &rC, &E->modes_cos, (long)E->nv * (1 + E->samples), total, err)))
    goto out;
  for (int i = 0; i < E->nv; i++) {
    if (r0[i].status) { r = DI_FAIL(err, r0[i].status, "T = 0, v = %g: %s", E->v[i], r0[i].msg); goto out; }
    E->e0[i] = r0[i].res.e;
    if ((r = stat_of(rA, i, E->samples, &E->all[i], err)) || (r = stat_of(rC, i, E->samples_cos, &E->cos[i], err))) goto out;
  }
  E->elapsed = repro_now() - t0;
  E->valid = 1;
out:
  free(r0);
  free(rA);
  free(rC);
  return r;
}

static void write_csv_header(struct repro_ctx *rc, const struct f67 *E, FILE *fp)
{
  di_tprintf(fp, "# model B: modal, nmax 30, kmax 30, sigma 1/3, a0 500 /R, sym4, dt 0.005 R/c, theta 0, seed 1 (sample k: stream (1, task k))\n");
  di_tprintf(fp, "# thermal: T %.17g M c^2 (Gibbs, paper's convention: 2T per mode), COM not thermalised (P0 = -M v), %d samples per speed, "
              "parity all (%d modes)\n", F67_T, E->samples, E->modes_all);
  di_tprintf(fp, "# cos-only (the paper's model): parity cos (%d modes), same T, %d samples (streams (1, k) of that sweep); e0: parity cos, T 0\n",
          E->modes_cos, E->samples_cos);
  di_tprintf(fp, "# protocol: impact.h defaults (start/end where wall energy = 1e-12 KE); std = sample standard deviation (n - 1); sem = std/sqrt(n)\n");
  di_tprintf(fp, "# units: v in c; v_th = sqrt(T/M) = %.17g c\n", sqrt(F67_T));
  for (int i = 0; i < E->nv; i++) {
    const struct f67_stat *a = &E->all[i], *c = &E->cos[i];
    di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g\n", E->v[i], E->e0[i],
            a->mean, a->mean - E->e0[i], a->sem, a->sd, a->n, a->nfail, a->ngt1, a->n ? (double)a->ngt1 / a->n : NAN, a->min, a->max,
            c->mean, c->mean - E->e0[i], c->sd, c->n, c->n ? (double)c->ngt1 / c->n : NAN, fmax(a->eerr, c->eerr));
  }
  (void)rc;
}

static int write_csv(struct repro_ctx *rc, const struct repro_figure *f, const struct f67 *E, struct di_error *err)
{
  struct di_outfile fo = { 0 };
  int r = repro_csv_open(rc, f, &fo, "v,e0,e_mean,e_shift,e_sem,e_std,n,n_failed,n_gt1,frac_gt1,e_min,e_max,cos_e_mean,cos_e_shift,cos_e_std,cos_n,cos_frac_gt1,energy_error_max", err);
  if (r) return r;
  write_csv_header(rc, E, fo.fp);
  return di_outfile_commit(&fo, err);
}

static void params_line(struct repro_ctx *rc, const struct f67 *E, FILE *R)
{
  di_tprintf(R, "**Ours** (%s): model B, nmax = kmax = 30, a0 = 500/R, sym4 dt 5e-3, T = 1e-8 M c^2 (Gibbs, 2T per mode), %d samples per "
             "speed, %d speeds v/c =", rc->quick ? "quick" : "full", E->samples, E->nv);
  for (int i = 0; i < E->nv; i++) di_tprintf(R, " %.3g", E->v[i]);
  di_tprintf(R, ". **At T > 0 the body holds both parities by default: %d modes** (the paper's cos parity alone: %d; a thermal sample is "
             "not mirror-symmetric, docs/thermal.md); the cos-only model is run too (%d samples). e(0) = cos parity, T = 0. The COM is not "
             "thermalised, so the impact speed is exactly v. Ensemble time %.1f s.\n\n",
          E->modes_all, E->modes_cos, E->samples_cos, E->elapsed);
}

int fig6_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct f67 *E = &g_ens;
  int r = ensemble(rc, E, err);
  if (r || (r = write_csv(rc, f, E, err))) return r;
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 6 — mean shift <e(T)> - e(0) (model B, T = 1e-8 M c^2)\n\n");
  di_tprintf(R, "**Paper:** \"the fluctuation of COR at finite T becomes large, while the average is almost independent of temperature\" "
             "(120 samples, N = 437).\n\n");
  params_line(rc, E, R);
  di_tprintf(R, "| v/c | e(0) | <e(T)> - e(0) ± sem | shift/sem | std | cos-only shift | failed |\n|---|---|---|---|---|---|---|\n");
  double maxsh = 0, maxz = 0, maxrel = 0, maxcos = 0;
  int nfail = 0;
  for (int i = 0; i < E->nv; i++) {
    const struct f67_stat *a = &E->all[i];
    double sh = a->mean - E->e0[i];
    di_tprintf(R, "| %.3g | %.6f | %+.2e ± %.1e | %+.1f | %.2e | %+.2e | %d |\n", E->v[i], E->e0[i], sh, a->sem, sh / a->sem, a->sd,
            E->cos[i].mean - E->e0[i], a->nfail + E->cos[i].nfail);
    maxsh = fmax(maxsh, fabs(sh));
    maxz = fmax(maxz, fabs(sh / a->sem));
    maxrel = fmax(maxrel, fabs(sh) / a->sd);
    maxcos = fmax(maxcos, fabs(E->cos[i].mean - E->e0[i]));
    nfail += a->nfail + E->cos[i].nfail;
  }
  double maxrel_e = 0, maxrel_loss = 0;
  int nsig = 0;
  for (int i = 0; i < E->nv; i++) {
    double sh = fabs(E->all[i].mean - E->e0[i]);
    maxrel_e = fmax(maxrel_e, sh / E->e0[i]);
    maxrel_loss = fmax(maxrel_loss, sh / (1 - E->e0[i]));
    nsig += sh > 3 * E->all[i].sem;
  }
  di_tprintf(R, "\n- Largest |<e(T)> - e(0)| = **%.2e** (both parities; cos-only: %.2e) = %.3f%% of e(0); at most %.2f standard deviations "
             "of e; %d of %d speeds differ from e(0) by more than 3 standard errors (max %.1f). %s\n",
          maxsh, maxcos, 100 * maxrel_e, maxrel, nsig, E->nv, maxz,
          maxrel_e < 1e-3 ? "**Agrees**: the mean is nearly T-independent (every shift below 0.1% of e, and below the spread of e)." :
                            "**Disagrees**: the mean moves by more than 0.1% of e.");
  di_tprintf(R, "- Against the loss 1 - e(0) the shift is up to %.0f%%: at the lowest speeds the loss itself is tiny (1 - e(0) = %.1e at "
             "v = %.3gc), so there the thermal shift is as large as the loss, though not significant (see shift/sem).\n",
          100 * maxrel_loss, 1 - E->e0[0], E->v[0]);
  if (nfail) di_tprintf(R, "- %d impacts failed numerically (see the CSV).\n", nfail);
  return DI_OK;
}

int fig7_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct f67 *E = &g_ens;
  int r = ensemble(rc, E, err);
  if (r || (r = write_csv(rc, f, E, err))) return r;
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 7 — standard deviation of e and e > 1 (model B, T = 1e-8 M c^2)\n\n");
  di_tprintf(R, "**Paper:** sigma = sqrt(<(e - <e>)^2>) is large at small v (when the thermal speed v_th = sqrt(T/M) is not negligible); "
             "\"in some trials at high temperature COR becomes larger than 1, though the average is less than 1\".\n\n");
  params_line(rc, E, R);
  di_tprintf(R, "| v/c | std(e) | std × v/v_th | e > 1 | min e | max e | cos-only std | cos-only e > 1 |\n|---|---|---|---|---|---|---|---|\n");
  const double vth = sqrt(F67_T);
  int ngt1 = 0, n = 0, cgt1 = 0, cn = 0;
  double vv[F67_MAXV], sd[F67_MAXV];
  for (int i = 0; i < E->nv; i++) {
    const struct f67_stat *a = &E->all[i], *c = &E->cos[i];
    di_tprintf(R, "| %.3g | %.3e | %.3g | %d/%d | %.5f | %.5f | %.3e | %d/%d |\n", E->v[i], a->sd, a->sd * E->v[i] / vth, a->ngt1, a->n, a->min,
            a->max, c->sd, c->ngt1, c->n);
    ngt1 += a->ngt1; n += a->n; cgt1 += c->ngt1; cn += c->n;
    vv[i] = E->v[i];
    sd[i] = a->sd;
  }
  double beta = NAN, berr = NAN, pref = NAN, vgt1 = 0;
  struct di_error e2 = { 0 };
  int fit;
  for (int i = 0; i < E->nv; i++) if (E->all[i].ngt1 || E->cos[i].ngt1) vgt1 = E->v[i];
  /* speeds where the mean is >= 1: how far, in standard errors */
  double worst = -INFINITY;
  int nmean1 = 0, iw = 0;
  for (int i = 0; i < E->nv; i++)
    if (E->all[i].mean >= 1.0) {
      nmean1++;
      if ((E->all[i].mean - 1) / E->all[i].sem > worst) { worst = (E->all[i].mean - 1) / E->all[i].sem; iw = i; }
    }
  di_tprintf(R, "\n- Fraction of impacts with e > 1: **%d of %d = %.1f%%** over all speeds (cos-only model: %d of %d = %.1f%%), all at "
             "v <= %.3gc. ", ngt1, n, n ? 100.0 * ngt1 / n : 0.0, cgt1, cn, cn ? 100.0 * cgt1 / cn : 0.0, vgt1);
  if (nmean1)
    di_tprintf(R, "The mean is >= 1 at %d speed(s), at most by %.1e ± %.1e (%.1f sem, v = %.3gc): consistent with a mean at or below 1. ",
            nmean1, E->all[iw].mean - 1, E->all[iw].sem, worst, E->v[iw]);
  else
    di_tprintf(R, "The mean is below 1 at every speed. ");
  di_tprintf(R, "%s\n", ngt1 > 0 && (!nmean1 || worst < 2) ? "**Agrees** with \"some e > 1, average < 1\"." :
                                                        "**Disagrees** (no e > 1 at this temperature, or a mean significantly above 1).");
  /* fluctuations at small against large v */
  double slo = 0, shi = 0, smax = 0, vmax = NAN;
  int nlo = 0, nhi = 0, imax = 0;
  for (int i = 0; i < E->nv; i++) {
    if (E->v[i] < 0.02) { slo += E->all[i].sd; nlo++; }
    if (E->v[i] > 0.1) { shi += E->all[i].sd; nhi++; }
    if (E->all[i].sd > smax) { smax = E->all[i].sd; vmax = E->v[i]; imax = i; }
  }
  slo /= nlo ? nlo : 1;
  shi /= nhi ? nhi : 1;
  fit = 0;
  if (E->nv - imax >= 3) fit = di_fit_power(vv + imax, sd + imax, (size_t)(E->nv - imax), &beta, &berr, &pref, &e2) == 0;
  di_tprintf(R, "- std(e): largest %.2e at v = %.3gc; mean over v < 0.02c %.2e against %.2e over v > 0.1c (ratio %.1f)", smax, vmax, slo, shi,
          shi > 0 ? slo / shi : NAN);
  if (fit) di_tprintf(R, "; above the maximum std ∝ v^-beta with beta = %.2f ± %.2f (di_fit_power; beta = 1 would be std ∝ v_th/v)", beta, berr);
  di_tprintf(R, ". Below the maximum the std falls again: e is pinned near 1 there (1 - e(0) = %.1e at %.3gc). %s\n", 1 - E->e0[0], E->v[0],
          nlo && nhi && slo > 2 * shi ? "**Agrees**: the fluctuations are large at small v." :
                                        "**Disagrees**: the fluctuations are not larger at small v.");
  return DI_OK;
}
