/* Fig. 2's impacts in one pool (fig2.h): before, the three sweeps ran one after the
 * other and then the continuum check's model-A impacts at R = 40 and 60 d0 ran alone
 * on one core (the R = 60 one ~27 Fig. 2 impacts long), and three of its seven impacts
 * repeated sweep tasks. Now every task goes to one pool, the costliest first. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/describe.h"
#include "diskimpact/units.h"
#include "fig2.h"
#include "reproduce_pool.h"

void f2_cont_setup(struct repro_ctx *rc, struct f2_cont *c)
{
  memset(c, 0, sizeof *c);
  c->v = 0.1;
  c->n = rc->quick ? F2_NB : F2_NC;
  static const int K[F2_NB] = { 30, 40, 50, 60 };
  static const double Rs[F2_NC - F2_NB] = { 20, 40, 60 };
  for (int i = 0; i < c->n; i++) {
    struct di_body_params *bp = &c->bp[i];
    if (i < F2_NB) {
      bp->model = di_model_find("modal");
      bp->modal = (struct di_modal_params){ .nmax = K[i], .kmax = K[i], .sigma = 1.0 / 3.0, .a0 = 500.0 };
    } else {
      const double R = Rs[i - F2_NB];
      bp->model = di_model_find("lattice");
      bp->lattice = (struct di_lattice_params){ .radius = R, .theta = M_PI / 72.0, .a0 = 500.0 / R, .wall = DI_WALL_ALL, .disorder_seed = 1 };
    }
  }
}

/* Estimated cost of one impact (ordering only): coordinates x steps. The run lasts about the
 * approach and the departure through the wall's range (a0 R = 500: 0.055 R each way) plus the
 * contact, ~3.2 sqrt(ln 4c/v) R/c. (A model-B step costs more per coordinate than a model-A
 * one: its quadrature; B's impacts are short and come last anyway.) */
static double est_cost(const struct di_body *b, double v_c, double dt)
{
  const double T = 0.11 / v_c + 3.2 * sqrt(log(4.0 / v_c));
  return (double)b->n * T * di_body_units(b).time / dt;
}

struct f2_pool {
  struct repro_ctx *rc;
  const struct f2_sweep *sw;
  int nsw, ntask;               /* sweep tasks: jobs 0..ntask-1 */
  int first[8];                 /* first job of sweep m */
  struct di_body *cb[F2_NC];    /* continuum bodies to run (NULL: reused) */
  struct di_impact_opts co[F2_NC];
  int cjob[F2_NC];              /* job -> continuum item, for jobs >= ntask */
  struct di_impact_result cres[F2_NC];
  long done, total;
};

static int pool_run(void *ctx, int j, struct di_error *err)
{
  struct f2_pool *P = ctx;
  if (j < P->ntask) {
    int m = 0;
    while (m + 1 < P->nsw && j >= P->first[m + 1]) m++;
    const int k = j - P->first[m];
    di_sweep_task_run(P->sw[m].s, P->sw[m].b, k, &P->sw[m].rows[k]);   /* failures stay in the row */
    return DI_OK;
  }
  const int i = P->cjob[j - P->ntask];
  return di_impact_run(P->cb[i], &P->co[i], &P->cres[i], err);
}

static void pool_done(void *ctx, int j, int status)
{
  struct f2_pool *P = ctx;
  repro_progress(P->rc, ++P->done, P->total);
}

