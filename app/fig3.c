/* Fig. 3: total wall force F_tot against the deformation h during one impact of model B
 * (1189-mode preset, a0 = 500/R, T = 0) at v = 0.01c (a) and 0.001c (b), with the 2D Hertz
 * curve (the contact law of an impact, h = u [ln(R/u) - (1+sigma)/4], docs/theory.md §1.1; the
 * printed C = 1 + sigma law is reported for comparison), and the quasi-static curve of eq. (2d-quasi) with that law
 * (A fitted to the simulated e). Both deformations are kept (diskimpact/hysteresis.h):
 * h_own (the disk's own compression) and the approach d = R - y0 (with the wall's give),
 * which is what makes panel (b) look linear (docs/theory.md). Full mode adds v = 0.04c, 0.1c
 * (the paper's "self-similar at 0.04c, noisy at 0.1c") and model A at 0.01c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_fit.h>

#include "diskimpact/body.h"
#include "diskimpact/table.h"
#include "diskimpact/hysteresis.h"
#include "diskimpact/units.h"
#include "reproduce.h"

struct case3 {
  int modelA;    /* 0: model B 1189 preset, 1: model A (1459 points, a0 = 25/d0, sym4, theta = 2.5 deg) */
  double v;      /* c */
};

static const struct case3 c_full[] = { { 0, 0.01 }, { 0, 0.001 }, { 0, 0.04 }, { 0, 0.1 }, { 1, 0.01 } };
static const struct case3 c_quick[] = { { 0, 0.01 }, { 0, 0.001 } };

#define QS_POINTS 400
#define HERTZ_POINTS 200
#define MAX_ROWS 3000

/* Relative rms residual of a straight-line fit F = c0 + c1 x over the compression branch
 * (first F > 1% peak up to the turning point k_turn), in units of the peak force. */
static double linearity(const struct di_hysteresis *hy, size_t k_turn, int approach)
{
  size_t k0 = 0;
  while (k0 < k_turn && hy->p[k0].force <= 0.01 * hy->peak_force) k0++;
  size_t n = k_turn > k0 ? k_turn - k0 + 1 : 0;
  if (n < 3) return NAN;
  double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
  if (!x || !y) { free(x); free(y); return NAN; }
  for (size_t i = 0; i < n; i++) {
    x[i] = approach ? hy->p[k0 + i].approach : hy->p[k0 + i].h_own;
    y[i] = hy->p[k0 + i].force;
  }
  double c0, c1, c00, c01, c11, chisq;
  gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &c00, &c01, &c11, &chisq);
  free(x);
  free(y);
  return sqrt(chisq / (double)n) / hy->peak_force;
}

static double hertz_at(const struct di_hertz *hz, double h)
{
  double F;
  struct di_error e;
  if (h <= 0.0) return 0.0;
  return di_hertz_force(hz, h, &F, &e) == DI_OK ? F : NAN;
}

