/* Model A dynamics: spring + wall forces, energy, and the model vtable.
 *
 * Springs (SPEC §2, sign of eq. "modelA" corrected, §3.4): energy
 * (kappa/2)(|r_i - r_j| - d0)^2, so a stretched spring pulls its ends
 * together.  Wall: V0 exp(-a0 y) on every point (or on rim points only),
 * V0 = m c^2 a0 d0 / 2.  Internal units d0 = m = kappa = c = 1. */
#include "diskimpact/lattice.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/rng.h"

/* Beyond a0 y > WALL_CUT the wall term, < exp(-60) V0 ~ 1e-26 V0, is dropped. */
#define WALL_CUT 60.0

static const struct di_lattice *LAT(const struct di_body *b) { return (const struct di_lattice *)b; }

static size_t lat_work_size(const struct di_body *b) { return 2 * (size_t)LAT(b)->maxseg + 2; }

/* Spring forces into fx, fy (overwritten); returns nothing.
 * Each segment: bond vectors into scratch (vectorised), then two scatter
 * loops (each vectorises: within one loop the targets are distinct). */
static void spring_forces(const struct di_lattice *L, const double *restrict q,
                          double *restrict f, double *restrict work)
{
  const int N = L->npoints;
  const double *x = q, *y = q + N;
  double *fx = f, *fy = f + N;
  double *restrict tx = work, *restrict ty = work + L->maxseg + 1;
  memset(f, 0, sizeof(double) * 2 * N);
  const double *kb = L->kbond;
  for (int s = 0; s < L->nseg; s++) {
    const int a = L->seg[s].a, b = L->seg[s].b, len = L->seg[s].len;
    const double *xa = x + a, *ya = y + a, *xb = x + b, *yb = y + b;
    if (kb) {
      for (int k = 0; k < len; k++) {
        double dx = xb[k] - xa[k], dy = yb[k] - ya[k];
        double r = sqrt(dx * dx + dy * dy);
        double c = kb[k] * (1.0 - 1.0 / r);   /* kappa (r - d0) / r */
        tx[k] = c * dx;
        ty[k] = c * dy;
      }
      kb += len;
    } else {
      for (int k = 0; k < len; k++) {
        double dx = xb[k] - xa[k], dy = yb[k] - ya[k];
        double r = sqrt(dx * dx + dy * dy);
        double c = 1.0 - 1.0 / r;
        tx[k] = c * dx;
        ty[k] = c * dy;
      }
    }
    double *fxa = fx + a, *fya = fy + a;
    for (int k = 0; k < len; k++) { fxa[k] += tx[k]; fya[k] += ty[k]; }
    double *fxb = fx + b, *fyb = fy + b;
    for (int k = 0; k < len; k++) { fxb[k] -= tx[k]; fyb[k] -= ty[k]; }
  }
}

/* Add wall forces; returns the wall energy. */
static double wall_add(const struct di_lattice *L, const double *q, double *f, double *force_tot)
{
  const int N = L->npoints;
  const double *y = q + N;
  const double a0 = L->body.a0, V0 = L->body.wall_v, ycut = WALL_CUT / a0;
  double E = 0.0, F = 0.0;
  if (L->par.wall == DI_WALL_RIM) {
    for (int r = 0; r < L->nrim; r++) {
      int k = L->rim[r];
      if (y[k] < ycut) {
        double e = V0 * exp(-a0 * y[k]);
        E += e;
        F += a0 * e;
        if (f) f[N + k] += a0 * e;
      }
    }
  } else {
    for (int k = 0; k < N; k++) {
      if (y[k] < ycut) {
        double e = V0 * exp(-a0 * y[k]);
        E += e;
        F += a0 * e;
        if (f) f[N + k] += a0 * e;
      }
    }
  }
  if (force_tot) *force_tot = F;
  return E;
}

static void lat_force(const struct di_body *b, const double *q, double *f, double *work)
{
  const struct di_lattice *L = LAT(b);
  spring_forces(L, q, f, work);
  wall_add(L, q, f, NULL);
}

static void lat_flow0(const struct di_body *b, double h, double *restrict q, double *restrict p)
{
  const size_t n = b->n;
  for (size_t i = 0; i < n; i++) q[i] += h * p[i];   /* m = 1 */
}

