/* Fig. 11(a): plastic deformation of model A (1459 points, a0 = 100/d0, theta = 0, rc->schemeA) after an
 * impact at v = 0.22c, T = 0.03 m c^2 (sample 0 of seed 1): the final positions (COM frame, the
 * rigid rotation removed by di_lattice_residual) over the initial circle; flipped triangles
 * (Fig. 11(b)) and the residual rim deformation; the same impact at T = 0 is the elastic
 * reference. Section 6: the exponent of e ~ v^-alpha above v_cr at T = 0.03 (ensemble mean e on
 * a log grid of speeds above the edrop v_cr of Fig. 8, di_fit_power, standard error from the
 * scatter) against the paper's 1.2 and the dimensional plastic estimate 1/3 (eq. e-plastic). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_statistics_double.h>

#include "diskimpact/lattice.h"
#include "diskimpact/table.h"
#include "diskimpact/theory.h"
#include "diskimpact/units.h"
#include "reproduce.h"

#define F11_V 0.22
#define F11_T 0.03
#define F11_VEL 0.1   /* elastic reference speed */
#define F11_BOND_TOL 0.3
#define F11_MAXV 12

struct fin11 {
  struct di_lattice_residual res;
  int ok;
  double *x, *y;     /* final positions, COM frame, rotation removed, d0 */
};

static void finish(void *ctx, const struct di_body *b, const struct di_state *s)
{
  struct fin11 *f = ctx;
  const struct di_lattice *L = (const struct di_lattice *)b;
  struct di_error e = { 0 };
  const int N = L->npoints;
  f->ok = di_lattice_residual(L, s->q, F11_BOND_TOL, &f->res, &e) == 0;
  f->x = malloc(sizeof(double) * (size_t)N);
  f->y = malloc(sizeof(double) * (size_t)N);
  if (!f->ok || !f->x || !f->y) { f->ok = 0; return; }
  di_lattice_unrotate(L, s->q, f->res.rot, NULL, NULL, f->x, f->y);
}

static int one(const struct repro_ctx *rc, const struct di_body *b, double v, double T, struct fin11 *f, struct di_impact_result *res,
               struct di_error *err)
{
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  repro_impact_a(rc, &o);   /* model A's integrator of the figures */
  o.v = v * di_body_units(b).speed;
  o.temperature = T;
  o.seed = 1;
  o.task = 0;
  o.finish = finish;
  o.finish_ctx = f;
  memset(f, 0, sizeof *f);
  int r = di_impact_run(b, &o, res, err);
  if (!r && !f->ok) r = DI_FAIL(err, DI_ENUMERIC, "residual deformation of the final state failed");
  return r;
}

