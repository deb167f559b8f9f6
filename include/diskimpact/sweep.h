/* diskimpact/sweep.h — a sweep: velocities x orientations x samples, as a
 * flat list of independent tasks.  Task k's random stream is (seed, k) and
 * every task writes only its own row, so the table is bitwise identical for
 * any thread count (and, through di_sweep_run_tasks, any rank layout).  *
 * Units: the model's internal units (model.h) throughout, like every
 * experiment API; README units through di_body_units (units.h). */
#ifndef DISKIMPACT_SWEEP_H
#define DISKIMPACT_SWEEP_H

#include "diskimpact/body.h"
#include <stdint.h>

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

/* Run task k into *row (fills iv, itheta, sample, status, res, msg; done = 1).
 * s->impact.cancel (if set) is polled in the step loop: a task it interrupts
 * gets status DI_EINTR and done = 0 (it was not computed and is never
 * recorded). */
void di_sweep_task_run(const struct di_sweep_spec *s, struct di_body *const *bodies, int k,
                       struct di_sweep_row *row);

/* Where a worker thread gets its tasks and sends its results.  next() returns
 * the next task index or -1 when there is none left (or the run is being
 * stopped); it must be thread-safe.  done() receives each finished task and is
 * called inside a critical section (one thread at a time).  The local source
 * below walks a todo list; the MPI sweep (app/sweep_mpi.c) supplies one that
 * asks rank 0. */
struct di_sweep_source {
  int (*next)(void *ctx);
  void (*done)(void *ctx, int k, struct di_sweep_row *row);
  void *ctx;
};
/* A todo list of task indices handed out by an atomic counter, shared by the
 * local and the MPI sweeps. next() returns -1 once the list is exhausted or
 * stop(ctx) became nonzero (then stopped is set). Thread-safe. */
struct di_task_queue {
  const int *todo;
  int ntodo, pos;
  int stopped;
  int (*stop)(void *ctx);
  void *ctx;
};
int di_task_queue_next(struct di_task_queue *q);

/* Run tasks from src on `threads` OpenMP threads (0 = default) until next() says -1. */
void di_sweep_run_source(const struct di_sweep_spec *s, struct di_body *const *bodies,
                         const struct di_sweep_source *src, int threads);

/* Run every task k with rows[k].done == 0 (OpenMP, dynamic). progress(ctx, k,
 * row) is called, serialised, after each task. Task failures are recorded per
 * row. If stop() becomes nonzero no new task is started (tasks in flight finish
 * unless s->impact.cancel interrupts them) and DI_EINTR is returned (rows not
 * run keep done == 0). */
int di_sweep_run(const struct di_sweep_spec *s, struct di_body *const *bodies,
                 struct di_sweep_row *rows,
                 void (*progress)(void *ctx, int k, const struct di_sweep_row *row), void *ctx,
                 int (*stop)(void *ctx), struct di_error *err);

/* 64-bit fingerprint of everything that determines the results (model and
 * impact parameters, speeds, orientations, samples, seed, program version);
 * not the thread count or file names. */
uint64_t di_sweep_fingerprint(const struct di_sweep_spec *s);

/* Journal: one record per finished task, appended, flushed and fsync'd, so a
 * killed sweep loses only the tasks in flight. Records are keyed by task
 * index and checksummed together with the sweep's fingerprint. */
struct di_journal;
/* What di_journal_open found in an existing journal. */
struct di_journal_report {
  int resumed;          /* valid records read: their tasks are done */
  int corrupt;          /* complete lines dropped (checksum, format, index, status) */
  int torn;             /* last line without end of line (a kill during a write), dropped */
  int duplicate;        /* second records of one task, dropped */
  int first_bad_line;   /* line number of the first dropped line (1 = header), 0 if none */
  char why[96];         /* why that line was dropped */
};
/* Open (create, or read and resume) the journal at path: rows of tasks already
 * recorded get done = 1; a journal of another sweep is refused (DI_EINVAL);
 * dropped lines are reported in *rep and the journal is rewritten without
 * them (atomically) before appending. */
int di_journal_open(const char *path, const struct di_sweep_spec *s, struct di_sweep_row *rows,
                    struct di_journal **j, struct di_journal_report *rep, struct di_error *err);
int di_journal_append(struct di_journal *j, int k, const struct di_sweep_row *row, struct di_error *err);
/* Close (NULL: no-op); DI_EIO if the close failed. */
int di_journal_close(struct di_journal *j, struct di_error *err);

#endif
