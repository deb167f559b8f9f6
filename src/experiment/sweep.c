/* Velocity x orientation x sample sweeps (diskimpact/sweep.h). */
#include "diskimpact/sweep.h"

#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void di_sweep_task(const struct di_sweep_spec *s, int k, int *iv, int *itheta, int *sample)
{
  *sample = k % s->samples;
  k /= s->samples;
  *itheta = k % s->ntheta;
  *iv = k / s->ntheta;
}

int di_sweep_bodies(const struct di_sweep_spec *s, struct di_body ***out, struct di_error *err)
{
  struct di_body **b = calloc((size_t)s->ntheta, sizeof *b);
  if (!b) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  for (int i = 0; i < s->ntheta; i++) {
    struct di_body_params p = s->body;
    p.lattice.theta = s->theta[i];
    int rc = di_body_create(&p, &b[i], err);
    if (rc) {
      di_sweep_bodies_free(s, b);
      return rc;
    }
  }
  *out = b;
  return DI_OK;
}

void di_sweep_bodies_free(const struct di_sweep_spec *s, struct di_body **b)
{
  if (!b) return;
  for (int i = 0; i < s->ntheta; i++) di_body_free(b[i]);
  free(b);
}

int di_sweep_run(const struct di_sweep_spec *s, struct di_body *const *bodies,
                 struct di_sweep_row *rows,
                 void (*progress)(void *ctx, int k, const struct di_sweep_row *row), void *ctx,
                 int (*cancel)(void *ctx), struct di_error *err)
{
  const int nt = di_sweep_ntasks(s);
  int *todo = malloc(sizeof(int) * (size_t)(nt ? nt : 1));
  if (!todo) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  int ntodo = 0;
  /* Slow (low v) tasks first: better load balance with a dynamic schedule. */
  for (int k = 0; k < nt; k++)
    if (!rows[k].done) todo[ntodo++] = k;
  int stop = 0;
  if (s->threads > 0) omp_set_num_threads(s->threads);
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < ntodo; i++) {
    int k = todo[i];
    int skip;
#pragma omp atomic read
    skip = stop;
    if (skip) continue;
    struct di_sweep_row *r = &rows[k];
    di_sweep_task(s, k, &r->iv, &r->itheta, &r->sample);
    struct di_impact_opts o = s->impact;
    o.v = s->v[r->iv];
    o.task = (uint64_t)k;
    o.cancel = cancel;
    o.cancel_ctx = ctx;
    struct di_error e = { 0 };
    r->status = di_impact_run(bodies[r->itheta], &o, &r->res, &e);
    if (r->status == DI_EINTR) {
#pragma omp atomic write
      stop = 1;
      continue;
    }
    r->msg[0] = '\0';
    if (r->status) snprintf(r->msg, sizeof r->msg, "%s", e.msg);
    r->done = 1;
    if (progress) {
#pragma omp critical(di_sweep_progress)
      progress(ctx, k, r);
    }
  }
  free(todo);
  if (stop) return DI_FAIL(err, DI_EINTR, "sweep interrupted");
  return DI_OK;
}
