/* diskimpact/sweep.h — a sweep: velocities x orientations x samples, as a
 * flat list of independent tasks.  Task k's random stream is (seed, k) and
 * every task writes only its own row, so the table is bitwise identical for
 * any thread count (and, through di_sweep_run_tasks, any rank layout). */
#ifndef DISKIMPACT_SWEEP_H
#define DISKIMPACT_SWEEP_H

#include "diskimpact/body.h"
#include "diskimpact/impact.h"

struct di_sweep_spec {
  struct di_body_params body;   /* model and its parameters (lattice theta overridden) */
  struct di_impact_opts impact; /* integrator, dt, temperature, seed (v and task overridden) */
  const double *v;              /* impact speeds, internal units */
  int nv;
  const double *theta;          /* orientations, radians (model A); model B uses one */
  int ntheta;
  int samples;                  /* samples per (v, theta) (>= 1) */
  int threads;                  /* OpenMP threads; 0 = default */
};

struct di_sweep_row {
  int iv, itheta, sample;       /* indices into spec */
  int status;                   /* DI_OK or the failure code of this task */
  int done;                     /* 1 once computed (or read from a journal) */
  struct di_impact_result res;
  char msg[512];                /* failure message (status != 0) */
};

static inline int di_sweep_ntasks(const struct di_sweep_spec *s) { return s->nv * s->ntheta * s->samples; }
/* Task index k -> (iv, itheta, sample): velocity slowest, sample fastest. */
void di_sweep_task(const struct di_sweep_spec *s, int k, int *iv, int *itheta, int *sample);

/* Create one body per orientation (bodies[ntheta]). */
int di_sweep_bodies(const struct di_sweep_spec *s, struct di_body ***bodies, struct di_error *err);
void di_sweep_bodies_free(const struct di_sweep_spec *s, struct di_body **bodies);

/* Run every task k with rows[k].done == 0 (OpenMP, dynamic schedule).
 * progress(ctx, k, ndone) is called (serialised) after each task. Task
 * failures are recorded per row; returns DI_EINTR if cancel() stopped it. */
int di_sweep_run(const struct di_sweep_spec *s, struct di_body *const *bodies,
                 struct di_sweep_row *rows,
                 void (*progress)(void *ctx, int k, const struct di_sweep_row *row), void *ctx,
                 int (*cancel)(void *ctx), struct di_error *err);

#endif
