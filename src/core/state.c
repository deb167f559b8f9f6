/* Per-run state allocation and the force cache (diskimpact/model.h). */
#include "diskimpact/model.h"

#include <stdlib.h>
#include <string.h>

/* n zeroed doubles at a 64-byte boundary (a cache line): free() releases them. */
static double *zeroed_lines(size_t n)
{
  const size_t bytes = (n * sizeof(double) + 63) & ~(size_t)63;
  double *a = aligned_alloc(64, bytes);
  if (a) memset(a, 0, bytes);
  return a;
}

/* q, p and f each start on a cache line (the stride is a whole number of lines): the
 * element-wise loops then run aligned vectors (a 64-byte access across two lines costs two),
 * and the threads' shares of a team step can end on line boundaries, so no line is written by
 * two threads (bench/README.md, "Session 7: thr3"). */
int di_state_alloc(struct di_state *s, const struct di_body *b, struct di_error *err)
{
  size_t nw = b->model->work_size(b);
  s->t = 0.0;
  s->f_valid = 0;
  s->force_evals = 0;
  const size_t stride = (b->n + DI_PAD + 7) & ~(size_t)7;
  s->q = zeroed_lines(3 * stride);
  s->work = zeroed_lines(nw ? nw : 1);
  if (!s->q || !s->work) {
    free(s->q);
    free(s->work);
    s->q = s->work = NULL;
    return DI_FAIL(err, DI_ENOMEM, "out of memory for a state of %zu coordinates", b->n);
  }
  s->p = s->q + stride;
  s->f = s->q + 2 * stride;
  return DI_OK;
}

void di_state_free(struct di_state *s)
{
  free(s->q);
  free(s->work);
  s->q = s->p = s->f = s->work = NULL;
}

void di_state_force(const struct di_body *b, struct di_state *s)
{
  if (s->f_valid != 1) {   /* 2: only the by-products are current (RK4) */
    b->model->force(b, s->q, s->f, s->work);
    s->force_evals++;
    s->f_valid = 1;
  }
}

void di_body_free(struct di_body *b)
{
  if (b) b->model->free(b);
}

void di_state_place_at_gap(const struct di_body *b, struct di_state *s, const struct di_init *ini)
{
  s->q[0] = 0.0;
  struct di_wall w;
  b->model->wall(b, s->q, &w);
  s->q[0] = ini->y_gap - w.ymin;
  s->p[0] = -ini->v;
  s->t = 0.0;
  s->f_valid = 0;
  s->force_evals = 0;
}
