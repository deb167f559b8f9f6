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
#include "diskimpact/units.h"
#include "fig89.h"

struct f89 g89;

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
  /* speeds in c here; f89_ensure converts them to the body's internal units (di_body_units) */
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
/* A search's speeds from internal units to c. */
static void to_c(struct di_critical_result *q, double c)
{
  q->v_cr /= c;
  q->v_lo /= c;
  q->v_hi /= c;
  for (int k = 0; k < q->nevals; k++) q->ev[k].v /= c;
}

int f89_ensure(struct repro_ctx *rc, struct f89 *E, int crit, int scan, struct di_error *err)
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
  const double c = di_body_units(b[0]).speed;   /* the one conversion: c in, c out */
  cs.v_lo *= c;
  cs.v_hi *= c;
  cs.v_min *= c;
  cs.v_max *= c;
  cs.tol *= c;
  E->npoints = di_body_size(b[0]);
  double t0 = repro_now();
  for (int i = 0; !E->have[crit] && i < E->nT; i++) {
    repro_progress(rc, i, 2L * E->nT);
    cs.ens.impact.temperature = E->T[i];
    if ((r = di_critical_find(&cs, b, &E->res[crit][i], err))) goto out;
    to_c(&E->res[crit][i], c);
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
      for (int k = 0; k < E->nx; k++) v[k] = E->x[k] * (q->bracketed ? q->v_cr * c : NAN);
      if (!q->bracketed) continue;
      if ((r = di_critical_scan(&cs, b, v, E->nx, E->scan[i], err))) goto out;
      for (int k = 0; k < E->nx; k++) E->scan[i][k].v /= c;
    }
    E->t_scan = repro_now() - t0;
    E->have_scan = 1;
  }
  repro_progress(rc, 2L * E->nT, 2L * E->nT);
out:
  di_sweep_bodies_free(&cs.ens, b);
  return r;
}

const char *f89_crit_def(int crit)
{
  return crit == DI_CRIT_EDROP ? "lowest v with <e(T)> < e0(v) - 3 sem (e0: T = 0), \"edrop\""
                               : "lowest v at which >= 1/2 of the samples end with >= 1 flipped triangle, \"flips\"";
}

void f89_csv_params(FILE *fp, const struct f89 *E)
{
  di_tprintf(fp, "# model A: lattice, radius %.17g d0 (%d points), a0 100 /d0, wall all, theta 0, sym4, dt 0.005 sqrt(m/kappa), seed 1, "
              "%d samples per T (stream (1, k)), COM drift removed\n", E->radius, E->npoints, E->samples);
  di_tprintf(fp, "# v_cr search: bracket 0.05,%.17g c expanded within 0.02,1 c, bisection to %.17g c, v_cr = midpoint; common random numbers\n",
          E->bracket_hi, E->tol);
  di_tprintf(fp, "# edrop: %s; flips: %s\n", f89_crit_def(DI_CRIT_EDROP), f89_crit_def(DI_CRIT_FLIPS));
  di_tprintf(fp, "# T in T0 = m c^2 (velocities Maxwellian, variance T/m per component); v in c\n");
}

/* ---------------- Fig. 8 ---------------- */
