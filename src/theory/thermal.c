/* Thermal-diffusion dissipation of a quasi-static 2D Hertz contact (paper section 5).
 *
 * sigma_ii of the half-plane under p(x) = p0 sqrt(1 - x^2/a^2) is harmonic with boundary value
 * -2 p(x) (eq. (a10), the Poisson integral); in closed form (McEwen 1949, Johnson 1985 eq. 5.63:
 * sigma_x + sigma_z = -(2 p0/a)(m - z)),
 *     sigma_ii/p0 = -2 Re f(zeta),  f = sqrt(1 + zeta^2) - zeta,  zeta = y^ + i x^,
 * so |grad^ sigma^|^2 = 4 |f'(zeta)|^2, f' = zeta/sqrt(1+zeta^2) - 1 (Cauchy-Riemann).
 * With zeta = sinh(u + i w) (u >= 0, |w| <= pi/2 is the half-plane, u = 0 the contact):
 *     4 |f'|^2 dA^ = 4 e^{-2u} du dw,
 * so G over the half-plane is 2 pi, and the 1/rho edge singularity at |x^| = 1 is integrable. */
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "diskimpact/theory.h"

double di_thermal_gamma0_paper(void)
{
  return (M_PI * M_PI + 128.0 - 32.0 * M_PI) / (256.0 * M_PI * M_PI); /* eq. (a23.2) */
}

double di_thermal_g_paper(void) { return 4.0 * M_PI * M_PI * di_thermal_gamma0_paper(); }

double di_thermal_halfwidth(const struct di_thermal_material *m, double F)
{
  return sqrt(4.0 * F * m->radius * (1.0 - m->sigma * m->sigma) / m->young); /* eq. (a6) as printed */
}

double di_thermal_edot_estimate(const struct di_thermal_material *m, double F)
{
  /* eq. (a23.1) */
  return -di_thermal_gamma0_paper() * m->kappa_T * m->T0 * m->young * m->alpha * m->alpha * F /
         (m->cp * m->cp * (1.0 - m->sigma * m->sigma) * m->radius);
}

int di_thermal_edot_full(const struct di_thermal_material *m, double F, double *edot, struct di_error *err)
{
  if (!(F > 0)) return DI_FAIL(err, DI_EINVAL, "thermal: force must be > 0, got %g", F);
  double a = di_thermal_halfwidth(m, F);
  double Rhat = m->radius / a;
  if (!(Rhat > 1.0)) return DI_FAIL(err, DI_EINVAL, "thermal: R/a = %g must exceed 1 (force too large)", Rhat);
  struct di_thermal_g g;
  int rc = di_thermal_g_mapped(Rhat, DI_THERMAL_FLAT, 1e-10, &g, err);
  if (rc) return rc;
  double p0 = 2.0 * F / (M_PI * a); /* eq. (a7) */
  /* eq. (a4) with (a3): E_dot = -(kappa/T0) (T0 alpha/(2 Cp))^2 int (grad sigma_ii)^2 dA */
  *edot = -m->kappa_T * m->T0 * m->alpha * m->alpha * p0 * p0 * g.G / (4.0 * m->cp * m->cp);
  return DI_OK;
}

void di_hertz_trace(double xh, double yh, double *s, double *gx, double *gy)
{
  double complex z = yh + I * xh;
  double complex w = csqrt(1.0 + z * z); /* principal branch: Re w >= 0 on Re z >= 0 */
  double complex f = w - z, fp = z / w - 1.0;
  if (s) *s = -2.0 * creal(f);
  /* d/dy^ Re f = Re f', d/dx^ Re f = Re(i f') = -Im f' */
  if (gy) *gy = -2.0 * creal(fp);
  if (gx) *gx = 2.0 * cimag(fp);
}

double di_hertz_trace_a5b(double xh, double yh)
{
  double r2 = xh * xh + yh * yh, b = 1.0 - r2;
  double s2 = 0.5 * (-b + sqrt(b * b + 4.0 * yh * yh)); /* eq. (a8) */
  double s = sqrt(s2), q = sqrt(1.0 + s2), y2 = yh * yh;
  return 2.0 - s / q - s2 * s * xh * xh / (q * q * q * (s2 * s2 + y2)) - q * (s2 * s2 + 2.0 * y2) / (s * (s2 * s2 + y2));
}

