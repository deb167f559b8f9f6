/* The impact loop's by-products and its bounded force history against the
 * routes they replace:
 *  - the wall observables and the COM height the loop takes from the force
 *    pass equal (bitwise) a fresh m->wall() and m->com() at every step;
 *  - the contact time from the bounded history (diskimpact/contact_time.h) equals
 *    the full-history definition (every (t, F) sample, recorded by the
 *    observer): bitwise while nothing is thinned (every real run: the lists
 *    need a few per cent of the steps), for verlet, sym4 and RK4, both wall
 *    modes; with the lists forced to thin (capacity 128) within 1e-2 R/c;
 *  - on synthetic histories (noisy, several humps, plateaus, ties) the
 *    tracker picks the same crossing samples as the full scan. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/contact_time.h"
#include "diskimpact/impact.h"
#include "diskimpact/lattice.h"
#include "diskimpact/rng.h"
#include "test_util.h"

/* The full-history definition (impact.h), written out independently. */
static double span_full(const double *t, const double *f, size_t n, double frac)
{
  double peak = 0.0;
  for (size_t i = 1; i < n; i++) if (f[i] > peak) peak = f[i];
  const double thr = frac * peak;
  size_t i0 = n, i1 = n;
  for (size_t i = 0; i < n; i++) if (f[i] >= thr) { i0 = i; break; }
  if (i0 == n) return 0.0;
  for (size_t i = n; i-- > 0;) if (f[i] >= thr) { i1 = i; break; }
  double ta = t[i0], tb = t[i1];
  if (i0 > 0) ta = t[i0 - 1] + (thr - f[i0 - 1]) / (f[i0] - f[i0 - 1]) * (t[i0] - t[i0 - 1]);
  if (i1 + 1 < n) tb = t[i1] + (f[i1] - thr) / (f[i1] - f[i1 + 1]) * (t[i1 + 1] - t[i1]);
  return tb - ta;
}

struct rec {
  double *t, *f;
  size_t n, cap;
  long mismatches;   /* steps where the loop's w / ycom differ from m->wall / m->com */
};

static void observer(void *ctx, const struct di_body *b, const struct di_state *s, const struct di_wall *w,
                     double ycom, double vycom, double h)
{
  struct rec *r = ctx;
  if (r->n == r->cap) {
    r->cap = r->cap ? 2 * r->cap : 65536;
    r->t = realloc(r->t, r->cap * sizeof(double));
    r->f = realloc(r->f, r->cap * sizeof(double));
    if (!r->t || !r->f) exit(1);
  }
  r->t[r->n] = s->t;
  r->f[r->n] = w->force;
  r->n++;
  struct di_wall w2;
  double y2, vy2;
  b->model->wall(b, s->q, &w2);
  b->model->com(b, s->q, s->p, &y2, &vy2);
  if (memcmp(&w2.force, &w->force, sizeof(double)) || memcmp(&w2.energy, &w->energy, sizeof(double)) ||
      memcmp(&w2.ymin, &w->ymin, sizeof(double)) || memcmp(&y2, &ycom, sizeof(double)) ||
      memcmp(&vy2, &vycom, sizeof(double)))
    r->mismatches++;
}

