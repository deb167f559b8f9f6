/* 2D Hertz law (eq. hertz), contact-time laws, plastic scaling (section 6) and the
 * power-law fit. Units: README units (lengths R, forces per length M c^2/R, pi Y = 1). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>

#include "diskimpact/theory.h"

void di_hertz_default(struct di_hertz *hz)
{
  hz->radius = 1.0;
  hz->young = 1.0 / M_PI;
  hz->sigma = 1.0 / 3.0;
  hz->constant = DI_HERTZ_GZ;
}

double di_hertz_c(const struct di_hertz *hz)
{
  switch (hz->constant) {
  case DI_HERTZ_PRINTED_C1: return 1.0;
  case DI_HERTZ_IMPACT: return 0.25 * (1.0 + hz->sigma);
  default: return 1.0 + hz->sigma;
  }
}

double di_hertz_k(const struct di_hertz *hz)
{
  return hz->constant == DI_HERTZ_IMPACT ? 1.0 : 4.0 / (1.0 - hz->sigma * hz->sigma);
}

const char *di_hertz_name(const struct di_hertz *hz)
{
  return hz->constant == DI_HERTZ_IMPACT ? "impact" : hz->constant == DI_HERTZ_PRINTED_C1 ? "printed-c1" : "gz";
}

/* With u = F/(pi Y) (a length): h = u [ln(K R/u) - C]. */
static double h_of_u(const struct di_hertz *hz, double u)
{
  if (!(u > 0)) return 0.0;
  return u * (log(di_hertz_k(hz) * hz->radius / u) - di_hertz_c(hz));
}

double di_hertz_h(const struct di_hertz *hz, double F)
{
  return h_of_u(hz, F / (M_PI * hz->young));
}

void di_hertz_max(const struct di_hertz *hz, double *F_max, double *h_max)
{
  /* dh/du = ln(K R/u) - C - 1 = 0  =>  u* = K R e^{-(1+C)}, h(u*) = u*. */
  double us = di_hertz_k(hz) * hz->radius * exp(-(1.0 + di_hertz_c(hz)));
  if (F_max) *F_max = M_PI * hz->young * us;
  if (h_max) *h_max = us;
}

double di_hertz_leff(const struct di_hertz *hz, double h)
{
  if (!(h > 0)) return INFINITY;
  const double X = log(di_hertz_k(hz) * hz->radius / h) - di_hertz_c(hz);
  if (!(X > 1.0)) return 1.0;
  /* g(L) = L - ln L - X, convex, increasing for L > 1; Newton from above converges monotonically */
  double L = X + log(X) + 1.0;
  for (int it = 0; it < 100; it++) {
    double d = (L - log(L) - X) / (1.0 - 1.0 / L);
    L -= d;
    if (L <= 1.0) L = 1.0 + 1e-16;
    if (fabs(d) <= 1e-15 * L) break;
  }
  return L;
}

struct hroot {
  const struct di_hertz *hz;
  double h;
};

/* Root in s = ln u: smooth and well scaled over many decades of F. */
static double hroot_f(double s, void *p)
{
  const struct hroot *q = p;
  return h_of_u(q->hz, exp(s)) / q->h - 1.0;
}

int di_hertz_force(const struct di_hertz *hz, double h, double *F, struct di_error *err)
{
  double Fmax, hmax;
  di_hertz_max(hz, &Fmax, &hmax);
  *F = 0.0;
  if (!(hz->radius > 0) || !(hz->young > 0) || !(hz->sigma > -1 && hz->sigma < 1))
    return DI_FAIL(err, DI_EINVAL, "hertz: need R > 0, Y > 0, -1 < sigma < 1");
  if (isnan(h)) return DI_FAIL(err, DI_EINVAL, "hertz: h is NaN");
  if (h <= 0) return DI_OK;
  if (h > hmax) {
    *F = Fmax;
    return DI_FAIL(err, DI_EINVAL, "hertz: h = %.17g R exceeds the maximum %.17g R of h(F) (at F = %.17g M c^2/R); no elastic force gives it",
                   h / hz->radius, hmax / hz->radius, Fmax);
  }
  if (h == hmax) {
    *F = Fmax;
    return DI_OK;
  }
  const double us = hmax;
  /* Lower bracket: h(u) < h. Start from u = h/ln(4R/h)-ish, shrink geometrically (h(u) ~ u ln(1/u)). */
  double lo = log(h) - log(1.0 + fabs(log(4.0 * hz->radius / h))) - 1.0, hi = log(us);
  struct hroot q = { hz, h };
  int guard = 0;
  while (hroot_f(lo, &q) >= 0 && guard++ < 200) lo -= 2.0;
  if (hroot_f(lo, &q) >= 0) return DI_FAIL(err, DI_ENUMERIC, "hertz: no lower bracket for h = %.17g", h);
  gsl_function fn = { hroot_f, &q };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return DI_FAIL(err, DI_ENOMEM, "hertz: out of memory");
  int st = gsl_root_fsolver_set(s, &fn, lo, hi);
  double x = 0.5 * (lo + hi);
  int it = 0;
  while (st == GSL_SUCCESS || st == GSL_CONTINUE) {
    if ((st = gsl_root_fsolver_iterate(s))) break;
    x = gsl_root_fsolver_root(s);
    st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-15, 4e-16);
    if (st == GSL_SUCCESS) break;
    if (++it >= 300) st = GSL_EMAXITER;
  }
  gsl_root_fsolver_free(s);
  if (st != GSL_SUCCESS) return DI_FAIL(err, DI_ELIB, "hertz: Brent failed for h = %.17g: %s", h, gsl_strerror(st));
  *F = M_PI * hz->young * exp(x);
  return DI_OK;
}

