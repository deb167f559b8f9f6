/* Figs. 1 and 10, the paper's schematics, drawn from the model's own geometry.
 *
 * Fig. 1: model A as it starts an impact — the 1459-point triangular lattice (R = 20 d0,
 * theta = 0) with its springs, the lowest rim point at the protocol's start gap above the
 * wall y = 0 (wall energy 1e-12 of the kinetic energy, impact.h), moving at -v.
 * Fig. 10: the same disk at the moment of peak wall force of that impact (v = 0.05c,
 * a0 = 100/d0, sym4): positions, the points of the contact region (the fewest points that
 * carry 99% of the wall force), and the undeformed circle about the same
 * centre of mass, so the compression h and the contact width are read off the plot.
 * Both come from one di_impact_run with an observer (the step-0 state and the state of
 * largest total wall force). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/lattice.h"
#include "diskimpact/table.h"
#include "diskimpact/units.h"
#include "reproduce.h"

#define F1_V 0.05
#define F1_CONTACT_SHARE 0.99   /* contact region: the points carrying this share of the wall force */

static int desc(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x < y) - (x > y);
}

struct snap {
  int N;
  double *q0;          /* step-0 positions (2N, d0) */
  double *qp;          /* positions at the largest total wall force */
  double fmax, tmax;   /* that force and its time (internal units) */
  int have0;
};

static void observe(void *ctx, const struct di_body *b, const struct di_state *s, const struct di_wall *w, double ycom,
                    double vycom, double h)
{
  struct snap *sn = ctx;
  if (!sn->have0) {
    memcpy(sn->q0, s->q, sizeof(double) * 2 * (size_t)sn->N);
    sn->have0 = 1;
  }
  if (w->force > sn->fmax) {
    sn->fmax = w->force;
    sn->tmax = s->t;
    memcpy(sn->qp, s->q, sizeof(double) * 2 * (size_t)sn->N);
  }
}

/* One impact of the 1459-point disk at F1_V with the snapshots; cached for both figures. */
static struct {
  int done;
  struct di_body *b;
  struct snap sn;
  struct di_impact_result res;
} g1;

static int ensure(struct repro_ctx *rc, struct di_error *err)
{
  if (g1.done) return DI_OK;
  struct di_body_params bp;
  memset(&bp, 0, sizeof bp);
  bp.model = di_model_find("lattice");
  bp.lattice = (struct di_lattice_params){ .radius = 20.0, .theta = 0.0, .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  int r = di_body_create(&bp, &g1.b, err);
  if (r) return r;
  const int N = di_body_size(g1.b);
  g1.sn.N = N;
  g1.sn.q0 = malloc(sizeof(double) * 2 * (size_t)N);
  g1.sn.qp = malloc(sizeof(double) * 2 * (size_t)N);
  if (!g1.sn.q0 || !g1.sn.qp) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find("sym4");
  o.dt = o.scheme->dt_default;
  o.v = F1_V * di_body_units(g1.b).speed;
  o.observe = observe;
  o.observe_ctx = &g1.sn;
  repro_progress(rc, 0, 1);
  if ((r = di_impact_run(g1.b, &o, &g1.res, err))) return r;
  repro_progress(rc, 1, 1);
  g1.done = 1;
  return DI_OK;
}

static void params(FILE *fp)
{
  const struct di_lattice *L = (const struct di_lattice *)g1.b;
  di_tprintf(fp, "# model A: lattice, radius 20 d0 (%d points, %d springs), theta 0, a0 100 /d0, wall all (V0 exp(-a0 y), wall at y = 0), "
                 "integrator sym4, dt %.17g sqrt(m/kappa), T 0; one impact at v %.17g c: e %.17g\n",
             L->npoints, L->nbonds, di_scheme_find("sym4")->dt_default, F1_V, g1.res.e);
  di_tprintf(fp, "# units: lengths in R (= 20 d0); the wall is y = 0\n");
}

int fig1_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  int r = ensure(rc, err);
  if (r) return r;
  const struct di_lattice *L = (const struct di_lattice *)g1.b;
  const int N = L->npoints;
  const double R = g1.b->radius;
  const double *q = g1.sn.q0;
  double ymin = INFINITY;
  for (int k = 0; k < N; k++) ymin = fmin(ymin, q[N + k]);
  struct di_outfile fo = { 0 };
  if ((r = repro_csv_open(rc, f, &fo, "kind,id,rim,x,y,dx,dy", err))) return r;
  FILE *fp = fo.fp;
  params(fp);
  di_tprintf(fp, "# start of the impact (step 0): lowest point %.17g R above the wall (the start gap); COM velocity -%.17g c\n", ymin / R, F1_V);
  di_tprintf(fp, "# kind 0 = lattice point (x, y; rim = 1 on the rim), 1 = spring from (x, y) to (x + dx, y + dy)\n");
  int ri = 0;
  for (int k = 0; k < N; k++) {
    int isrim = ri < L->nrim && L->rim[ri] == k;
    if (isrim) ri++;
    di_tprintf(fp, "0,%d,%d,%.17g,%.17g,nan,nan\n", k + 1, isrim, q[k] / R, q[N + k] / R);
  }
  for (int s = 0; s < L->nseg; s++) {
    const struct di_bond_seg *g = &L->seg[s];
    for (int k = 0; k < g->len; k++) {
      int a = g->a + k, b = g->b + k;
      di_tprintf(fp, "1,nan,nan,%.17g,%.17g,%.17g,%.17g\n", q[a] / R, q[N + a] / R, (q[b] - q[a]) / R, (q[N + b] - q[N + a]) / R);
    }
  }
  repro_gp_var(rc, "gap=%.6g; vin=%.6g", ymin / R, F1_V);
  if ((r = di_outfile_commit(&fo, err))) return r;
  FILE *Rp = rc->report;
  di_tprintf(Rp, "\n## Fig. 1 — the model (schematic)\n\n**Paper:** a schematic of the lattice disk above the wall.\n\n");
  di_tprintf(Rp, "**Ours:** drawn from model A itself: %d points, %d springs (R = 20 d0, theta = 0), at step 0 of an impact at v = %g c, "
                 "its lowest point %.3g R above the wall (the start gap of the protocol).\n", N, L->nbonds, F1_V, ymin / R);
  return DI_OK;
}

