/* Figs. 8 and 9: the critical velocity v_cr(T) of model A (1459 points, a0 = 100/d0, theta = 0,
 * model A's integrator of the figures (rc->schemeA), 10 thermal samples, seed 1) by bracket + bisection (diskimpact/critical.h).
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
#include "reproduce_pool.h"

struct f89 g89;

static void spec_of(struct repro_ctx *rc, const struct f89 *E, struct di_critical_spec *cs, const double *theta)
{
  di_critical_spec_default(cs);
  cs->ens.body.model = di_model_find("lattice");
  cs->ens.body.lattice = (struct di_lattice_params){ .radius = E->radius, .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  di_impact_opts_default(&cs->ens.impact);
  repro_impact_a(rc, &cs->ens.impact);   /* model A's integrator of the figures */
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
  di_critical_memo_free(&E->memo);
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

/* A search's speeds from internal units to c. */
static void to_c(struct di_critical_result *q, double c)
{
  q->v_cr /= c;
  q->v_lo /= c;
  q->v_hi /= c;
  for (int k = 0; k < q->nevals; k++) q->ev[k].v /= c;
}

/* The jobs of the search phase, in one pool (reproduce_pool.h): the search of T index i for
 * each criterion, and the edrop scan split into its points (T i, x k).  Before, the edrop
 * searches and scans ran as one set of tasks (fig8) and the flips searches as a second
 * (fig9), each set ending with one core idle for about half a search; now one pool, the
 * costliest ready job first, the scan points (~11 impacts each) last to fill the end.  A
 * flips search waits for the edrop search of its T (it then finds that search's bracket
 * ensembles in the memo instead of running them a second time at the same moment), a scan
 * point for its v_cr.  Every job is deterministic and the memo (critical.h) returns what a
 * rerun would, so the results are bitwise those of the serial order. */
struct f89_pool {
  struct f89 *E;
  const struct di_critical_spec *cs[2];   /* [DI_CRIT_FLIPS], [DI_CRIT_EDROP] */
  struct di_body *const *b;
  double c;
  int guess[2];                           /* [DI_CRIT_EDROP]: its v_cr are there (or computed first) to start from */
  int nsearch, crit[2 * F89_MAXT];        /* jobs 0..nsearch-1: searches (criterion, T = j % nT) */
  double tt[2 * F89_MAXT + F89_MAXT * F89_MAXX];
  struct repro_ctx *rc;
  long done, total;
};

/* The neighbour whose v_cr starts the edrop search of T index i (-1: none, the plain search
 * of the whole bracket): two chains, up from the lowest T to the middle one and down from the
 * highest, so two searches run from the start and each later one waits for its neighbour. */
static int chain_prev(int i, int nT)
{
  const int mid = (nT - 1) / 2;
  return i <= mid ? i - 1 : (i + 1 < nT ? i + 1 : -1);
}

/* The guess of a search (internal units, 0 = none): edrop from the neighbouring T's edrop
 * v_cr, flips from the edrop v_cr of the same T (flips <= edrop at every T so far, and the
 * edrop search's ensembles near it, in the memo, give the flips outcome there for free). */
static double guess_of(const struct f89_pool *J, int crit, int i)
{
  const struct f89 *E = J->E;
  const int g = crit == DI_CRIT_EDROP ? chain_prev(i, E->nT) : i;
  if (g < 0 || !J->guess[DI_CRIT_EDROP]) return 0.0;
  const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][g];
  return q->bracketed ? q->v_cr * J->c : 0.0;
}

static int job_search(struct f89_pool *J, int crit, int i, struct di_error *err)
{
  struct di_critical_spec cs = *J->cs[crit];
  cs.ens.impact.temperature = J->E->T[i];
  cs.v_guess = guess_of(J, crit, i);
  struct di_critical_result *q = &J->E->res[crit][i];
  int r = di_critical_find(&cs, J->b, q, err);
  for (int k = 0; !r && k < q->nevals; k++) J->E->vin[crit][i][k] = q->ev[k].v;
  if (!r) to_c(q, J->c);
  return r;
}