double di_hertz_force_small(const struct di_hertz *hz, double h)
{
  if (!(h > 0)) return 0.0;
  return M_PI * hz->young * h / log(4.0 * hz->radius / h);
}

/* Contact time (Gerl & Zippelius 1999): with ln(4/h) frozen at its value near h*, eq. (2d-quasi)
 * is a harmonic oscillator of frequency 1/sqrt(ln(4/h*)); half a period is pi sqrt(ln(4/h*)),
 * and ln(4/h*) = ln(4/v) + O(ln ln(1/v)) (leading log). */
double di_contact_time_law(double v) { return M_PI * sqrt(log(4.0 / v)); }

double di_contact_time_fit(double v) { return 3.21758 * sqrt(log(4.0 / v)); }

int di_plastic_scaling(int dim, struct di_plastic_scaling *s, struct di_error *err)
{
  if (dim == 2) {
    /* eq. (e-plastic): e^2 ~ p_d^{4/3} R^{2/3} / (Y (M v^2)^{1/3}) */
    s->exponent = -1.0 / 3.0;
    s->form = "e ~ p_d^(2/3) R^(1/3) Y^(-1/2) M^(-1/6) v^(-1/3) (2D: a* ~ (M v^2 R/p_d)^(1/3), W' ~ (p_d a*)^2/Y)";
  } else if (dim == 3) {
    s->exponent = -1.0 / 4.0;
    s->form = "e ~ (p_d/E*)^(1/2) (p_d^4 R^3/(M v^2))^(1/8) v^(-1/4) ... i.e. e ~ v^(-1/4) (Johnson 1985, 3D)";
  } else {
    return DI_FAIL(err, DI_EINVAL, "plastic: dimension must be 2 or 3, got %d", dim);
  }
  return DI_OK;
}

double di_plastic_prefactor_2d(double p_d, double R, double Y, double M)
{
  return pow(p_d, 2.0 / 3.0) * cbrt(R) / (sqrt(Y) * pow(M, 1.0 / 6.0));
}

int di_fit_power(const double *v, const double *e, size_t n, double *alpha, double *alpha_err,
                 double *prefactor, struct di_error *err)
{
  if (n < 3) return DI_FAIL(err, DI_EINVAL, "fit: need at least 3 (v, e) points, got %zu", n);
  double *x = malloc(2 * n * sizeof *x);
  if (!x) return DI_FAIL(err, DI_ENOMEM, "fit: out of memory");
  double *y = x + n;
  for (size_t i = 0; i < n; i++) {
    if (!(v[i] > 0) || !(e[i] > 0) || !isfinite(v[i]) || !isfinite(e[i])) {
      free(x);
      return DI_FAIL(err, DI_EINVAL, "fit: point %zu (v = %g, e = %g) must have v > 0 and e > 0", i, v[i], e[i]);
    }
    x[i] = log(v[i]);
    y[i] = log(e[i]);
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  int st = gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  free(x);
  if (st) return DI_FAIL(err, DI_ELIB, "fit: gsl_fit_linear: %s", gsl_strerror(st));
  *alpha = -c1;
  if (alpha_err) *alpha_err = sqrt(cov11);
  if (prefactor) *prefactor = exp(c0);
  return DI_OK;
}

/* Fig. 4: the rigid disk on the exponential wall (stiffness a0 M g) in series
 * with the 2D Hertz compliance dh/dF at F = M g (central difference, relative
 * step 1e-4), README units. */
double di_hertz_period_series(double a0_R, double g_R)
{
  struct di_hertz hz;
  di_hertz_default(&hz);
  double F = g_R, eps = 1e-4;
  double dhdF = (di_hertz_h(&hz, F * (1 + eps)) - di_hertz_h(&hz, F * (1 - eps))) / (2 * eps * F);
  double k = 1.0 / (1.0 / (a0_R * g_R) + dhdF);
  return 2.0 * M_PI / sqrt(k);
}
