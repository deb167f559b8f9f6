/* Quasi-static impact: 2D eq. (2d-quasi) and 3D eq. (oppenheim). Elastic limit e = 1 and the
 * contact time against the independent energy quadrature; e decreasing in A; the 3D
 * small-dissipation law 1 - e = C1 A k^{2/5} v^{1/5} (exponent and C1). */
#include <math.h>
#include <stdio.h>

#include "diskimpact/theory.h"
#include "test_util.h"

int main(void)
{
  di_gsl_quiet();
  struct di_error err = { 0 };
  struct di_qs_opts o;
  di_qs_default(&o);
  const double vs[] = { 1e-5, 1e-3, 1e-2, 0.1, 0.3 };
  char what[200];
  for (int i = 0; i < 5; i++) {
    struct di_qs_result r;
    double tq, hs;
    int rc = di_qs2d_run(vs[i], &o, &r, &err) || di_qs2d_tau_quad(vs[i], &tq, &hs, &err);
    snprintf(what, sizeof what, "A = 0, v = %g: e = 1 (ODE conserves energy)", vs[i]);
    test_abs(rc ? NAN : r.e, 1.0, 1e-8, what);
    snprintf(what, sizeof what, "A = 0, v = %g: ODE tau = quadrature 2 int dh/sqrt(v^2 - 2U)", vs[i]);
    test_rel(r.tau, tq, 1e-9, what);
    snprintf(what, sizeof what, "A = 0, v = %g: h_max = h* with U(h*) = v^2/2", vs[i]);
    test_rel(r.h_max, hs, 1e-9, what);
    /* the closed form is the leading log: a few per cent off at these v, and not better than 10% */
    double ratio = tq / di_contact_time_law(vs[i]);
    printf("  v = %g: tau = %.10g R/c, closed form pi sqrt(ln 4/v) = %.10g, ratio %.6f\n", vs[i], tq,
           di_contact_time_law(vs[i]), ratio);
    snprintf(what, sizeof what, "v = %g: tau / (pi sqrt(ln 4c/v)) within 10%% of 1", vs[i]);
    test_true(fabs(ratio - 1) < 0.1, what);
  }
  /* tau(v) at A = 0 from the ODE and the half period with the log frozen at h*: pi sqrt(ln(4/h*))
   * must be closer than the leading log pi sqrt(ln(4/v)) (the derivation of the closed form) */
  {
    struct di_qs_result r;
    double hs, tq;
    di_qs2d_tau_quad(1e-3, &tq, &hs, &err);
    di_qs2d_run(1e-3, &o, &r, &err);
    double fr = M_PI * sqrt(log(4.0 / hs));
    test_true(fabs(fr / tq - 1) < fabs(di_contact_time_law(1e-3) / tq - 1),
              "frozen-log oscillator pi sqrt(ln 4/h*) is closer than the leading log");
  }
  /* potential: U = 16 E1(2 ln(4/h)) against h^2/(2L) (1 + 1/(2L) ...) for tiny h */
  test_rel(di_qs2d_potential(1e-8), 1e-16 / (2 * log(4e8)) * (1 - 1 / (2 * log(4e8)) + 2 / pow(2 * log(4e8), 2)),
           1e-3, "U(h) ~ h^2/(2L)(1 - 1/(2L) + ...)");
  /* e decreasing with A (both end criteria) */
  for (int end = 0; end < 2; end++) {
    o.end = end ? DI_QS_END_H0 : DI_QS_END_FORCE;
    double prev = 1.0 + 1e-12;
    int dec = 1, ok = 1;
    for (int k = 1; k <= 8; k++) {
      o.A = 0.05 * k;
      struct di_qs_result r;
      if (di_qs2d_run(0.01, &o, &r, &err)) ok = 0;
      if (!(r.e < prev && r.e > 0)) dec = 0;
      prev = r.e;
    }
    snprintf(what, sizeof what, "2D v = 0.01: e strictly decreasing for A = 0.05 .. 0.4 (end = %s)", end ? "h0" : "force");
    test_true(ok && dec, what);
  }
  /* force criterion ends no later than h = 0 and gives a larger e (no attractive tail) */
  {
    struct di_qs_result rf, rh;
    o.A = 0.2;
    o.end = DI_QS_END_FORCE;
    di_qs2d_run(0.01, &o, &rf, &err);
    o.end = DI_QS_END_H0;
    di_qs2d_run(0.01, &o, &rh, &err);
    test_true(rf.tau < rh.tau && rf.e > rh.e, "force-zero end comes before h = 0 with e larger");
  }
  /* 2D first order in A (derived in docs/theory.md): along the elastic orbit h' = v cos(t/sqrt(L)),
   * Delta E = A v^2 pi/(2 sqrt(L)), so 1 - e -> pi A/(2 sqrt(ln(4c/v))): e -> 1 only logarithmically */
  {
    o.end = DI_QS_END_FORCE;
    o.A = 1e-4;
    double prev = 0;
    int mono = 1;
    double last = 0;
    for (int k = 1; k <= 8; k++) {
      double v = pow(10.0, -k);
      struct di_qs_result r;
      di_qs2d_run(v, &o, &r, &err);
      last = (1 - r.e) * 2 * sqrt(log(4 / v)) / (M_PI * o.A);
      if (!(last > prev)) mono = 0;
      prev = last;
    }
    test_true(mono, "2D: (1-e) 2 sqrt(ln 4/v)/(pi A) increases towards 1 as v -> 0");
    test_abs(last, 1.0, 0.01, "2D: 1 - e = pi A/(2 sqrt(ln 4c/v)) at v = 1e-8, A = 1e-4");
  }
  /* 3D: 1 - e = C1 A k^{2/5} v^{1/5}; measure the exponent (criterion h = 0 as in Ramirez 1999) */
  o.end = DI_QS_END_H0;
  o.A = 1e-3;
  o.k = 2.0;
  double lv[7], le[7];
  for (int i = 0; i < 7; i++) {
    double v = pow(10.0, -5.0 + i);
    struct di_qs_result r;
    di_qs3d_run(v, &o, &r, &err);
    lv[i] = v;
    le[i] = 1.0 - r.e;
  }
  double alpha, aerr, pref;
  di_fit_power(lv, le, 7, &alpha, &aerr, &pref, &err);
  printf("  3D: 1 - e ~ v^%.6f (+- %.2g), prefactor %.6g vs C1 A k^0.4 = %.6g\n", -alpha, aerr, pref,
         di_qs3d_c1() * o.A * pow(o.k, 0.4));
  test_abs(-alpha, 0.2, 0.02, "3D exponent of 1 - e in v is 1/5 (within 0.02)");
  test_rel(pref / (o.A * pow(o.k, 0.4)), di_qs3d_c1(), 5e-3, "3D coefficient C1 = 1.15344 (A k^0.4 v^0.2 small)");
  test_rel(di_qs3d_c1(), 1.15344, 1e-5, "C1 closed form = 1.15344 (Schwager & Poeschel 1998)");
  /* eq. (3) vs standard Hertz: two identical spheres, k = 2 sqrt(2R) Y/(3(1-s^2)M) */
  test_rel(di_kh_3d(DI_KH_TWO_SPHERES, 1, 1, 0, 1), 2.0 * sqrt(2.0) / 3.0, 1e-15, "k_h two spheres");
  return test_summary();
}