int fig10_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  int r = ensure(rc, err);
  if (r) return r;
  const struct di_lattice *L = (const struct di_lattice *)g1.b;
  const int N = L->npoints;
  const double R = g1.b->radius, a0 = L->par.a0;
  const double *q = g1.sn.qp;
  double ymin = INFINITY, mx = 0, my = 0;
  for (int k = 0; k < N; k++) {
    ymin = fmin(ymin, q[N + k]);
    mx += q[k];
    my += q[N + k];
  }
  mx /= N;
  my /= N;
  /* a point's wall force is a0 V0 exp(-a0 y); the contact region is the fewest points that
   * carry F1_CONTACT_SHARE of the total wall force: those below a height ycut */
  double *fy = malloc(sizeof(double) * (size_t)N);
  if (!fy) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  double ftot = 0;
  for (int k = 0; k < N; k++) ftot += (fy[k] = exp(-a0 * (q[N + k] - ymin)));
  qsort(fy, (size_t)N, sizeof *fy, desc);
  double acc = 0, fcut = fy[0];
  for (int k = 0; k < N && acc < F1_CONTACT_SHARE * ftot; k++) { acc += fy[k]; fcut = fy[k]; }
  free(fy);
  const double ycut = ymin - log(fcut) / a0;   /* points with y <= ycut carry that share */
  double xl = INFINITY, xr = -INFINITY;
  int nc = 0;
  for (int k = 0; k < N; k++)
    if (q[N + k] <= ycut) { xl = fmin(xl, q[k]); xr = fmax(xr, q[k]); nc++; }
  /* compression: the rest distance COM -> lowest point minus the current one (impact.h's h) */
  double r0min = INFINITY;
  for (int k = 0; k < N; k++) r0min = fmin(r0min, L->y0[k]);
  const double hcur = (-r0min) - (my - ymin);
  struct di_outfile fo = { 0 };
  if ((r = repro_csv_open(rc, f, &fo, "id,rim,contact,x,y,x_rest,y_rest,wall_force_rel", err))) return r;
  FILE *fp = fo.fp;
  params(fp);
  di_tprintf(fp, "# peak wall force %.17g M c^2/R at t %.17g R/c; COM at (%.17g, %.17g) R; lowest point %.17g R; "
                 "own compression h %.17g R; contact region (the points carrying %g of the wall force): %d points, x from %.17g to %.17g R\n",
             g1.sn.fmax / di_body_units(g1.b).force, g1.sn.tmax / di_body_units(g1.b).time, mx / R, my / R, ymin / R, hcur / R,
             F1_CONTACT_SHARE, nc, xl / R, xr / R);
  di_tprintf(fp, "# x, y: positions at the peak force (R, wall at y = 0); x_rest, y_rest: the rest lattice about the same COM; "
                 "wall_force_rel = exp(-a0 (y - ymin)), the point's wall force over the largest\n");
  int ri = 0;
  for (int k = 0; k < N; k++) {
    int isrim = ri < L->nrim && L->rim[ri] == k;
    if (isrim) ri++;
    di_tprintf(fp, "%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", k + 1, isrim, q[N + k] <= ycut, q[k] / R, q[N + k] / R,
               (mx + L->x0[k]) / R, (my + L->y0[k]) / R, exp(-a0 * (q[N + k] - ymin)));
  }
  repro_gp_var(rc, "xc=%.8g; yc=%.8g; hown=%.6g; xl=%.6g; xr=%.6g; ymin=%.6g", mx / R, my / R, hcur / R, xl / R, xr / R, ymin / R);
  if ((r = di_outfile_commit(&fo, err))) return r;
  FILE *Rp = rc->report;
  di_tprintf(Rp, "\n## Fig. 10 — the compressed disk (schematic)\n\n**Paper:** a schematic of the compressed disk and its contact region.\n\n");
  di_tprintf(Rp, "**Ours:** model A at the peak wall force of an impact at v = %g c (e = %.5f): own compression h = %.4g R, "
                 "%d points in the contact region (those carrying %g of the wall force), which spans x = %.3g .. %.3g R "
                 "(half-width %.3g R).\n", F1_V, g1.res.e, hcur / R, nc, F1_CONTACT_SHARE, xl / R, xr / R, 0.5 * (xr - xl) / R);
  return DI_OK;
}
