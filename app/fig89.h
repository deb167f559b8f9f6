/* Figs. 8 and 9 share one set of v_cr searches (app/fig89.c). */
#ifndef DI_APP_FIG89_H
#define DI_APP_FIG89_H

#include <stdio.h>

#include "diskimpact/critical.h"
#include "reproduce.h"

#define F89_MAXT 8
#define F89_MAXX 12

struct f89 {
  int quick;
  int nT, nx, samples;
  double T[F89_MAXT], x[F89_MAXX], tol, radius, bracket_hi;
  int have[2], have_scan;       /* [DI_CRIT_FLIPS], [DI_CRIT_EDROP] searched; scan done */
  struct di_critical_result res[2][F89_MAXT];
  struct di_critical_eval scan[F89_MAXT][F89_MAXX];
  double t_search[2], t_scan;  /* summed over the jobs (thread-seconds) */
  struct di_critical_memo memo; /* ensembles and T = 0 references of both criteria (critical.h) */
  double vin[2][F89_MAXT][DI_CRITICAL_MAXEVAL];   /* the searches' speeds in internal units (memo keys) */
  long imp_search[2][F89_MAXT], imp_scan[F89_MAXT], imp_ref;   /* impacts held by the memo per stage (flips: its
                                                                * speeds that edrop did not evaluate) */
  int npoints;
};

extern struct f89 g89;

/* Search v_cr for every T with the criterion crit (velocities stored in c); with scan,
 * also e at x v_cr (edrop only). Kept for the other figure (same mode, same process). */
int f89_ensure(struct repro_ctx *rc, struct f89 *E, int crit, int scan, struct di_error *err);
const char *f89_crit_def(int crit);
/* imp_search, imp_scan, imp_ref from the memo after the pool (c: the speed unit in internal units). */
void f89_count_impacts(struct f89 *E, double c);
void f89_csv_params(const struct repro_ctx *rc, FILE *fp, const struct f89 *E);

#endif
