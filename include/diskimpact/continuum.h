/* Continuum limits of both models (issue 12, docs/continuum.md).
 *
 * Model A: impacts at radii R (d0) with a0 R fixed (a0 = a0R/R per d0), both spring
 * laws, orientations per radius; per (law, v) the orientation mean and its standard
 * error at each R, then e(R) = e_inf + b (d0/R)^p fitted by weighted least squares,
 * at p = 1 (the reported extrapolation) and at the p that minimises chi^2 on a grid
 * (the exponent check).  Model B: the two-step extrapolation of `extrapolate`
 * (a0 -> inf linear in 1/(a0 R) at each cutoff K, then N -> inf linear in 1/sqrt(N)). */
#ifndef DISKIMPACT_CONTINUUM_H
#define DISKIMPACT_CONTINUUM_H

#include <stdio.h>

#include "diskimpact/error.h"
#include "diskimpact/extrapolate.h"

#define DI_CONT_MAXR 8

struct di_cont_task {
  double R, theta_deg, v;   /* radius (d0), orientation (deg), speed (c) */
  int springs;              /* enum di_spring_law */
  int status;               /* 0 ok, else a library status */
  double e, contact_time, energy_error, seconds;
  int flips, flips_max, npoints;
  char integ[32];           /* integrator name (written to the table) */
};

struct di_cont_fit {
  int springs;
  double v;
  int nR;
  double R[DI_CONT_MAXR], mean[DI_CONT_MAXR], sd[DI_CONT_MAXR], sem[DI_CONT_MAXR];
  int n[DI_CONT_MAXR], flips[DI_CONT_MAXR];   /* orientations; impacts with flips left at separation */
  int sem_scaled[DI_CONT_MAXR];            /* 1: one orientation, sem taken from a larger-n radius x R'/R */
  struct di_linfit lin;                 /* e against d0/R, weights 1/sem^2 */
  double p_best, e_pbest;               /* exponent check: best p on [0.25, 3] and its e_inf */
  double e_inf, e_err;                  /* = lin.c0; error = sqrt(c0_err^2 + (e_pbest - c0)^2) */
};

/* Default orientations at radius R (deg): 2.5 + 5 k, thinned as the scatter falls with R:
 * 6 at R <= 20, 3 at R <= 40, 2 at R <= 60, 1 above. Returns the count (<= 6). */
int di_cont_default_thetas(double R, double *theta_deg);
/* Run every task (OpenMP over tasks, larger radii first), sym4 or `scheme` at dt (d0/c). */
int di_cont_run(struct di_cont_task *t, int n, const char *scheme, double dt, double a0R, int threads,
             void (*progress)(void *ctx, int done, int total), void *ctx, struct di_error *err);
/* Fit the tasks of one (springs, v). Needs >= 2 radii (3 for an error). */
int di_cont_fit(const struct di_cont_task *t, int n, int springs, double v, struct di_cont_fit *f, struct di_error *err);
/* Read a per-task CSV (the columns di_cont_write_tasks writes; '#' lines skipped). */
int di_cont_read_tasks(const char *path, struct di_cont_task **t, int *n, struct di_error *err);
/* The column-name line and the provenance block of a tasks table (diskimpact/table.h layout). */
void di_cont_write_tasks_header(FILE *fp, int argc, char **argv);
void di_cont_write_task(FILE *fp, const struct di_cont_task *t);

struct di_cont_modal {
  double v, e_inf, e_err;   /* extrapolated */
  double e_ref;             /* e at the reference grid point (K_ref, a0_ref) */
  double e_N, e_N_err;      /* N -> inf at a0 = a0_ref (linear in 1/sqrt(N), unweighted): the continuum disk with
                               model A's wall (a0 R = 500), the number to compare model A's R -> inf with */
  int n_ref;                /* modes there */
};
/* Model B at speed v on the grid a0 x K (a0 in 1/R), sym4 dt0 x min(1, 500/a0); e_ref at
 * (K_ref, a0_ref) if that is a grid point (else NaN). */
int di_cont_modal(double v, const double *a0, int na, const int *K, int nk, double sigma, double dt0, int K_ref,
               double a0_ref, int threads, struct di_cont_modal *out, struct di_error *err);

#endif
