/* Section 5: the exact 2D Hertz stress trace against (a9), the Poisson integral (a10) and (a5);
 * the printed (a5b) misses a factor y^; the thermal integral G(R^) by two independent routes,
 * converging under refinement, its half-plane limit 2 pi, and (a14). */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>

#include "diskimpact/theory.h"
#include "test_util.h"

static double axis_f(double y, void *p)
{
  double gx, gy;
  di_hertz_trace(0.0, y, NULL, &gx, &gy);
  return gx * gx + gy * gy;
}

static double a14_f(double t, void *p)
{
  double d = 1.0 - t / sqrt(1.0 + t * t);
  return d * d;
}

int main(void)
{
  di_gsl_quiet();
  struct di_error err = { 0 };
  char what[200];
  const double pts[][2] = { { 0, 0.5 }, { 0.5, 0.1 }, { 1.5, 0.3 }, { 0.99, 0.01 }, { 3, 2 }, { -0.7, 1.3 }, { 20, 5 } };
  double w10 = 0, w5 = 0, wfd = 0, wb = 0;
  for (int i = 0; i < 7; i++) {
    double x = pts[i][0], y = pts[i][1], s, gx, gy, s10, sxx, syy;
    di_hertz_trace(x, y, &s, &gx, &gy);
    di_hertz_trace_a10(x, y, &s10, &err);
    di_hertz_stress_a5(x, y, &sxx, &syy);
    w10 = fmax(w10, fabs(s10 / s - 1));
    w5 = fmax(w5, fabs((sxx + syy) / s - 1));
    wb = fmax(wb, fabs(y * di_hertz_trace_a5b(x, y) / s - 1));
    /* gradient against central differences of the closed form */
    double d = 1e-5, sp, sm, sp2, sm2;
    di_hertz_trace(x + d, y, &sp, NULL, NULL);
    di_hertz_trace(x - d, y, &sm, NULL, NULL);
    di_hertz_trace(x, y + d, &sp2, NULL, NULL);
    di_hertz_trace(x, y - d, &sm2, NULL, NULL);
    double gn = hypot(gx, gy);
    wfd = fmax(wfd, hypot((sp - sm) / (2 * d) - gx, (sp2 - sm2) / (2 * d) - gy) / gn);
  }
  test_true(w10 < 1e-10, "closed-form sigma_ii = Poisson integral (a10) with 1/a restored");
  test_true(w5 < 1e-12, "sum of (a5) components (prefactor y^) = closed-form sigma_ii");
  test_true(wb < 1e-12, "printed (a5b) = sigma_ii/(p0 y^): it misses the factor y^");
  test_true(fabs(di_hertz_trace_a5b(0, 0.01) * 1 - 2 * (0.01 - sqrt(1.0001))) > 1, "printed (a5b) contradicts (a9) on the axis");
  test_true(wfd < 1e-7, "analytic gradient of sigma_ii = central differences");
  {
    double s;
    di_hertz_trace(0.0, 0.3, &s, NULL, NULL);
    test_rel(s, 2 * (0.3 - sqrt(1.09)), 1e-14, "axis value (a9)");
    di_hertz_trace(0.6, 0.0, &s, NULL, NULL);
    test_rel(s, -2 * sqrt(1 - 0.36), 1e-14, "surface value -2 p(x)/p0 under the contact");
  }
  /* (a14): printed closed form against quadrature; and it is 1/4 of the exact on-axis line integral */
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  const double Rh[] = { 0.3, 1, 10, 100, 1000 };
  for (int i = 0; i < 5; i++) {
    gsl_function f1 = { a14_f, NULL }, f2 = { axis_f, NULL };
    double v1, v2, e;
    gsl_integration_qags(&f1, 0, 2 * Rh[i], 1e-15, 1e-12, 1000, w, &v1, &e);
    gsl_integration_qags(&f2, 0, 2 * Rh[i], 1e-15, 1e-12, 1000, w, &v2, &e);
    snprintf(what, sizeof what, "(a14) closed form = quadrature, R^ = %g", Rh[i]);
    test_rel(di_thermal_a14(Rh[i]), v1, 1e-9, what);
    snprintf(what, sizeof what, "exact on-axis int |grad sigma^|^2 dy^ = 4 x (a14), R^ = %g", Rh[i]);
    test_rel(v2, 4 * di_thermal_a14(Rh[i]), 1e-9, what);
  }
  gsl_integration_workspace_free(w);
  test_rel(di_thermal_a14(1e6), (4 - M_PI) / 2, 1e-6, "(a14) -> (4 - pi)/2");
  /* G(R^): mapped route converges under refinement, agrees with the direct route, -> 2 pi */
  const double RR[] = { 10, 100, 1000 };
  double prev = 0;
  for (int i = 0; i < 3; i++) {
    struct di_thermal_g gm[4], gd;
    const double tol[4] = { 1e-3, 1e-5, 1e-7, 1e-10 };
    for (int k = 0; k < 4; k++) di_thermal_g_mapped(RR[i], DI_THERMAL_FLAT, tol[k], &gm[k], &err);
    int conv = 1;
    for (int k = 0; k < 3; k++) {
      double dk = fabs(gm[k].G - gm[3].G);
      printf("  R^ = %g: epsrel %g: G = %.14g, |G - G(1e-10)| = %.3g\n", RR[i], tol[k], gm[k].G, dk);
      if (dk > 10 * tol[k] * gm[3].G) conv = 0;
    }
    snprintf(what, sizeof what, "R^ = %g: mapped G converges under refinement (error <= 10 epsrel)", RR[i]);
    test_true(conv, what);
    int rc = di_thermal_g_direct(RR[i], DI_THERMAL_FLAT, 1e-8, &gd, &err);
    snprintf(what, sizeof what, "R^ = %g: direct (x, y) quadrature = conformal-map route", RR[i]);
    test_rel(rc ? NAN : gd.G, gm[3].G, 1e-6, what);
    snprintf(what, sizeof what, "R^ = %g: G increases with R^ towards 2 pi", RR[i]);
    test_true(gm[3].G > prev && gm[3].G < 2 * M_PI, what);
    prev = gm[3].G;
  }
  {
    struct di_thermal_g g;
    di_thermal_g_mapped(1e5, DI_THERMAL_FLAT, 1e-10, &g, &err);
    test_rel(g.G, 2 * M_PI, 1e-4, "half-plane limit G -> 2 pi (R^ = 1e5)");
    di_thermal_g_mapped(1e5, DI_THERMAL_TANGENT, 1e-10, &g, &err);
    test_rel(g.G, 2 * M_PI, 1e-3, "tangent-disk domain -> 2 pi too (R^ = 1e5)");
  }
  test_rel(di_thermal_g_estimate(1e7), 4 * (4 - M_PI) + M_PI / 4, 1e-5, "consistent estimate -> 4(4-pi) + pi/4");
  test_rel(di_thermal_g_paper(), (M_PI * M_PI + 128 - 32 * M_PI) / 64, 1e-15, "G implied by gamma0 = 4 pi^2 gamma0");
  /* E_dot full vs (a23.1): ratio = G(R/a)/(4 pi^2 gamma0), with a from (a6) */
  {
    struct di_thermal_material m = { 2.0, 3.0, 0.01, 5.0, 1.0 / M_PI, 1.0 / 3.0, 1.0 };
    double F = 1e-4, ed, a = di_thermal_halfwidth(&m, F);
    struct di_thermal_g g;
    int rc = di_thermal_edot_full(&m, F, &ed, &err) || di_thermal_g_mapped(1.0 / a, DI_THERMAL_FLAT, 1e-10, &g, &err);
    test_rel(rc ? NAN : ed / di_thermal_edot_estimate(&m, F), g.G / di_thermal_g_paper(), 1e-12,
             "E_dot(full)/E_dot(a23) = G/(4 pi^2 gamma0)");
  }
  return test_summary();
}
