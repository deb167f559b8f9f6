/* Linear extrapolation x -> 0 with GSL's least squares (diskimpact/extrapolate.h). */
#include "diskimpact/extrapolate.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <math.h>
#include <string.h>

int di_linfit(const double *x, const double *y, const double *w, size_t n, struct di_linfit *f,
              struct di_error *err)
{
  memset(f, 0, sizeof *f);
  if (n < 2) return DI_FAIL(err, DI_EINVAL, "linear fit needs at least 2 points, got %zu", n);
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]) || !isfinite(y[i]) || (w && !(w[i] > 0.0 && isfinite(w[i]))))
      return DI_FAIL(err, DI_EINVAL, "linear fit: point %zu is not finite (or its weight is not positive)", i);
  int s = w ? gsl_fit_wlinear(x, 1, w, 1, y, 1, n, &f->c0, &f->c1, &f->cov00, &f->cov01, &f->cov11, &f->chisq)
            : gsl_fit_linear(x, 1, y, 1, n, &f->c0, &f->c1, &f->cov00, &f->cov01, &f->cov11, &f->chisq);
  if (s != GSL_SUCCESS) return DI_FAIL(err, DI_ELIB, "gsl_fit_%slinear failed: %s", w ? "w" : "", gsl_strerror(s));
  f->n = n;
  f->weighted = w != NULL;
  if (!w) {
    f->c0_err = n > 2 ? sqrt(f->cov00) : NAN;  /* GSL scales by chisq/(n-2); for n = 2 it is 0/0 */
  } else {
    double scale = n > 2 ? f->chisq / (double)(n - 2) : 1.0;
    f->c0_err = sqrt(f->cov00 * (scale > 1.0 ? scale : 1.0));
  }
  return DI_OK;
}
