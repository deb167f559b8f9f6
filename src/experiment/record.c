/* In-memory trace and final state of one impact (diskimpact/record.h). */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/units.h"
#include "diskimpact/record.h"

#define NCOL 7

static int grow(struct di_record *r)
{
  size_t cap = r->cap ? 2 * r->cap : 1024;
  double **col[NCOL] = { &r->t, &r->y_com, &r->vy_com, &r->wall_force, &r->wall_energy, &r->h, &r->ymin };
  for (int i = 0; i < NCOL; i++) {
    double *p = realloc(*col[i], cap * sizeof(double));
    if (!p) return -1;
    *col[i] = p;
  }
  r->cap = cap;
  return 0;
}

static void observe(void *ctx, const struct di_body *b, const struct di_state *s,
                    const struct di_wall *w, double ycom, double vycom, double h)
{
  struct di_record *r = ctx;
  long k = r->step++;
  if (r->stride <= 0 || k % r->stride != 0 || r->status) return;
  if (r->n == r->cap && grow(r)) {
    r->status = DI_ENOMEM;
    return;
  }
  size_t i = r->n++;
  /* the same conversions as `impact --trace` (app/cmd_impact.c) */
  r->t[i] = s->t / r->tu;
  r->y_com[i] = ycom / r->lu;
  r->vy_com[i] = vycom / r->vu;
  r->wall_force[i] = w->force / r->fu;
  r->wall_energy[i] = w->energy / r->eu;
  r->h[i] = h / r->lu;
  r->ymin[i] = w->ymin / r->lu;
}

static void finish(void *ctx, const struct di_body *b, const struct di_state *s)
{
  struct di_record *r = ctx;
  memcpy(r->q_final, s->q, r->nq * sizeof(double));
  memcpy(r->p_final, s->p, r->nq * sizeof(double));
  r->have_final = 1;
}

int di_record_create(const struct di_body *b, int stride, struct di_record **out, struct di_error *err)
{
  *out = NULL;
  if (stride < 0) return DI_FAIL(err, DI_EINVAL, "record stride must be >= 0 (0 = final state only), got %d", stride);
  struct di_record *r = calloc(1, sizeof *r);
  if (!r) return DI_FAIL(err, DI_ENOMEM, "out of memory for a record");
  r->stride = stride;
  r->nq = b->n;
  r->q_final = calloc(b->n ? b->n : 1, sizeof(double));
  r->p_final = calloc(b->n ? b->n : 1, sizeof(double));
  if (!r->q_final || !r->p_final) {
    di_record_free(r);
    return DI_FAIL(err, DI_ENOMEM, "out of memory for a record of %zu coordinates", b->n);
  }
  const struct di_units u = di_body_units(b);   /* README units (units.h) */
  r->tu = u.time;
  r->lu = u.length;
  r->vu = u.speed;
  r->eu = u.energy;
  r->fu = u.force;
  *out = r;
  return DI_OK;
}

void di_record_attach(struct di_record *rec, struct di_impact_opts *o)
{
  if (rec->stride > 0) {   /* no per-step hook when only the final state is wanted */
    o->observe = observe;
    o->observe_ctx = rec;
    o->observe_stride = 1;
  }
  o->finish = finish;
  o->finish_ctx = rec;
}

void di_record_free(struct di_record *r)
{
  if (!r) return;
  free(r->t); free(r->y_com); free(r->vy_com); free(r->wall_force);
  free(r->wall_energy); free(r->h); free(r->ymin);
  free(r->q_final); free(r->p_final);
  free(r);
}
