/* Wall force against deformation during one impact (Fig. 3): recording through
 * the impact observer, loop areas, turning point against eq. (hertz), and the
 * quasi-static curve of eq. (2d-quasi). Conventions: diskimpact/hysteresis.h. */
#include "diskimpact/hysteresis.h"
#include "diskimpact/units.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct rec {
  struct di_hysteresis *hy;
  double lu, tu, fu;   /* internal -> README units: length, time, force units */
  double c;
  int oom;
};

static void observe(void *ctx, const struct di_body *b, const struct di_state *s, const struct di_wall *w,
                    double ycom, double vycom, double h)
{
  struct rec *r = ctx;
  struct di_hysteresis *hy = r->hy;
  if (r->oom) return;
  if (hy->n == hy->cap) {
    size_t cap = hy->cap ? 2 * hy->cap : 4096;
    struct di_hyst_point *p = realloc(hy->p, cap * sizeof *p);
    if (!p) { r->oom = 1; return; }
    hy->p = p;
    hy->cap = cap;
  }
  /* approach holds -y0 for now; the offset is fixed once the peak is known */
  hy->p[hy->n++] = (struct di_hyst_point){ .t = s->t / r->tu, .force = w->force / r->fu, .h_own = h / r->lu,
                                           .approach = -ycom / r->lu, .ymin = w->ymin / r->lu, .vy = vycom / r->c };
}

double di_hysteresis_area(const struct di_hysteresis *hy, int which)
{
  /* ∮ F dx = sum over steps of (F_k + F_{k+1})/2 (x_{k+1} - x_k): compression branch (dx > 0)
   * minus restitution branch, since F ~ 0 at both ends. */
  double a = 0.0;
  for (size_t k = 0; k + 1 < hy->n; k++) {
    const struct di_hyst_point *p = &hy->p[k], *q = &hy->p[k + 1];
    double dx = which == 0 ? q->h_own - p->h_own : which == 1 ? q->approach - p->approach : q->ymin - p->ymin;
    a += 0.5 * (p->force + q->force) * dx;
  }
  return a;
}

static double hertz_or_max(const struct di_hertz *hz, double h)
{
  double F;
  struct di_error e2;
  di_hertz_force(hz, h, &F, &e2);  /* h > h_max: F_max (flagged by the caller through h_max) */
  return F;
}

int di_hysteresis_run(const struct di_body *b, const struct di_impact_opts *o, const struct di_hertz *hz,
                      struct di_hysteresis *hy, struct di_error *err)
{
  memset(hy, 0, sizeof *hy);
  const struct di_units u = di_body_units(b);   /* the one conversion to README units */
  struct rec r = { .hy = hy, .lu = u.length, .tu = u.time, .fu = u.force, .c = u.speed };
  struct di_impact_opts oo = *o;
  oo.observe = observe;
  oo.observe_ctx = &r;
  oo.observe_stride = 1;
  int rc = di_impact_run(b, &oo, &hy->res, err);
  if (rc == DI_OK && r.oom) rc = DI_FAIL(err, DI_ENOMEM, "out of memory recording the hysteresis trace");
  if (rc) {
    di_hysteresis_free(hy);
    return rc;
  }
  if (hy->n < 3) {
    di_hysteresis_free(hy);
    return DI_FAIL(err, DI_ENUMERIC, "hysteresis: only %zu steps recorded", hy->n);
  }
  hy->v = hy->res.v_in / u.speed;
  hy->e = hy->res.e;
  hy->loss = 0.5 * (1.0 - hy->e * hy->e) * hy->v * hy->v;  /* M = 1 */

  size_t kmax = 0, kpk = 0;
  for (size_t k = 0; k < hy->n; k++) {
    if (hy->p[k].h_own > hy->p[kmax].h_own) kmax = k;
    if (hy->p[k].force > hy->p[kpk].force) kpk = k;
  }
  hy->peak_force = hy->p[kpk].force;
  /* offset of the approach: d = 0 at the first step with F above contact_frac x peak */
  double thr = o->contact_frac * hy->peak_force, off = hy->p[0].approach;
  for (size_t k = 0; k < hy->n; k++)
    if (hy->p[k].force > thr) { off = hy->p[k].approach; break; }
  for (size_t k = 0; k < hy->n; k++) hy->p[k].approach -= off;

  hy->area_own = di_hysteresis_area(hy, 0);
  hy->area_approach = di_hysteresis_area(hy, 1);
  hy->area_give = di_hysteresis_area(hy, 2);
  hy->h_max = hy->p[kmax].h_own;
  hy->t_turn = hy->p[kmax].t;
  hy->force_turn = hy->p[kmax].force;
  hy->hertz_turn = hertz_or_max(hz, hy->h_max);
  hy->turn_dev = hy->force_turn / hy->hertz_turn - 1.0;
  /* COM turning point: vy crosses from - to + (linear interpolation between steps) */
  hy->force_vturn = hy->h_vturn = hy->hertz_vturn = NAN;
  for (size_t k = 0; k + 1 < hy->n; k++) {
    const struct di_hyst_point *p = &hy->p[k], *q = &hy->p[k + 1];
    if (p->vy < 0.0 && q->vy >= 0.0) {
      double s = -p->vy / (q->vy - p->vy);
      hy->force_vturn = p->force + s * (q->force - p->force);
      hy->h_vturn = p->h_own + s * (q->h_own - p->h_own);
      hy->hertz_vturn = hertz_or_max(hz, hy->h_vturn);
      break;
    }
  }
  return DI_OK;
}

void di_hysteresis_free(struct di_hysteresis *hy)
{
  free(hy->p);
  hy->p = NULL;
  hy->n = hy->cap = 0;
}