void di_hertz_stress_a5(double xh, double yh, double *sxx, double *syy)
{
  double r2 = xh * xh + yh * yh, b = 1.0 - r2;
  double s2 = 0.5 * (-b + sqrt(b * b + 4.0 * yh * yh)); /* eq. (a8) */
  double s = sqrt(s2), q = sqrt(1.0 + s2), y2 = yh * yh;
  *sxx = yh * (2.0 - s / q - q / s - xh * xh * s2 * s / (q * q * q * (s2 * s2 + y2)));
  *syy = -yh * y2 * q / (s * (s2 * s2 + y2));
}

struct a10_par {
  double x, y;
};

static double a10_f(double t, void *vp)
{
  const struct a10_par *p = vp;
  /* xi = sin t: sqrt(1 - xi^2) dxi = cos^2 t dt, smooth on [-pi/2, pi/2] */
  double xi = sin(t), c = cos(t), d = p->x - xi;
  return c * c / (d * d + p->y * p->y);
}

int di_hertz_trace_a10(double xh, double yh, double *s, struct di_error *err)
{
  if (!(yh > 0)) return DI_FAIL(err, DI_EINVAL, "a10: need y^ > 0, got %g", yh);
  struct a10_par p = { xh, yh };
  gsl_function fn = { a10_f, &p };
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(2000);
  if (!w) return DI_FAIL(err, DI_ENOMEM, "a10: out of memory");
  double val, aerr;
  /* the kernel peaks at xi = x^ with width y^: give qagp the peak as a break point */
  double pts[3] = { -M_PI / 2, 0, M_PI / 2 };
  size_t np = 2;
  if (fabs(xh) < 1.0) {
    pts[1] = asin(xh);
    np = 3;
  }
  int st = np == 3 ? gsl_integration_qagp(&fn, pts, np, 0.0, 1e-12, 2000, w, &val, &aerr)
                   : gsl_integration_qags(&fn, -M_PI / 2, M_PI / 2, 0.0, 1e-12, 2000, w, &val, &aerr);
  gsl_integration_workspace_free(w);
  if (st && st != GSL_EROUND) return DI_FAIL(err, DI_ELIB, "a10: quadrature: %s", gsl_strerror(st));
  /* eq. (a10) with 1/a restored: sigma_ii = -(2 y p0/(pi a)) int sqrt(a^2 - xi^2)/((x-xi)^2 + y^2) dxi */
  *s = -2.0 * yh / M_PI * val;
  return DI_OK;
}

/* ---- domain ---- */
struct dom {
  double Rhat, c; /* disk centre (0, c) in units of a */
  int flat;
};

static void dom_init(struct dom *D, double Rhat, enum di_thermal_domain d)
{
  D->Rhat = Rhat;
  D->flat = d == DI_THERMAL_FLAT;
  /* flat: centre lowered so that the chord at y^ = 0 has half-width 1 (the contact) */
  D->c = D->flat ? sqrt(Rhat * Rhat - 1.0) : Rhat;
}

/* < 0 inside the disk (the cut y^ >= 0 is implicit on the mapped grid: u >= 0) */
static double dom_d(const struct dom *D, double x, double y)
{
  double dy = y - D->c;
  return (x * x + dy * dy - D->Rhat * D->Rhat) / D->Rhat;
}

struct mp_par {
  struct dom D;
  double w;
  gsl_root_fsolver *rs;
  int fail;
};

static double mp_d(double u, void *vp)
{
  const struct mp_par *p = vp;
  return dom_d(&p->D, cosh(u) * sin(p->w), sinh(u) * cos(p->w));
}

static double mp_root(struct mp_par *p, double a, double b)
{
  gsl_function fn = { mp_d, p };
  if (gsl_root_fsolver_set(p->rs, &fn, a, b)) {
    p->fail = 1;
    return 0.5 * (a + b);
  }
  double x = 0.5 * (a + b);
  for (int it = 0; it < 200; it++) {
    if (gsl_root_fsolver_iterate(p->rs)) {
      p->fail = 1;
      break;
    }
    x = gsl_root_fsolver_root(p->rs);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(p->rs), gsl_root_fsolver_x_upper(p->rs), 1e-15, 1e-15) == GSL_SUCCESS)
      break;
  }
  return x;
}

