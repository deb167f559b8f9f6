/* di_linfit (extrapolation to x -> 0): recovers a known linear law exactly, and on
 * data with known residuals its c0 error equals the textbook least-squares formula
 * sigma_c0^2 = s^2 sum x^2 / (n Sxx), s^2 = RSS/(n-2); weighted fits scale with the
 * given errors; degenerate input is rejected. */
#include <math.h>

#include "diskimpact/extrapolate.h"
#include "test_util.h"

int main(void)
{
  struct di_error err;
  struct di_linfit f;
  /* exact law e = 0.946 - 2.7 / (a0 R) at a0 = 250 .. 2000 */
  double x[5], y[5], w[5];
  const double a0[5] = { 250, 500, 1000, 2000, 4000 };
  for (int i = 0; i < 5; i++) {
    x[i] = 1.0 / a0[i];
    y[i] = 0.946 - 2.7 * x[i];
  }
  test_true(di_linfit(x, y, NULL, 5, &f, &err) == DI_OK, "fit of exact linear data succeeds");
  test_abs(f.c0, 0.946, 1e-14, "intercept of an exact law (rounding only)");
  test_rel(f.c1, -2.7, 1e-11, "slope of an exact law");
  test_true(f.c0_err < 1e-14, "no scatter -> no intercept error");

  /* residuals +-d alternating: RSS known, compare c0_err with the closed form */
  const double d = 1e-4;
  double sx = 0, sxx = 0;
  for (int i = 0; i < 5; i++) {
    y[i] = 0.946 - 2.7 * x[i] + (i % 2 ? -d : d);
    sx += x[i];
    sxx += x[i] * x[i];
  }
  test_true(di_linfit(x, y, NULL, 5, &f, &err) == DI_OK, "fit of perturbed data succeeds");
  double mx = sx / 5, Sxx = sxx - 5 * mx * mx, rss = 0;
  for (int i = 0; i < 5; i++) {
    double r = y[i] - (f.c0 + f.c1 * x[i]);
    rss += r * r;
  }
  double s2 = rss / 3, want = sqrt(s2 * sxx / (5 * Sxx));
  test_rel(f.c0_err, want, 1e-9, "c0 error = s sqrt(sum x^2/(n Sxx))");
  test_true(fabs(f.c0 - 0.946) < 3 * f.c0_err + 1e-15, "intercept within 3 sigma of the true 0.946");
  test_true(f.c0_err > 1e-5, "scatter gives a non-zero error");

  /* weighted, exact data: c0_err = sqrt(cov00) from the given sigma (chisq = 0 -> no scaling);
   * doubling every sigma doubles the error */
  for (int i = 0; i < 5; i++) {
    y[i] = 0.5 + 0.1 * x[i];
    w[i] = 1.0 / (1e-3 * 1e-3);
  }
  test_true(di_linfit(x, y, w, 5, &f, &err) == DI_OK, "weighted fit succeeds");
  double e1 = f.c0_err;
  test_abs(f.c0, 0.5, 1e-13, "weighted intercept of an exact law");
  for (int i = 0; i < 5; i++) w[i] *= 0.25;
  di_linfit(x, y, w, 5, &f, &err);
  test_rel(f.c0_err, 2 * e1, 1e-10, "weighted error scales with sigma");

  /* rejected inputs */
  test_true(di_linfit(x, y, NULL, 1, &f, &err) == DI_EINVAL, "one point is rejected");
  y[2] = NAN;
  test_true(di_linfit(x, y, NULL, 5, &f, &err) == DI_EINVAL, "NaN is rejected");
  return test_summary();
}
