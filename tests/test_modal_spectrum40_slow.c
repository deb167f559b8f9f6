/* Lattice vs continuum spectrum at R = 40 d0 (5815 points, 11630 x 11630):
 * band LAPACK route only (the dense one is ~60x the R = 20 cost). Slow
 * (~15 s): label "slow". Agreement must improve over R = 20 (lattice
 * dispersion shrinks with d0/R). */
#include <math.h>
#include <stdio.h>

#include "diskimpact/error.h"
#include "diskimpact/spectrum.h"
#include "test_util.h"

#define NROWS 57

int main(void)
{
  di_gsl_quiet();
  struct di_error err = { 0 };
  struct di_spectrum_row r20[NROWS], r40[NROWS];
  int rc = di_spectrum_compare(20.0, NROWS, DI_HESSIAN_BAND, r20, &err);
  if (!rc) rc = di_spectrum_compare(40.0, NROWS, DI_HESSIAN_BAND, r40, &err);
  test_true(rc == 0, "band lattice spectra at R = 20 and 40");
  if (rc) { printf("  %s\n", err.msg); return test_summary(); }
  double m20 = 0.0, m40 = 0.0;
  for (int i = 0; i < NROWS; i++) {
    m20 = fmax(m20, fabs(r20[i].rel));
    m40 = fmax(m40, fabs(r40[i].rel));
  }
  test_true(m40 < 0.025, "R = 40: lowest 57 lattice frequencies within 2.5% of the continuum");
  test_true(m40 < 0.6 * m20, "R = 40 agrees better than R = 20 (max deviation at least 40% smaller)");
  printf("  max |rel|: %.4f (R = 20), %.4f (R = 40)\n", m20, m40);
  return test_summary();
}
