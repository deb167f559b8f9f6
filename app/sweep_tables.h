/* Output tables of diskimpact sweep (app/sweep_tables.c). */
#ifndef DI_APP_SWEEP_TABLES_H
#define DI_APP_SWEEP_TABLES_H

#include "cli.h"
#include "diskimpact/sweep.h"

struct sweep_tables {
  const struct di_sweep_spec *s;
  const struct di_sweep_row *rows;
  const double *v, *theta;        /* internal units / radians */
  const struct di_body *b0;
  struct cli *c;
  int done, total;                /* tasks complete / all */
};

/* Output name with the .csv suffix replaced by `suffix` (malloc'd; NULL: out of memory). */
char *sweep_derived_path(const char *out, const char *suffix);
/* Task table (out), summary (sumpath), histogram (hist) and the stdout summary
 * (text, or JSON with json = 1); *nfail = failed tasks. Files all or none. */
int sweep_write_tables(const struct sweep_tables *t, const char *out, const char *sumpath, const char *hist, int bins, int json,
                       double elapsed, int *nfail, struct di_error *err);

#endif
