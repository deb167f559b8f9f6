/* diskimpact/extrapolate.h — linear extrapolation of e to a0 -> inf and N -> inf
 * (Gerl & Zippelius 1999: finite-a0 corrections are O(1/(a0 R)), mode-truncation
 * corrections O(1/sqrt(N))), by least squares y = c0 + c1 x, so that the
 * extrapolated value is c0 (x -> 0) with standard error sqrt(cov00). */
#ifndef DISKIMPACT_EXTRAPOLATE_H
#define DISKIMPACT_EXTRAPOLATE_H

#include <stddef.h>

#include "diskimpact/error.h"

struct di_linfit {
  size_t n;             /* points */
  double c0, c1;        /* y = c0 + c1 x */
  double cov00, cov01, cov11; /* covariance of (c0, c1) */
  double chisq;         /* sum of squared (weighted) residuals */
  double c0_err;        /* standard error of c0 (see di_linfit) */
  int weighted;         /* 1 if weights were given */
};

/* Fit y = c0 + c1 x. w == NULL: gsl_fit_linear, covariance from the scatter
 * (s^2 = chisq/(n-2); needs n >= 3 for a finite error, n = 2 gives c0_err = NaN).
 * w != NULL (w_i = 1/sigma_i^2): gsl_fit_wlinear, covariance from the input errors;
 * c0_err is then scaled by sqrt(max(1, chisq/(n-2))) so that a bad fit is not hidden. */
int di_linfit(const double *x, const double *y, const double *w, size_t n, struct di_linfit *f,
              struct di_error *err);

#endif