/* int_u 4 e^{-2u} du over the part of the ray w = const inside the disk = 2 sum (e^{-2u_in} - e^{-2u_out}) */
#define MP_NS 400
static double mp_w(double w, void *vp)
{
  struct mp_par *p = vp;
  p->w = w;
  double utop = asinh(2.0 * p->D.Rhat + 2.0); /* |zeta| >= sinh u > 2R^ + 2: outside */
  double sum = 0.0, uprev = 0.0, dprev = mp_d(0.0, p), uin = 0.0;
  int inside = dprev < 0;
  for (int j = 1; j <= MP_NS; j++) {
    double t = (double)j / MP_NS, u = utop * t * t, d = mp_d(u, p);
    if ((d < 0) != inside) {
      double ur = mp_root(p, uprev, u);
      if (inside) sum += exp(-2.0 * uin) - exp(-2.0 * ur);
      else uin = ur;
      inside = !inside;
    }
    uprev = u;
    dprev = d;
  }
  if (inside) sum += exp(-2.0 * uin) - exp(-2.0 * utop);
  return 2.0 * sum;
}

int di_thermal_g_mapped(double Rhat, enum di_thermal_domain d, double epsrel, struct di_thermal_g *g,
                        struct di_error *err)
{
  if (!(Rhat > 1.0) || !isfinite(Rhat)) return DI_FAIL(err, DI_EINVAL, "thermal: R/a must be > 1, got %g", Rhat);
  if (!(epsrel > 0)) return DI_FAIL(err, DI_EINVAL, "thermal: epsrel must be > 0");
  struct mp_par p = { .fail = 0 };
  dom_init(&p.D, Rhat, d);
  p.rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  if (!p.rs || !ws) {
    if (p.rs) gsl_root_fsolver_free(p.rs);
    if (ws) gsl_integration_workspace_free(ws);
    return DI_FAIL(err, DI_ENOMEM, "thermal: out of memory");
  }
  gsl_function fn = { mp_w, &p };
  double val, aerr;
  /* symmetric in w: 2 x [0, pi/2]; the integrand varies on a scale 1/R^ near w = pi/2 */
  double pts[3] = { 0.0, M_PI / 2 - fmin(0.5, 4.0 / Rhat), M_PI / 2 };
  int st = gsl_integration_qagp(&fn, pts, 3, 0.0, epsrel, 2000, ws, &val, &aerr);
  gsl_integration_workspace_free(ws);
  gsl_root_fsolver_free(p.rs);
  if (st && st != GSL_EROUND) return DI_FAIL(err, DI_ELIB, "thermal: mapped quadrature: %s", gsl_strerror(st));
  if (p.fail) return DI_FAIL(err, DI_ELIB, "thermal: boundary root finding failed");
  g->G = 2.0 * val;
  g->G_err = 2.0 * aerr;
  g->G_strip = NAN;
  g->G_outer = NAN;
  return DI_OK;
}

/* ---- direct route in (x^, y^) ---- */
struct dr_par {
  struct dom D;
  double x, epsrel;
  gsl_integration_workspace *wi;
  int fail;
};

static double dr_fy(double y, void *vp)
{
  const struct dr_par *p = vp;
  double gx, gy;
  di_hertz_trace(p->x, y, NULL, &gx, &gy);
  double v = gx * gx + gy * gy;
  return isfinite(v) ? v : 0.0; /* only at the edge point itself (measure zero) */
}

static void dr_ylim(const struct dom *D, double x, double *lo, double *hi)
{
  double q2 = D->Rhat * D->Rhat - x * x, q = q2 > 0 ? sqrt(q2) : 0.0;
  *lo = fmax(0.0, D->c - q);
  *hi = D->c + q;
}

