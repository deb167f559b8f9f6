/* Minimal test helpers in the spirit of GSL's test_rel: every check prints a
 * line, failures are counted, and main returns non-zero if any failed.
 * Tolerances are stated at the call site, with what they guard against. */
#ifndef DI_TEST_UTIL_H
#define DI_TEST_UTIL_H

#include <math.h>
#include <stdio.h>

static int test_failures = 0, test_count = 0;

static inline void test_true(int ok, const char *what)
{
  test_count++;
  if (!ok) test_failures++;
  printf("%s: %s\n", ok ? "PASS" : "FAIL", what);
}

/* |got - want| <= relerr |want| (or <= relerr when want == 0). */
static inline void test_rel(double got, double want, double relerr, const char *what)
{
  double d = fabs(got - want), scale = want != 0.0 ? fabs(want) : 1.0;
  int ok = isfinite(got) && d <= relerr * scale;
  test_count++;
  if (!ok) test_failures++;
  printf("%s: %s: got %.15g, want %.15g (rel. err %.3g, tol %.3g)\n", ok ? "PASS" : "FAIL", what, got, want,
         d / scale, relerr);
}

static inline void test_abs(double got, double want, double abserr, const char *what)
{
  double d = fabs(got - want);
  int ok = isfinite(got) && d <= abserr;
  test_count++;
  if (!ok) test_failures++;
  printf("%s: %s: got %.15g, want %.15g (abs. err %.3g, tol %.3g)\n", ok ? "PASS" : "FAIL", what, got, want, d, abserr);
}

static inline int test_summary(void)
{
  printf("%d passed, %d failed\n", test_count - test_failures, test_failures);
  return test_failures ? 1 : 0;
}

#endif
