/* diskimpact/ensemble.h — statistics of a group of sweep tasks (one speed, or
 * one (speed, orientation) cell), written once for every experiment: sweep,
 * the figures, the critical velocity.
 *
 * Units: e is dimensionless; contact times are divided by the time unit the
 * caller passes (di_units.time of the body gives README's R/c, 1 keeps the
 * model's internal unit).  Failed tasks (status != 0) and tasks not run
 * (done == 0 when count_missing is set) are counted, never averaged.
 * Spreads are sample standard deviations (n - 1, gsl_stats_sd_m); undefined
 * statistics are NAN (the spread of one value, the mean of none, the defect
 * mean of a model without defects). */
#ifndef DISKIMPACT_ENSEMBLE_H
#define DISKIMPACT_ENSEMBLE_H

#include "diskimpact/sweep.h"

struct di_ensemble_opts {
  double time_unit;     /* contact_time is divided by this (> 0); 1 = internal units */
  int min_defects;      /* a task is plastic with >= min_defects defects after the impact (>= 1) */
  int count_missing;    /* 1: rows with done == 0 are missing (sweep tables); 0: every row was run */
};

struct di_ensemble {
  int n;                /* successful tasks */
  int n_failed;         /* status != 0 */
  int n_missing;        /* done == 0 (count_missing only) */
  int n_gt1;            /* e > 1 */
  int n_plastic;        /* defects >= min_defects after the impact */
  int n_plastic_during; /* defects_max > 0: defects at some time during the impact */
  int n_elastic;        /* no defects after the impact (defects <= 0) */
  double e_mean, e_std, e_sem, e_min, e_max;
  double e_sum;                         /* plain sum of e in row order (e_mean is GSL's running mean) */
  double elastic_mean, elastic_std;     /* over the n_elastic tasks */
  double tau_mean, tau_std;             /* contact time / time_unit */
  double defects_sum, defects_mean;     /* defects after the impact; mean NAN without defects (-1 rows) */
  double energy_error_max;              /* largest |dE/E| of the successful tasks (0 if none) */
};

void di_ensemble_opts_default(struct di_ensemble_opts *o);   /* time_unit 1, min_defects 1, count_missing 0 */

/* Statistics of rows[0..m-1]. DI_ENOMEM only. */
int di_ensemble_rows(const struct di_sweep_row *rows, int m, const struct di_ensemble_opts *o, struct di_ensemble *st,
                     struct di_error *err);
/* All tasks of speed iv (orientations x samples, contiguous: sweep.h task order). */
int di_ensemble_speed(const struct di_sweep_spec *s, const struct di_sweep_row *rows, int iv,
                      const struct di_ensemble_opts *o, struct di_ensemble *st, struct di_error *err);
/* The samples of one (speed iv, orientation itheta) cell. */
int di_ensemble_cell(const struct di_sweep_spec *s, const struct di_sweep_row *rows, int iv, int itheta,
                     const struct di_ensemble_opts *o, struct di_ensemble *st, struct di_error *err);

/* Histogram of the successful e of rows[0..m-1] (count_missing as in o): nbins
 * equal bins from their min to their max (one bin when they are all equal).
 * count[bins] (zeroed here), *lo, *width (0 for one bin) and the number of
 * bins used (*nb) and of values (*n) are returned. */
int di_ensemble_histogram(const struct di_sweep_row *rows, int m, const struct di_ensemble_opts *o, int bins, long *count,
                          double *lo, double *hi, double *width, int *nb, int *n, struct di_error *err);

#endif
