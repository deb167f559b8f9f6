/* Sweeps across MPI ranks (built with -DDI_ENABLE_MPI=ON; otherwise these are
 * single-process stubs). Rank 0 hands out task indices on request (dynamic
 * load balancing: a low-speed impact costs many high-speed ones), computes
 * with its own threads too, stores every result and writes all output in task
 * order; other ranks compute with OpenMP threads. The table is therefore the
 * same bytes for any rank and thread layout. */
#ifndef DI_APP_SWEEP_MPI_H
#define DI_APP_SWEEP_MPI_H

#include "diskimpact/sweep.h"

struct sweep_mpi {
  int rank, size;     /* 0, 1 without MPI or outside mpirun */
  int initialized;    /* MPI_Init_thread was called */
};

/* Initialise MPI when the process was started by mpirun (else rank 0 of 1). */
int sweep_mpi_init(struct sweep_mpi *m, struct di_error *err);
void sweep_mpi_finalize(struct sweep_mpi *m);
/* Run the tasks with rows[k].done == 0 across all ranks (size > 1). On rank 0
 * rows and progress() are updated as results arrive; stop() (rank 0) ends the
 * hand-out: tasks in flight finish, DI_EINTR is returned. */
int sweep_mpi_run(const struct sweep_mpi *m, const struct di_sweep_spec *s, struct di_body *const *bodies,
                  struct di_sweep_row *rows, void (*progress)(void *ctx, int k, const struct di_sweep_row *row),
                  void *ctx, int (*stop)(void *ctx), struct di_error *err);

#endif