static int job_scan(struct f89_pool *J, int i, int k, struct di_error *err)
{
  struct f89 *E = J->E;
  struct di_critical_spec cs = *J->cs[DI_CRIT_EDROP];
  cs.ens.impact.temperature = E->T[i];
  const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][i];
  if (!q->bracketed) return DI_OK;
  const double v = E->x[k] * q->v_cr * J->c;
  int r = di_critical_scan(&cs, J->b, &v, 1, &E->scan[i][k], err);
  if (!r) E->scan[i][k].v /= J->c;
  return r;
}

static int f89_job(void *ctx, int j, struct di_error *err)
{
  struct f89_pool *J = ctx;
  const int nT = J->E->nT;
  double t0 = repro_now();
  int r = j < J->nsearch ? job_search(J, J->crit[j], j % nT, err)
                         : job_scan(J, (j - J->nsearch) / J->E->nx, (j - J->nsearch) % J->E->nx, err);
  J->tt[j] = repro_now() - t0;
  return r;
}

static void f89_done(void *ctx, int j, int status)
{
  struct f89_pool *J = ctx;
  repro_progress(J->rc, ++J->done, J->total);
}

/* The searches of the criteria in want[] (and with scan, the edrop scan) for every T. */
static int run_pool(struct repro_ctx *rc, struct f89_pool *J, const int want[2], int do_scan, struct di_error *err)
{
  struct f89 *E = J->E;
  const int nT = E->nT;
  int n = 0, after[2 * F89_MAXT + F89_MAXT * F89_MAXX], edrop_job[F89_MAXT];
  double cost[2 * F89_MAXT + F89_MAXT * F89_MAXX];
  for (int i = 0; i < nT; i++) edrop_job[i] = -1;
  /* the edrop searches in two chains (chain_prev), each after its neighbour: the chains are the
   * critical path, so they go first (cost 100 + 10 x the searches left in the chain); then a
   * flips search (~3 evaluations, each stopped once decided) after the edrop search of its T,
   * cost 6; a scan point (1.1 ensembles) last, to fill the end */
  J->guess[DI_CRIT_EDROP] = want[DI_CRIT_EDROP] || E->have[DI_CRIT_EDROP];
  const int mid = (nT - 1) / 2;
  for (int i = 0; want[DI_CRIT_EDROP] && i < nT; i++) edrop_job[i] = i;   /* the first block */
  for (int crit = DI_CRIT_EDROP; crit >= DI_CRIT_FLIPS; crit--)
    for (int i = 0; want[crit] && i < nT; i++) {
      J->crit[n] = crit;
      const int prev = chain_prev(i, nT), left = i <= mid ? mid - i + 1 : i - mid;   /* searches left in its chain */
      after[n] = crit == DI_CRIT_FLIPS ? edrop_job[i] : prev >= 0 ? edrop_job[prev] : -1;
      cost[n] = crit == DI_CRIT_EDROP ? 100.0 + 10.0 * left : 6.0;
      n++;
    }
  J->nsearch = n;
  /* the search jobs must be j % nT = T index: both criteria fill whole blocks of nT */
  for (int i = 0; do_scan && i < nT; i++)
    for (int k = 0; k < E->nx; k++) {
      after[n] = edrop_job[i];
      cost[n] = 1.1;
      n++;
    }
  J->rc = rc;
  J->total = n;
  repro_progress(rc, 0, n);
  struct repro_pool pool = { .n = n, .cost = cost, .after = after, .threads = rc->threads, .run = f89_job, .done = f89_done, .ctx = J, .name = "fig89" };
  int r = repro_pool_run(&pool, err);
  if (r) return r;
  for (int j = 0; j < n; j++) {
    if (j < J->nsearch) E->t_search[J->crit[j]] += J->tt[j];
    else E->t_scan += J->tt[j];
  }
  return DI_OK;
}

