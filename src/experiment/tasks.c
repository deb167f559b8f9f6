/* Task lists of independent impacts on their own bodies (diskimpact/tasks.h). */
#include "diskimpact/tasks.h"

#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/units.h"

static void task_run(const struct di_task_list *t, int k, struct di_sweep_row *r, int *size, struct di_units *u)
{
  memset(r, 0, sizeof *r);
  r->iv = k;
  struct di_error e = { 0 };
  struct di_body *b = NULL;
  r->status = di_body_create(&t->body[k], &b, &e);
  if (!r->status) {
    *size = di_body_size(b);
    *u = di_body_units(b);
    struct di_impact_opts o = t->impact[k];
    o.v = t->v[k] * u->speed;
    r->status = di_impact_run(b, &o, &r->res, &e);
    di_body_free(b);
  }
  if (r->status) snprintf(r->msg, sizeof r->msg, "%s", e.msg);
  r->done = 1;
}

int di_task_list_run(const struct di_task_list *t, struct di_sweep_row *rows, int *sizes, struct di_units *units,
                     void (*progress)(void *ctx, int k, const struct di_sweep_row *row), void *ctx, struct di_error *err)
{
  int *todo = malloc(sizeof(int) * (size_t)(t->n > 0 ? t->n : 1));
  if (!todo) return DI_FAIL(err, DI_ENOMEM, "out of memory for %d tasks", t->n);
  for (int k = 0; k < t->n; k++) todo[k] = t->order ? t->order[k] : k;
  struct di_task_queue q = { .todo = todo, .ntodo = t->n };
  if (t->threads > 0) omp_set_num_threads(t->threads);
#pragma omp parallel
  {
    for (;;) {
      int k = di_task_queue_next(&q);
      if (k < 0) break;
      int size = 0;
      struct di_units u = { 0 };
      task_run(t, k, &rows[k], &size, &u);
      if (sizes) sizes[k] = size;
      if (units) units[k] = u;
      if (progress) {
#pragma omp critical(di_task_list_done)
        progress(ctx, k, &rows[k]);
      }
    }
  }
  free(todo);
  return DI_OK;
}