int fig11_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct di_body_params bp;
  memset(&bp, 0, sizeof bp);
  bp.model = di_model_find("lattice");
  bp.lattice = (struct di_lattice_params){ .radius = 20.0, .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  struct di_body *b = NULL;
  struct fin11 fT, f0, fe;
  struct di_impact_result rT, r0, re;
  struct di_outfile fo = { 0 }, fa = { 0 };
  struct di_sweep_row *rows = NULL;
  struct di_body **bs = NULL;
  struct di_sweep_spec s;
  memset(&fT, 0, sizeof fT);
  memset(&f0, 0, sizeof f0);
  memset(&fe, 0, sizeof fe);
  memset(&s, 0, sizeof s);
  /* the alpha sweep: e at T = 0.03 on a log grid above v_cr (edrop, about 0.104c at T = 0.03 in Fig. 9) */
  const int nv = rc->quick ? 4 : 8, samples = rc->quick ? 3 : 10;
  const double vlo = 0.13, vhi = 0.4;
  double v[F11_MAXV], vi[F11_MAXV];
  for (int i = 0; i < nv; i++) v[i] = vlo * pow(vhi / vlo, i / (double)(nv - 1));
  const long total = 3 + (long)nv * samples;
  int r = di_body_create(&bp, &b, err);
  if (r) goto out;
  const int N = di_body_size(b);
  const double Rd = b->radius;
  repro_progress(rc, 0, total);
  /* elastic floor: T = 0 at 0.1c, below every orientation's first flip (docs/thermal.md §3) */
  if ((r = one(rc, b, F11_V, F11_T, &fT, &rT, err)) || (r = one(rc, b, F11_V, 0.0, &f0, &r0, err)) ||
      (r = one(rc, b, F11_VEL, 0.0, &fe, &re, err)))
    goto out;
  repro_spec_a(rc, &s, &bp);
  s.impact.temperature = F11_T;
  const double theta0 = 0.0;
  s.theta = &theta0;
  s.ntheta = 1;
  s.samples = samples;
  s.nv = nv;
  if ((r = di_sweep_bodies(&s, &bs, err))) goto out;
  for (int i = 0; i < nv; i++) vi[i] = v[i] * di_body_units(bs[0]).speed;
  s.v = vi;
  rows = calloc((size_t)di_sweep_ntasks(&s), sizeof *rows);
  if (!rows) { r = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  if ((r = repro_sweep(rc, &s, bs, rows, 3, total, err))) goto out;
  double em[F11_MAXV], es[F11_MAXV], fl[F11_MAXV];
  int nok[F11_MAXV], nfail = 0;
  for (int i = 0; i < nv; i++) {
    double e[64];
    nok[i] = 0;
    fl[i] = 0;
    for (int j = 0; j < samples; j++) {
      const struct di_sweep_row *x = &rows[i * samples + j];
      if (x->status) { nfail++; continue; }
      e[nok[i]++] = x->res.e;
      fl[i] += x->res.defects;
    }
    em[i] = nok[i] ? gsl_stats_mean(e, 1, nok[i]) : NAN;
    es[i] = nok[i] > 1 ? gsl_stats_sd_m(e, 1, nok[i], em[i]) / sqrt((double)nok[i]) : NAN;
    if (nok[i]) fl[i] /= nok[i];
  }
  double alpha = NAN, aerr = NAN, pref = NAN;
  struct di_error e2 = { 0 };
  int fit = di_fit_power(v, em, (size_t)nv, &alpha, &aerr, &pref, &e2) == 0;

  /* ---- CSV: final positions; the initial circle is x^2 + y^2 = 1 (R units) ---- */
  if ((r = repro_csv_open(rc, f, &fo, "id,rim,x0,y0,x,y,x_T0,y_T0", err))) goto out;
  FILE *fp = fo.fp;
  di_tprintf(fp, "# model A: lattice, radius 20 d0 (%d points), a0 100 /d0, wall all, theta 0, %s, dt %.17g sqrt(m/kappa); v %.17g c; "
              "T %.17g m c^2 (sample 0 of seed 1, COM drift removed); reference: same impact at T 0\n", N, rc->schemeA->name, s.impact.dt,
              F11_V, F11_T);
  di_tprintf(fp, "# final state: where the impact ends (impact.h: COM receding, wall energy <= 1e-12 KE); positions relative to the final COM, "
              "rigid rotation removed (2D Kabsch, di_lattice_residual); lengths in R; initial circle: centre (0, 0), radius 1\n");
  di_tprintf(fp, "# T %g: e %.17g, flipped %d (max during %d), rim radial rms %.17g max %.17g d0, circle-fit rms %.17g (rest %.17g) d0, "
              "bonds |l - d0| > %g d0: %d (max %.17g), rot %.17g rad, energy error %.3g\n", F11_T, rT.e, fT.res.flipped, rT.defects_max,
          fT.res.rim_rms, fT.res.rim_max, fT.res.circle_rms, fT.res.circle_rms0, F11_BOND_TOL, fT.res.bonds_strained, fT.res.strain_max,
          fT.res.rot, rT.energy_error);
  di_tprintf(fp, "# T 0: e %.17g, flipped %d, rim radial rms %.17g max %.17g d0, circle-fit rms %.17g d0, bonds strained %d (max %.17g)\n", r0.e,
          f0.res.flipped, f0.res.rim_rms, f0.res.rim_max, f0.res.circle_rms, f0.res.bonds_strained, f0.res.strain_max);
  di_tprintf(fp, "# elastic floor, v %g c, T 0: e %.17g, flipped %d, rim radial rms %.17g max %.17g d0, bonds strained %d\n", F11_VEL, re.e,
          fe.res.flipped, fe.res.rim_rms, fe.res.rim_max, fe.res.bonds_strained);
  di_tprintf(fp, "# e ~ v^-alpha at T %g above v_cr (file %s_alpha.csv): alpha %.17g +- %.17g (di_fit_power over %d speeds %.17g..%.17g c)\n",
          F11_T, f->stem, alpha, aerr, nv, vlo, vhi);
  const struct di_lattice *L = (const struct di_lattice *)b;
  for (int k = 0, q = 0; k < N; k++) {
    int isrim = q < L->nrim && L->rim[q] == k;
    if (isrim) q++;
    di_tprintf(fp, "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k + 1, isrim, L->x0[k] / Rd, L->y0[k] / Rd, fT.x[k] / Rd, fT.y[k] / Rd,
            f0.x[k] / Rd, f0.y[k] / Rd);
  }
  {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s_alpha.csv", rc->dir, f->stem);
    if ((r = di_outfile_open(&fa, path, err))) goto out;
    di_table_begin(fa.fp, "v,n,e_mean,e_sem,flips_mean", rc->argc, rc->argv);
    di_tprintf(fa.fp, "# e(v) at T %g m c^2, model A as in %s.csv, %d samples per speed (streams (1, k)); fit e = p v^-alpha: alpha %.17g +- %.17g, "
                   "p %.17g\n", F11_T, f->stem, samples, alpha, aerr, pref);
    for (int i = 0; i < nv; i++) di_tprintf(fa.fp, "%.17g,%d,%.17g,%.17g,%.17g\n", v[i], nok[i], em[i], es[i], fl[i]);
  }

  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 11 — plastic deformation at v = 0.22c, T = 0.03 m c^2 (model A); e ~ v^-alpha\n\n");
  di_tprintf(R, "**Paper:** above the critical velocity the disk is plastically deformed (Fig. 11(a): final positions inside the initial "
             "circle, asymmetric because of the initial velocities); lattice triangles flip into an energetically equivalent "
             "configuration that is not released (Fig. 11(b)); above v_cr \"COR decreases more rapidly like e ~ v_i^-1.2 than ... "
             "e ~ v_i^-1/3\" of the dimensional plastic theory.\n\n");
  di_tprintf(R, "**Ours** (%s): 1459 points, a0 = 100/d0, theta = 0, %s dt %g, sample 0 of seed 1; final state where the impact ends "
             "(COM receding, wall energy <= 1e-12 KE), COM frame, rigid rotation removed; references: the same impact at T = 0, and an "
             "elastic floor (T = 0, v = 0.1c: below every orientation's first flip; the residual of a vibrating body is never 0). Bond "
             "strained: |l - d0| > %g d0. Files: `%s.csv` (positions), `%s_alpha.csv` (e(v) at T = 0.03).\n\n",
          rc->quick ? "quick" : "full", rc->schemeA->name, rc->dtA, F11_BOND_TOL, f->stem, f->stem);
  di_tprintf(R, "| impact | e | flipped triangles | rim radial residual rms / max (d0) | circle-fit rms (d0; rest %.3f) | bonds strained |\n"
             "|---|---|---|---|---|---|\n", fT.res.circle_rms0);
  di_tprintf(R, "| v = 0.22c, T = 0.03 | %.4f | **%d** | %.2f / %.2f (%.3f R) | %.2f | %d |\n", rT.e, fT.res.flipped, fT.res.rim_rms,
          fT.res.rim_max, fT.res.rim_max / Rd, fT.res.circle_rms, fT.res.bonds_strained);
  di_tprintf(R, "| v = 0.22c, T = 0 | %.4f | %d | %.2f / %.2f (%.3f R) | %.2f | %d |\n", r0.e, f0.res.flipped, f0.res.rim_rms, f0.res.rim_max,
          f0.res.rim_max / Rd, f0.res.circle_rms, f0.res.bonds_strained);
  di_tprintf(R, "| v = 0.1c, T = 0 (elastic floor) | %.4f | %d | %.2f / %.2f (%.3f R) | %.2f | %d |\n\n", re.e, fe.res.flipped, fe.res.rim_rms,
          fe.res.rim_max, fe.res.rim_max / Rd, fe.res.circle_rms, fe.res.bonds_strained);
  di_tprintf(R, "- Plastic at T = 0.03: %d flipped triangles and %d bonds left strained; residual rim displacement (rms) %.1f times the "
             "elastic floor (T = 0 at 0.22c: %.1f times, %d flips — at this orientation 0.22c is plastic even at T = 0; the paper's "
             "\"no plastic deformation\" is for v <= 0.2c). %s\n", fT.res.flipped, fT.res.bonds_strained, fT.res.rim_rms / fmax(1e-300, fe.res.rim_rms),
          f0.res.rim_rms / fmax(1e-300, fe.res.rim_rms), f0.res.flipped,
          fT.res.flipped > 0 && fT.res.rim_rms > 2 * fe.res.rim_rms ? "**Agrees** with Fig. 11: a frozen deformation." :
                                                                      "**Disagrees**: no clear residual deformation.");
  di_tprintf(R, "- e(v) at T = 0.03 over %.2g..%.2g c (%d speeds, %d samples each; mean e %.3f → %.3f):", vlo, vhi, nv, samples, em[0], em[nv - 1]);
  if (fit)
    di_tprintf(R, " fit e ∝ v^-alpha: **alpha = %.2f ± %.2f**; paper 1.2 (%+.1f sigma), dimensional theory 1/3 (%+.1f sigma). %s\n", alpha, aerr,
            (alpha - 1.2) / aerr, (alpha - 1.0 / 3.0) / aerr,
            fabs(alpha - 1.2) < fabs(alpha - 1.0 / 3.0) ? "Closer to the paper's 1.2 than to 1/3: the decrease is faster than the dimensional estimate."
                                                        : "Closer to 1/3 than to the paper's 1.2.");
  else
    di_tprintf(R, " the power-law fit failed (%s).\n", e2.msg);
  if (nfail) di_tprintf(R, "- %d impacts of the alpha sweep failed numerically.\n", nfail);
out:
  if (r) { di_outfile_abort(&fo); di_outfile_abort(&fa); }
  else if ((r = di_outfile_commit(&fo, err)) == DI_OK) r = di_outfile_commit(&fa, err);
  free(rows);
  if (bs) di_sweep_bodies_free(&s, bs);
  free(fT.x); free(fT.y); free(f0.x); free(f0.y); free(fe.x); free(fe.y);
  if (b) di_body_free(b);
  return r;
}