int fig3_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  const struct case3 *cs = rc->quick ? c_quick : c_full;
  const int nc = rc->quick ? (int)(sizeof c_quick / sizeof *c_quick) : (int)(sizeof c_full / sizeof *c_full);
  struct di_hertz hz, hz_gz;
  di_hertz_default(&hz);
  di_hertz_default(&hz_gz);
  hz.constant = DI_HERTZ_IMPACT;   /* the verified law (docs/theory.md §1.1) */
  struct di_outfile fo = { 0 };
  struct di_body *bB = NULL, *bA = NULL;
  struct di_hysteresis hy = { 0 };
  double qh[QS_POINTS], qF[QS_POINTS];
  int r;
  struct di_body_params pB, pA;
  memset(&pB, 0, sizeof pB);
  memset(&pA, 0, sizeof pA);
  pB.model = di_model_find("modal");
  pB.modal = (struct di_modal_params){ .nmax = 50, .kmax = 50, .sigma = 1.0 / 3.0, .a0 = 500.0 };
  pA.model = di_model_find("lattice");
  pA.lattice = (struct di_lattice_params){ .radius = 20.0, .theta = M_PI / 72.0, .a0 = 25.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  if ((r = di_body_create(&pB, &bB, err))) goto out;
  if ((r = repro_csv_open(rc, f, &fo, "series,model,v,kind,t,h_own,approach,force,hertz_own", err))) goto out;
  FILE *fp = fo.fp;
  di_tprintf(fp, "# model B: modal preset 1189 (nmax 50, kmax 50 -> %d modes), a0 500 /R, sigma 1/3, sym4, dt 0.005 R/c, T 0\n",
          di_body_size(bB));
  if (!rc->quick)
    di_tprintf(fp, "# model A (series with model = A): lattice 1459 points, radius 20 d0, a0 25 /d0, theta 2.5 deg, sym4, dt 0.005 sqrt(m/kappa), T 0\n");
  di_tprintf(fp, "# Hertz: the contact law of an impact, h = u [ln(R/u) - (1+sigma)/4], u = F/(pi Y) (docs/theory.md 1.1), NaN beyond h_max; "
              "quasi-static: eq. (2d-quasi) with ln(4/h) replaced by that law's L(h) = pi Y h/F(h), A fitted to e\n");
  di_tprintf(fp, "# kind 0 = simulation (every k-th step, at most %d rows per series), 1 = quasi-static curve (h, F), 2 = Hertz curve F(h)\n", MAX_ROWS);
  di_tprintf(fp, "# h_own = own compression (COM to lowest rim point, no wall give); approach = R - y0 shifted to 0 where F first exceeds 1%% "
              "of its peak (includes the wall's give); units: t in R/c, lengths in R, force in M c^2/R\n");

  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 3 — wall force against compression (hysteresis)\n\n");
  di_tprintf(R, "**Paper:** model B (1189 modes), T = 0: at v = 0.01c F_tot(h) shows hysteresis (compression and rebound not "
             "symmetric), still self-similar at 0.04c, noisy at 0.1c; at 0.001c the loop almost disappears and F_tot is almost a "
             "linear function of h, deviating from Hertz and from the quasi-static theory; the turning point (largest F_tot) is "
             "apart from the Hertz curve, whereas the quasi-static theory has zero dissipative force there.\n\n");
  di_tprintf(R, "**Ours.** Loop areas are ∮F dh, compression minus restitution branch. Over the COM approach d = R - y0 it equals "
             "the energy left in vibration, (1 - e^2) M v^2/2, exactly (work-energy theorem; the column *area/loss - 1* checks the "
             "quadrature); over the own compression h_own it differs by ∮F dy_min, work exchanged through the wall's give. "
             "Turning point = maximal h_own; deviation = F/F_Hertz(h_own) - 1 (contact law of an impact, docs/theory.md §1.1). Linearity = rms residual of a "
             "straight-line fit to the compression branch, relative to the peak force.\n\n");
  di_tprintf(R, "| model | v/c | e | 1-e^2 | area(d)/loss - 1 | area(h_own) (M c^2) | area(d) (M c^2) | h_own max (R) | F turn (M c^2/R) | "
             "F_Hertz(h_own) | deviation | linearity vs d | linearity vs h_own | A_qs (R/c) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double loss01[2] = { NAN, NAN }, dev01[2] = { NAN, NAN }, linh01[2] = { NAN, NAN }, lind01[2] = { NAN, NAN };
  double hmax01[2] = { NAN, NAN }, dturn01[2] = { NAN, NAN }, devgz01[2] = { NAN, NAN };
  long total = nc;
  for (int ic = 0; ic < nc; ic++) {
    repro_progress(rc, ic, total);
    const struct case3 *c = &cs[ic];
    struct di_body *b = bB;
    if (c->modelA) {
      if (!bA && (r = di_body_create(&pA, &bA, err))) goto out;
      b = bA;
    }
    struct di_impact_opts o;
    di_impact_opts_default(&o);
    o.scheme = di_scheme_find("sym4");
    o.dt = o.scheme->dt_default;
    o.v = c->v * di_body_units(b).speed;
    if ((r = di_hysteresis_run(b, &o, &hz, &hy, err))) goto out;
    double A = 0.0;
    if ((r = di_qs2d_curve_law(hy.v, hy.e < 1.0 ? hy.e : 1.0, QS_POINTS, &hz, &A, qh, qF, err))) goto out;
    size_t kt = 0;
    for (size_t k = 0; k < hy.n; k++)
      if (hy.p[k].h_own > hy.p[kt].h_own) kt = k;
    double lin_d = linearity(&hy, kt, 1), lin_h = linearity(&hy, kt, 0);
    const char *mn = c->modelA ? "A" : "B";
    size_t every = hy.n / MAX_ROWS + 1;
    for (size_t k = 0; k < hy.n; k += every) {
      const struct di_hyst_point *p = &hy.p[k];
      di_tprintf(fp, "%d,%s,%.17g,0,%.17g,%.17g,%.17g,%.17g,%.17g\n", ic, mn, c->v, p->t, p->h_own, p->approach, p->force,
              hertz_at(&hz, p->h_own));
    }
    for (int i = 0; i < QS_POINTS; i++)
      di_tprintf(fp, "%d,%s,%.17g,1,nan,%.17g,nan,%.17g,%.17g\n", ic, mn, c->v, qh[i], qF[i], hertz_at(&hz, qh[i]));
    double hmax_plot = 1.2 * fmax(hy.h_max, hy.p[kt].approach);
    for (int i = 0; i <= HERTZ_POINTS; i++) {
      double h = hmax_plot * i / HERTZ_POINTS;
      if (hertz_at(&hz, h) > 1.5 * hy.peak_force) break;  /* keep the plot on the simulated range */
      di_tprintf(fp, "%d,%s,%.17g,2,nan,%.17g,nan,%.17g,%.17g\n", ic, mn, c->v, h, hertz_at(&hz, h), hertz_at(&hz, h));
    }
    di_tprintf(fp, "# result series %d (model %s, v %.17g): e %.17g, loss %.17g, area_approach %.17g, area_own %.17g, area_give %.17g, "
                "h_max %.17g, F_turn %.17g, F_hertz %.17g, deviation %.17g, linearity_d %.17g, linearity_h %.17g, A_qs %.17g\n",
            ic, mn, c->v, hy.e, hy.loss, hy.area_approach, hy.area_own, hy.area_give, hy.h_max, hy.force_turn, hy.hertz_turn,
            hy.turn_dev, lin_d, lin_h, A);
    di_tprintf(R, "| %s | %g | %.10f | %.3g | %.2g | %.4g | %.4g | %.4g | %.4g | %.4g | %+.3f | %.3g | %.3g | %.3g |\n", mn, c->v, hy.e,
            1 - hy.e * hy.e, hy.area_approach / hy.loss - 1, hy.area_own, hy.area_approach, hy.h_max, hy.force_turn, hy.hertz_turn,
            hy.turn_dev, lin_d, lin_h, A);
    if (ic < 2) {
      loss01[ic] = 1 - hy.e * hy.e;
      dev01[ic] = hy.turn_dev;
      { double Fg = NAN; struct di_error e3; if (di_hertz_force(&hz_gz, hy.h_max, &Fg, &e3)) Fg = NAN; devgz01[ic] = hy.force_turn / Fg - 1.0; }
      linh01[ic] = lin_h;
      lind01[ic] = lin_d;
      hmax01[ic] = hy.h_max;
      dturn01[ic] = hy.p[kt].approach;
    }
    di_hysteresis_free(&hy);
  }
  repro_progress(rc, total, total);
  /* verdicts from the numbers of the two paper cases (series 0: 0.01c, series 1: 0.001c) */
  di_tprintf(R, "\n- Loop: 1 - e^2 = %.3g at 0.01c and %.3g at 0.001c (ratio %.2g): %s.\n", loss01[0], loss01[1],
          loss01[1] / loss01[0], loss01[1] < 1e-3 * loss01[0] ? "the loop essentially disappears at 0.001c — **agrees**" : "**disagrees**");
  di_tprintf(R, "- Turning point: F/F_Hertz(h_own) - 1 = %+.3f at 0.01c and %+.3f at 0.001c; the quasi-static theory (any A) has 0 there. "
             "%s\n", dev01[0], dev01[1],
          fabs(dev01[1]) > 0.05 ? "The turning point is off the Hertz curve, more so at the lower speed — **agrees** with the paper." :
                                  "Within 5% of Hertz — **disagrees** with the paper's clear deviation.");
  di_tprintf(R, "- Against the printed law (C = 1 + sigma, (1-sigma^2) in the log) the deviations would be %+.3f and %+.3f: the law "
             "of an impact gives a %s force at a given h.\n", devgz01[0], devgz01[1], devgz01[0] < dev01[0] ? "larger" : "smaller");
  di_tprintf(R, "- Linearity at 0.001c (rms residual of a straight line / peak force): %.3g against h_own, %.3g against the approach d = R - y0. "
             "At turn, h_own = %.3g R while the approach d = %.3g R (d - h_own = wall's give since first contact = %.3g R). %s\n",
          linh01[1], lind01[1], hmax01[1], dturn01[1], dturn01[1] - hmax01[1],
          linh01[1] < lind01[1] ? "F_tot is almost exactly linear in the disk's own compression (a truncated mode set responds "
                                  "linearly to the wall's load, the paper's own explanation); against d = R - y0 the curve bends "
                                  "because the exponential wall's give grows like ln F / a0. So the paper's \"almost linear\" is "
                                  "reproduced for h = own compression." :
                                  "F_tot is closer to linear in the approach (which contains the wall's give) than in h_own.");
out:
  if (r) di_outfile_abort(&fo);
  else r = di_outfile_commit(&fo, err);
  di_hysteresis_free(&hy);
  if (bB) di_body_free(bB);
  if (bA) di_body_free(bA);
  return r;
}
