/* diskimpact/tasks.h — a list of independent impacts, each on its own body:
 * the sweep engine's task queue (sweep.h, di_task_queue) for grids whose
 * cells are different bodies (a0 x N of model B, radii of model A).
 * Task k builds body[k], runs impact[k] at speed v[k] (in c, README units:
 * multiplied by the body's di_units.speed, units.h) and frees the body; its
 * result goes to rows[k] (iv = k, itheta = sample = 0) and its size (points
 * or modes) to sizes[k], its README units to units[k] (either may be NULL:
 * the body is gone when the call returns).  Results do not depend on the thread count. */
#ifndef DISKIMPACT_TASKS_H
#define DISKIMPACT_TASKS_H

#include "diskimpact/sweep.h"
#include "diskimpact/units.h"

struct di_task_list {
  int n;                                /* tasks */
  const struct di_body_params *body;    /* n parameter sets */
  const struct di_impact_opts *impact;  /* n option sets (their v is ignored) */
  const double *v;                      /* n impact speeds, in c */
  const int *order;                     /* NULL, or the n task indices in the order to start them (costliest first) */
  int threads;                          /* OpenMP threads; 0 = default */
};

/* Run every task. progress(ctx, k, row) after each (serialised; NULL = none).
 * Failures are per row (status, msg); the call itself fails only for memory. */
int di_task_list_run(const struct di_task_list *t, struct di_sweep_row *rows, int *sizes, struct di_units *units,
                     void (*progress)(void *ctx, int k, const struct di_sweep_row *row), void *ctx, struct di_error *err);

#endif