static void lat_deriv(const struct di_body *b, const double *q, const double *p,
                      double *dq, double *dp, double *work)
{
  memcpy(dq, p, sizeof(double) * b->n);
  lat_force(b, q, dp, work);
}

double di_lattice_spring_energy(const struct di_lattice *L, const double *q)
{
  const int N = L->npoints;
  const double *x = q, *y = q + N;
  const double *kb = L->kbond;
  double E = 0.0;
  for (int s = 0; s < L->nseg; s++) {
    const int a = L->seg[s].a, b = L->seg[s].b, len = L->seg[s].len;
    for (int k = 0; k < len; k++) {
      double dx = x[b + k] - x[a + k], dy = y[b + k] - y[a + k];
      double d = sqrt(dx * dx + dy * dy) - 1.0;
      E += 0.5 * (kb ? kb[k] : 1.0) * d * d;
    }
    if (kb) kb += len;
  }
  return E;
}

static double lat_energy(const struct di_body *b, const double *q, const double *p, double *work)
{
  (void)work;
  const struct di_lattice *L = LAT(b);
  double K = 0.0;
  for (size_t i = 0; i < b->n; i++) K += 0.5 * p[i] * p[i];
  return K + di_lattice_spring_energy(L, q) + wall_add(L, q, NULL, NULL);
}

static void lat_wall(const struct di_body *b, const double *q, struct di_wall *w)
{
  const struct di_lattice *L = LAT(b);
  w->energy = wall_add(L, q, NULL, &w->force);
  const double *y = q + L->npoints;
  double ymin = INFINITY;
  for (int r = 0; r < L->nrim; r++)
    if (y[L->rim[r]] < ymin) ymin = y[L->rim[r]];
  w->ymin = ymin;
}

static void lat_com(const struct di_body *b, const double *q, const double *p, double *y, double *vy)
{
  const struct di_lattice *L = LAT(b);
  const int N = L->npoints;
  double sy = 0.0, sv = 0.0;
  for (int k = 0; k < N; k++) { sy += q[N + k]; sv += p[N + k]; }
  *y = sy / N;
  *vy = sv / N;
}

static int lat_init_state(const struct di_body *b, const struct di_init *ini,
                          struct di_state *s, struct di_rng *rng, struct di_error *err)
{
  const struct di_lattice *L = LAT(b);
  const int N = L->npoints;
  if (ini->temperature > 0.0 && !rng)
    return DI_FAIL(err, DI_EINVAL, "a temperature > 0 needs a random stream");
  double ymin = INFINITY;
  for (int k = 0; k < N; k++) if (L->y0[k] < ymin) ymin = L->y0[k];
  for (int k = 0; k < N; k++) {
    s->q[k] = L->x0[k];
    s->q[N + k] = L->y0[k] - ymin + ini->y_gap;
    s->p[k] = 0.0;
    s->p[N + k] = -ini->v;
  }
  if (ini->temperature > 0.0) {
    /* Maxwellian, variance T/m per component (m = 1). */
    const double sd = sqrt(ini->temperature);
    double mx = 0.0, my = 0.0;
    for (int k = 0; k < N; k++) {
      double ux = sd * di_rng_normal(rng), uy = sd * di_rng_normal(rng);
      s->p[k] += ux;
      s->p[N + k] += uy;
      mx += ux;
      my += uy;
    }
    if (!ini->keep_drift) {
      mx /= N;
      my /= N;
      for (int k = 0; k < N; k++) { s->p[k] -= mx; s->p[N + k] -= my; }
    }
  }
  s->t = 0.0;
  s->f_valid = 0;
  s->force_evals = 0;
  return DI_OK;
}

static int lat_defects(const struct di_body *b, const double *q) { return di_lattice_flipped(LAT(b), q); }

static void lat_free(struct di_body *b) { di_lattice_free((struct di_lattice *)b); }

const struct di_model di_model_lattice = {
  .name = "lattice",
  .doc = "model A: triangular lattice of mass points with nearest-neighbour springs",
  .work_size = lat_work_size,
  .free = lat_free,
  .init_state = lat_init_state,
  .flow0 = lat_flow0,
  .force = lat_force,
  .deriv = lat_deriv,
  .energy = lat_energy,
  .wall = lat_wall,
  .com = lat_com,
  .defects = lat_defects,
};
