/* The exponential wall (docs/models.md §2-3): phi(y) = v0 exp(-a0 y) on the
 * plane y = 0, frictionless (the force is along +y only).
 *
 * The loops are the ones that lived in each model's force (lattice force.c
 * wall_add, modal.c wall_eval / mod_wall), moved here unchanged: the same
 * operations in the same order, so every result is bitwise what the fused
 * versions gave (tests/test_contact_wall.c keeps a copy of the old formulas).
 * Discrete points: e = v0 exp(-a0 y), E += e, F = fma(a0, e, F), f += fma(a0, e, f).
 * Quadrature: g_i = w_i exp(-a0 y_i), S += g_i; energy v0 S, force a0 v0 S, k = a0 v0. */
#include "diskimpact/contact.h"
#include "diskimpact/model.h"

#include <math.h>
#include <string.h>

/* a * b + c as GCC contracts it (-ffp-contract=fast, the gnu11 default) when the
 * target has FMA: written out so the result does not depend on what else the
 * loop computes (the wall force total is live in one caller and dead in another). */
#ifdef __FMA__
#define FMA(a, b, c) fma(a, b, c)
#else
#define FMA(a, b, c) ((a) * (b) + (c))
#endif
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8l __attribute__((vector_size(64)));

/* One point's term: energy and force into the running sums, force on the point into *fy. */
#define WALL_TERM(yk, fyk)                      \
  do {                                          \
    double e_ = v0 * exp(-a0 * (yk));           \
    E += e_;                                    \
    F = FMA(a0, e_, F);                         \
    if (fy) (fyk) = FMA(a0, e_, (fyk));         \
  } while (0)

/* Every point of y[0..N): blocks of 8 points whose lowest is out of reach are
 * skipped with one vectorised minimum; the few blocks near the wall are done
 * point by point.  With want_ysum, lane u of acc sums y[k] for k = u mod 8 in
 * the order of force.c's lane_sum (one horizontal test per 64 points). */
/* Compiled for AVX-512 and AVX2 as well, picked at run time: in the generic x86-64
 * build GCC lowers the 8-lane block scan to SSE2 with stack spills (34-40% of a
 * model-A step by perf, bench/README.md).  fp-contract=off and FMA(a, b, c) fixed
 * by the preprocessor: the same operations in the same order in every clone, so
 * the same bits (golden outputs). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
static void points_all(double a0, double v0, double ycut, const double *y, int N, double *fy,
                       struct di_contact_sum *a)
{
  double E = a->e, F = a->f, ysum = 0.0;
  const int obs = a->want_ysum;
  v8d acc = { 0 };
  const v8d vcut = { ycut, ycut, ycut, ycut, ycut, ycut, ycut, ycut };
  const int nfull = N & ~7;
  int k0 = 0;
  while (k0 < nfull) {
    const int k1 = k0 + 64 < nfull ? k0 + 64 : nfull;
    v8l near = { 0 };
    for (int k = k0; k < k1; k += 8) {
      v8d yv;
      memcpy(&yv, y + k, sizeof yv);
      acc += yv;
      near |= yv < vcut;
    }
    if (near[0] | near[1] | near[2] | near[3] | near[4] | near[5] | near[6] | near[7])
      for (int k = k0; k < k1; k++)
        if (y[k] < ycut) WALL_TERM(y[k], fy[k]);
    k0 = k1;
  }
  for (int k = k0; k < N; k++) {
    if (obs) ysum += y[k];
    if (y[k] < ycut) WALL_TERM(y[k], fy[k]);
  }
  for (int u = 0; u < 8; u++) ysum += acc[u];
  a->e = E;
  a->f = F;
  if (obs) a->ysum = ysum;
}

static void wall_points(const struct di_contact *c, const struct di_surface *s, double *fx, double *fy,
                        struct di_contact_sum *a)
{
  (void)fx;   /* frictionless: no tangential force */
  const double a0 = c->a0, v0 = c->v0, ycut = c->cut / a0;
  const double *y = s->y;
  if (!s->idx) {
    points_all(a0, v0, ycut, y, s->n, fy, a);
    return;
  }
  double E = a->e, F = a->f;
  for (int r = 0; r < s->n; r++) {
    const int k = s->idx[r];
    if (y[k] < ycut) WALL_TERM(y[k], fy[k]);
  }
  a->e = E;
  a->f = F;
}

static void wall_nodes(const struct di_contact *c, const struct di_surface *s, double *g, struct di_contact_sum *a)
{
  const double a0 = c->a0;
  const double *restrict w = s->w, *restrict y = s->y;
  double S = a->e;
  if (g) {
    for (int i = 0; i < s->n; i++) {
      g[i] = w[i] * exp(-a0 * y[i]);
      S += g[i];
    }
  } else {
    for (int i = 0; i < s->n; i++) S += w[i] * exp(-a0 * y[i]);
  }
  a->e = S;
}

static void wall_nodes_total(const struct di_contact *c, const struct di_contact_sum *a, struct di_contact_total *t,
                             double *k)
{
  const double a0 = c->a0, V1 = c->v0, S = a->e;
  t->energy = V1 * S;
  t->force = a0 * V1 * S;
  t->fx = 0.0;
  if (k) *k = a0 * V1;
}

static double wall_reach(const struct di_contact *c, double rel) { return rel / c->a0; }

static double wall_lift(const struct di_contact *c, double energy, double target) { return log(energy / target) / c->a0; }

const struct di_contact_law di_contact_law_wall_exp = {
  .name = "wall-exp",
  .doc = "rigid frictionless wall y = 0, phi(y) = v0 exp(-a0 y) on every surface node",
  .points = wall_points,
  .nodes = wall_nodes,
  .nodes_total = wall_nodes_total,
  .reach = wall_reach,
  .lift = wall_lift,
  .pair = NULL,
};

struct di_contact di_contact_wall_exp(double a0, double v0)
{
  return (struct di_contact){ .law = &di_contact_law_wall_exp, .a0 = a0, .v0 = v0, .cut = 60.0 };
}

const struct di_contact *di_body_contact(const struct di_body *b, struct di_contact *own)
{
  if (b->wall) return b->wall;
  *own = di_contact_wall_exp(b->a0, b->wall_v);
  return own;
}

void di_body_set_wall(struct di_body *b, const struct di_contact *c) { b->wall = c; }