/* The sweep task equal to item i (same body parameters, speed and impact options, T = 0), or -1. */
static int same_task(const struct f2_sweep *sw, const struct di_body_params *bp, double v_int, const struct di_impact_opts *o, int *task)
{
  const uint64_t h = di_body_params_hash(bp, 0);
  const struct di_sweep_spec *s = sw->s;
  const struct di_impact_opts *q = &s->impact;
  if (q->scheme != o->scheme || q->dt != o->dt || q->temperature != 0.0 || o->temperature != 0.0 || q->gap_eps != o->gap_eps ||
      q->end_eps != o->end_eps || q->contact_frac != o->contact_frac || q->energy_tol != o->energy_tol ||
      q->energy_every != o->energy_every || q->tmax != o->tmax || s->samples != 1)
    return 0;
  for (int it = 0; it < s->ntheta; it++) {
    struct di_body_params p = s->body;
    di_body_params_set_theta(&p, s->theta[it]);
    if (di_body_params_hash(&p, 0) != h) continue;
    for (int iv = 0; iv < s->nv; iv++)
      if (s->v[iv] == v_int) { *task = iv * s->ntheta + it; return 1; }
  }
  return 0;
}

int f2_run_all(struct repro_ctx *rc, const struct f2_sweep *sw, int nsw, struct f2_cont *c, struct di_error *err)
{
  struct f2_pool P = { .rc = rc, .sw = sw, .nsw = nsw };
  int r = DI_OK, nc = 0, reuse_m[F2_NC], reuse_k[F2_NC];
  for (int m = 0; m < nsw; m++) { P.first[m] = P.ntask; P.ntask += di_sweep_ntasks(sw[m].s); }
  for (int i = 0; i < c->n && !r; i++) {
    reuse_m[i] = -1;
    if ((r = di_body_create(&c->bp[i], &P.cb[i], err))) break;
    struct di_impact_opts *o = &P.co[i];
    di_impact_opts_default(o);
    if (i < F2_NB) {   /* model B: sym4 at its default step; model A: the figures' integrator */
      o->scheme = di_scheme_find("sym4");
      o->dt = di_model_dt_default(c->bp[i].model, o->scheme);
    } else
      repro_impact_a(rc, o);
    o->v = c->v * di_body_units(P.cb[i]).speed;
    c->size[i] = di_body_size(P.cb[i]);
    for (int m = 0; m < nsw && reuse_m[i] < 0; m++)
      if (same_task(&sw[m], &c->bp[i], o->v, o, &reuse_k[i])) reuse_m[i] = m;
    if (reuse_m[i] >= 0) { di_body_free(P.cb[i]); P.cb[i] = NULL; }
    else P.cjob[nc++] = i;
  }
  const int n = P.ntask + nc;
  P.total = n;
  double *cost = r ? NULL : malloc(sizeof(double) * (size_t)n);
  if (!r && !cost) r = DI_FAIL(err, DI_ENOMEM, "out of memory");
  if (!r) {
    for (int m = 0; m < nsw; m++) {
      const struct di_sweep_spec *s = sw[m].s;
      const double cu = di_body_units(sw[m].b[0]).speed;
      for (int k = 0; k < di_sweep_ntasks(s); k++) {
        int iv, it, sm;
        di_sweep_task(s, k, &iv, &it, &sm);
        cost[P.first[m] + k] = est_cost(sw[m].b[it], s->v[iv] / cu, s->impact.dt);
      }
    }
    for (int q = 0; q < nc; q++) cost[P.ntask + q] = est_cost(P.cb[P.cjob[q]], c->v, P.co[P.cjob[q]].dt);
    struct repro_pool pool = { .n = n, .cost = cost, .threads = rc->threads, .run = pool_run, .done = pool_done, .ctx = &P, .name = "fig2" };
    r = repro_pool_run(&pool, err);
  }
  for (int i = 0; !r && i < c->n; i++) {
    if (reuse_m[i] < 0) { c->e[i] = P.cres[i].e; continue; }
    const struct di_sweep_row *row = &sw[reuse_m[i]].rows[reuse_k[i]];
    if (row->status) { r = DI_FAIL(err, row->status, "%s", row->msg); break; }
    c->e[i] = row->res.e;
  }
  for (int i = 0; i < c->n; i++) di_body_free(P.cb[i]);
  free(cost);
  return r;
}