static double dr_fx(double x, void *vp)
{
  struct dr_par *p = vp;
  p->x = x;
  double lo, hi;
  dr_ylim(&p->D, x, &lo, &hi);
  if (!(hi > lo)) return 0.0;
  /* the integrand peaks within |x^ - 1| of y^ = 0 near the edge and decays like r^-4: break points */
  double e = fabs(x - 1.0), pts[5];
  size_t n = 0;
  pts[n++] = lo;
  double cand[3] = { lo + fmax(e, 1e-12), lo + 2.0, lo + 20.0 };
  for (int k = 0; k < 3; k++)
    if (cand[k] < hi && cand[k] > pts[n - 1]) pts[n++] = cand[k];
  pts[n++] = hi;
  gsl_function fn = { dr_fy, p };
  double val, aerr;
  int st = gsl_integration_qagp(&fn, pts, n, 0.0, 0.1 * p->epsrel, 2000, p->wi, &val, &aerr);
  if (st && st != GSL_EROUND) p->fail = st;
  return val;
}

int di_thermal_g_direct(double Rhat, enum di_thermal_domain d, double epsrel, struct di_thermal_g *g,
                        struct di_error *err)
{
  if (!(Rhat > 1.0) || !isfinite(Rhat)) return DI_FAIL(err, DI_EINVAL, "thermal: R/a must be > 1, got %g", Rhat);
  if (!(epsrel > 0)) return DI_FAIL(err, DI_EINVAL, "thermal: epsrel must be > 0");
  struct dr_par p = { .epsrel = epsrel, .fail = 0 };
  dom_init(&p.D, Rhat, d);
  p.wi = gsl_integration_workspace_alloc(2000);
  gsl_integration_workspace *wo = gsl_integration_workspace_alloc(2000);
  if (!p.wi || !wo) {
    if (p.wi) gsl_integration_workspace_free(p.wi);
    if (wo) gsl_integration_workspace_free(wo);
    return DI_FAIL(err, DI_ENOMEM, "thermal: out of memory");
  }
  gsl_function fn = { dr_fx, &p };
  double s1, e1, s2, e2;
  /* x^ in [0, 1] (strip) and [1, R^] (outer), times 2 by symmetry; log singularity at x^ = 1 */
  int st = gsl_integration_qags(&fn, 0.0, 1.0, 0.0, epsrel, 2000, wo, &s1, &e1);
  if (!st || st == GSL_EROUND) {
    double pts[4] = { 1.0, 3.0, fmax(3.5, 0.5 * Rhat), Rhat };
    size_t n = Rhat > 4.0 ? 4 : 2;
    if (n == 2) pts[1] = Rhat;
    st = gsl_integration_qagp(&fn, pts, n, 0.0, epsrel, 2000, wo, &s2, &e2);
  }
  gsl_integration_workspace_free(wo);
  gsl_integration_workspace_free(p.wi);
  if (st && st != GSL_EROUND) return DI_FAIL(err, DI_ELIB, "thermal: direct quadrature: %s", gsl_strerror(st));
  if (p.fail) return DI_FAIL(err, DI_ELIB, "thermal: inner quadrature: %s", gsl_strerror(p.fail));
  g->G_strip = 2.0 * s1;
  g->G_outer = 2.0 * s2;
  g->G = g->G_strip + g->G_outer;
  g->G_err = 2.0 * (e1 + e2);
  return DI_OK;
}

double di_thermal_a14(double Rhat)
{
  return 2.0 + 4.0 * Rhat * (1.0 - sqrt(1.0 + 1.0 / (4.0 * Rhat * Rhat))) - atan(2.0 * Rhat);
}

double di_thermal_g_estimate(double Rhat)
{
  /* inner (a12) with the correct factor: (grad^ sigma^)^2 = 4 (1 - y^/sqrt(1+y^2))^2 on |x^| < 1,
   * y^ in [0, 2R^]: 4 * 2 * (a14). Outer (a13): 1/r^4 over the region of (a17)-(a18) on both sides
   * (the paper integrates x^ > 0 only): 2 I, I = int [cos^2/2 - 1/(8 R^2 sin^2)] dtheta. */
  double tmin = 1.0 / (2.0 * Rhat), tmax = atan(2.0 * Rhat);
  double i1 = 0.25 * ((tmax + sin(tmax) * cos(tmax)) - (tmin + sin(tmin) * cos(tmin)));
  double i2 = (1.0 / tan(tmin) - 1.0 / tan(tmax)) / (8.0 * Rhat * Rhat);
  return 8.0 * di_thermal_a14(Rhat) + 2.0 * (i1 - i2);
}