static void one_impact(struct di_lattice *L, const char *integ, double v)
{
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find(integ);
  o.dt = o.scheme->dt_default;
  o.v = v;
  struct rec r = { 0 };
  o.observe = observer;
  o.observe_ctx = &r;
  struct di_impact_result res;
  struct di_error err;
  char what[256];
  if (di_impact_run(&L->body, &o, &res, &err)) {
    printf("FAIL: impact %s v = %g: %s\n", integ, v, err.msg);
    test_true(0, "impact ran");
    return;
  }
  snprintf(what, sizeof what, "%s v = %g: wall observables and COM height from the force pass = m->wall, m->com at all %zu steps",
           integ, v, r.n);
  test_true(r.mismatches == 0 && r.n == res.steps + 1, what);
  const double full = span_full(r.t, r.f, r.n, o.contact_frac);
  /* the tracker of the run itself (default capacity) */
  struct di_ctime c;
  di_ctime_init(&c, o.contact_frac, 0);
  for (size_t i = 0; i < r.n; i++) di_ctime_push(&c, r.t[i], r.f[i]);
  snprintf(what, sizeof what, "%s v = %g: contact time of the run = full history (%zu thinned entries, %zu samples, lists up to %zu/%zu)",
           integ, v, c.thinned, r.n, c.up_max, c.dn_max);
  if (c.thinned == 0) test_true(memcmp(&full, &res.contact_time, sizeof full) == 0, what);
  else test_abs(res.contact_time / L->body.radius, full / L->body.radius, 1e-6, what);
  di_ctime_free(&c);
  /* forced thinning: 128 entries per list */
  di_ctime_init(&c, o.contact_frac, 128);
  for (size_t i = 0; i < r.n; i++) di_ctime_push(&c, r.t[i], r.f[i]);
  /* the safety net beyond the capacity (real runs need ~1/30 of the steps, far below the
   * default 65536): crossings in a thinned gap are interpolated across it, so the
   * error is a fraction of the gap, not of a step; 1e-2 R/c still catches a wrong crossing */
  snprintf(what, sizeof what, "%s v = %g: contact time with 128-entry lists (%zu thinned) within 1e-2 R/c of the full history",
           integ, v, c.thinned);
  test_true(c.thinned > 0, "the 128-entry lists did thin");
  test_abs(di_ctime_span(&c) / L->body.radius, full / L->body.radius, 1e-2, what);
  di_ctime_free(&c);
  free(r.t);
  free(r.f);
}

int main(void)
{
  struct di_lattice_params p = { .radius = 10, .theta = 0.05, .a0 = 100, .wall = DI_WALL_ALL };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) return 1;
  one_impact(L, "verlet", 0.1);
  one_impact(L, "sym4", 0.05);
  one_impact(L, "rk4", 0.2);
  di_lattice_free(L);
  p.wall = DI_WALL_RIM;
  if (di_lattice_create(&p, &L, &err)) return 1;
  one_impact(L, "sym4", 0.1);
  di_lattice_free(L);

  /* Synthetic histories: the exact (unthinned) tracker must reproduce the full scan bitwise. */
  struct di_rng rng;
  di_rng_init(&rng, 5, 0);
  enum { NS = 4000 };
  static double t[NS], f[NS];
  int bad = 0;
  for (int trial = 0; trial < 200; trial++) {
    const int kind = trial % 4;
    for (int i = 0; i < NS; i++) {
      double x = (double)i / NS;
      t[i] = 0.01 * i;
      switch (kind) {
      case 0: f[i] = exp(-40.0 * (x - 0.5) * (x - 0.5)) + 0.02 * di_rng_uniform(&rng); break;   /* noisy hump */
      case 1: f[i] = sin(9.0 * x) * sin(9.0 * x) * x + 0.3 * di_rng_uniform(&rng) * (x > 0.8); break; /* humps, noisy end */
      case 2: f[i] = floor(8.0 * di_rng_uniform(&rng)); break;                                   /* ties and plateaus */
      default: f[i] = i < NS / 3 ? 0.0 : exp(-fabs(x - 0.6) * 30.0); break;                       /* zeros, kink */
      }
    }
    const int n = 2 + (int)(di_rng_uniform(&rng) * (NS - 2));
    struct di_ctime c;
    di_ctime_init(&c, kind == 2 ? 0.5 : 0.01, NS);
    for (int i = 0; i < n; i++) di_ctime_push(&c, t[i], f[i]);
    double a = di_ctime_span(&c), b = span_full(t, f, (size_t)n, c.frac);
    if (memcmp(&a, &b, sizeof a) != 0 || c.thinned) {
      bad++;
      printf("  trial %d (kind %d, n %d): tracker %.17g, full %.17g\n", trial, kind, n, a, b);
    }
    di_ctime_free(&c);
  }
  test_true(bad == 0, "200 synthetic histories: the unthinned tracker gives the full-history contact time bitwise");
  return test_summary();
}