int f89_ensure(struct repro_ctx *rc, struct f89 *E, int crit, int scan, struct di_error *err)
{
  setup(rc, E);
  if (E->have[crit] && (!scan || E->have_scan)) return DI_OK;
  /* what this process will ask for: Fig. 8 needs edrop + its scan, Fig. 9 both criteria;
   * run all of it in one pool when the figure that needs the rest is selected too */
  int want[2] = { 0, 0 };
  want[crit] = !E->have[crit];
  int do_scan = scan && !E->have_scan;
  if (repro_selected(rc, "fig9")) { want[DI_CRIT_EDROP] = !E->have[DI_CRIT_EDROP]; want[DI_CRIT_FLIPS] = !E->have[DI_CRIT_FLIPS]; }
  if (repro_selected(rc, "fig8") && !E->have_scan) { want[DI_CRIT_EDROP] = !E->have[DI_CRIT_EDROP]; do_scan = 1; }
  if (do_scan && !want[DI_CRIT_EDROP] && !E->have[DI_CRIT_EDROP]) want[DI_CRIT_EDROP] = 1;
  const double theta0 = 0.0;
  struct di_critical_spec cs[2];
  struct di_body **b = NULL;
  for (int k = 0; k < 2; k++) {
    spec_of(rc, E, &cs[k], &theta0);
    cs[k].criterion = k;
  }
  int r = di_sweep_bodies(&cs[0].ens, &b, err);
  if (r) return r;
  const double c = di_body_units(b[0]).speed;   /* the one conversion: c in, c out */
  for (int k = 0; k < 2; k++) {
    cs[k].v_lo *= c;
    cs[k].v_hi *= c;
    cs[k].v_min *= c;
    cs[k].v_max *= c;
    cs[k].tol *= c;
    cs[k].ens.threads = 1;      /* the jobs are the parallel level */
    cs[k].memo = &E->memo;
    cs[k].guess_width = 4.0 * cs[k].tol;   /* start cells of 0.0078 c (full), 0.025 c (quick): critical_search.h */
  }
  cs[DI_CRIT_FLIPS].decide_early = 1;   /* a flips ensemble stops once half of it is plastic, or can no longer be */
  E->npoints = di_body_size(b[0]);
  struct f89_pool J = { .E = E, .cs = { &cs[0], &cs[1] }, .b = b, .c = c };
  r = run_pool(rc, &J, want, do_scan, err);
  if (!r) {
    for (int k = 0; k < 2; k++) if (want[k]) E->have[k] = 1;
    if (do_scan) E->have_scan = 1;
    f89_count_impacts(E, c);
  }
  di_sweep_bodies_free(&cs[0].ens, b);
  return r;
}

const char *f89_crit_def(int crit)
{
  return crit == DI_CRIT_EDROP ? "lowest v with <e(T)> < e0(v) - 3 sem (e0: T = 0), \"edrop\""
                               : "lowest v at which >= 1/2 of the samples end with >= 1 flipped triangle, \"flips\"";
}

void f89_csv_params(const struct repro_ctx *rc, FILE *fp, const struct f89 *E)
{
  di_tprintf(fp, "# model A: lattice, radius %.17g d0 (%d points), a0 100 /d0, wall all, theta 0, %s, dt %.17g sqrt(m/kappa), seed 1, "
              "%d samples per T (stream (1, k)), COM drift removed\n", E->radius, E->npoints, rc->schemeA->name, rc->dtA, E->samples);
  di_tprintf(fp, "# v_cr search: bracket 0.05,%.17g c expanded within 0.02,1 c, bisection to %.17g c, v_cr = midpoint; common random numbers\n",
          E->bracket_hi, E->tol);
  di_tprintf(fp, "# v_cr search start (critical_search.h): the grid cell of that bisection of width <= %.17g c around a guess, "
              "edrop: the v_cr of the neighbouring T (two chains, from T = %.17g up and from T = %.17g down; those two: the whole bracket), "
              "flips: the edrop v_cr of the same T; moved by one cell while an end disagrees, then bisected: bitwise the plain search's bracket "
              "for a criterion monotone in v; flips ensembles stop once the outcome is certain\n", 4.0 * E->tol, E->T[0], E->T[E->nT - 1]);
  di_tprintf(fp, "# edrop: %s; flips: %s\n", f89_crit_def(DI_CRIT_EDROP), f89_crit_def(DI_CRIT_FLIPS));
  di_tprintf(fp, "# T in T0 = m c^2 (velocities Maxwellian, variance T/m per component); v in c\n");
}

/* ---------------- Fig. 8 ---------------- */
