/* Ensemble statistics of sweep tasks (diskimpact/ensemble.h). */
#include "diskimpact/ensemble.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_statistics_double.h>

void di_ensemble_opts_default(struct di_ensemble_opts *o)
{
  o->time_unit = 1.0;
  o->min_defects = 1;
  o->count_missing = 0;
}

/* Successful e of the rows into e[] (the row is counted by the caller). */
static int usable(const struct di_sweep_row *r, const struct di_ensemble_opts *o) { return (!o->count_missing || r->done) && !r->status; }

int di_ensemble_rows(const struct di_sweep_row *rows, int m, const struct di_ensemble_opts *o, struct di_ensemble *st,
                     struct di_error *err)
{
  memset(st, 0, sizeof *st);
  double *buf = malloc(sizeof(double) * 3 * (size_t)(m > 0 ? m : 1));
  if (!buf) return DI_FAIL(err, DI_ENOMEM, "out of memory for the statistics of %d tasks", m);
  double *e = buf, *tau = buf + m, *el = buf + 2 * m;
  const int mind = o->min_defects > 0 ? o->min_defects : 1;
  int nodefects = 0;
  st->e_min = INFINITY;
  st->e_max = -INFINITY;
  for (int j = 0; j < m; j++) {
    const struct di_sweep_row *r = &rows[j];
    if (o->count_missing && !r->done) { st->n_missing++; continue; }
    if (r->status) { st->n_failed++; continue; }
    const struct di_impact_result *x = &r->res;
    e[st->n] = x->e;
    tau[st->n] = x->contact_time / o->time_unit;
    st->n++;
    st->e_sum += x->e;
    st->n_gt1 += x->e > 1.0;
    if (x->e < st->e_min) st->e_min = x->e;
    if (x->e > st->e_max) st->e_max = x->e;
    if (x->energy_error > st->energy_error_max) st->energy_error_max = x->energy_error;
    st->n_plastic += x->defects >= mind;
    if (x->defects <= 0) el[st->n_elastic++] = x->e;
    st->n_plastic_during += x->defects_max > 0;
    st->defects_sum += x->defects;
    nodefects |= x->defects < 0;
  }
  const int n = st->n;
  st->e_mean = n ? gsl_stats_mean(e, 1, n) : NAN;
  st->e_std = n > 1 ? gsl_stats_sd_m(e, 1, n, st->e_mean) : NAN;
  st->e_sem = st->e_std / sqrt(n);
  st->tau_mean = n ? gsl_stats_mean(tau, 1, n) : NAN;
  st->tau_std = n > 1 ? gsl_stats_sd_m(tau, 1, n, st->tau_mean) : NAN;
  st->elastic_mean = st->n_elastic ? gsl_stats_mean(el, 1, st->n_elastic) : NAN;
  st->elastic_std = st->n_elastic > 1 ? gsl_stats_sd_m(el, 1, st->n_elastic, st->elastic_mean) : NAN;
  st->defects_mean = nodefects ? NAN : st->defects_sum / n;
  free(buf);
  return DI_OK;
}

int di_ensemble_speed(const struct di_sweep_spec *s, const struct di_sweep_row *rows, int iv,
                      const struct di_ensemble_opts *o, struct di_ensemble *st, struct di_error *err)
{
  const int per = s->ntheta * s->samples;
  return di_ensemble_rows(rows + (size_t)iv * per, per, o, st, err);
}

int di_ensemble_cell(const struct di_sweep_spec *s, const struct di_sweep_row *rows, int iv, int itheta,
                     const struct di_ensemble_opts *o, struct di_ensemble *st, struct di_error *err)
{
  const size_t first = ((size_t)iv * s->ntheta + itheta) * s->samples;
  return di_ensemble_rows(rows + first, s->samples, o, st, err);
}

int di_ensemble_histogram(const struct di_sweep_row *rows, int m, const struct di_ensemble_opts *o, int bins, long *count,
                          double *lo, double *hi, double *width, int *nb, int *n, struct di_error *err)
{
  if (bins < 1) return DI_FAIL(err, DI_EINVAL, "histogram: bins must be >= 1, got %d", bins);
  memset(count, 0, sizeof(long) * (size_t)bins);
  double *e = malloc(sizeof(double) * (size_t)(m > 0 ? m : 1));
  if (!e) return DI_FAIL(err, DI_ENOMEM, "out of memory for the histogram of %d tasks", m);
  int k = 0;
  for (int j = 0; j < m; j++)
    if (usable(&rows[j], o)) e[k++] = rows[j].res.e;
  *n = k;
  *lo = *hi = k ? e[0] : NAN;
  for (int i = 1; i < k; i++) { *lo = fmin(*lo, e[i]); *hi = fmax(*hi, e[i]); }
  *nb = *hi > *lo ? bins : 1;
  *width = *hi > *lo ? (*hi - *lo) / *nb : 0.0;
  for (int i = 0; i < k; i++) {
    int b = *width > 0 ? (int)((e[i] - *lo) / *width) : 0;
    count[b < *nb ? b : *nb - 1]++;
  }
  free(e);
  return DI_OK;
}
