/* Quasi-static impact equations: 2D eq. (2d-quasi) in README units and 3D eq. (oppenheim),
 * integrated with GSL odeiv2 (rk8pd, tight tolerances) and an event locator for the end of
 * contact; the elastic 2D contact time by an independent energy quadrature. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_expint.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>

#include "diskimpact/theory.h"

void di_qs_default(struct di_qs_opts *o)
{
  o->A = 0.0;
  o->k = 1.0;
  o->end = DI_QS_END_FORCE;
  o->epsabs = 1e-14;
  o->epsrel = 1e-12;
  o->t_max = 1e5;
  o->law = NULL;
}

struct qs_par {
  int dim;
  double A, k;
  const struct di_hertz *law;
};

/* eq. (2d-quasi) with M = 1, pi Y = 1, R = 1: h'' = -(h + A h')/ln(4/h).  h = 0: ln -> inf, the
 * force is 0 (continuous, not differentiable: the adaptive step resolves it). */
static int qs_rhs(double t, const double y[], double f[], void *params)
{
  const struct qs_par *p = params;
  const double h = y[0], hd = y[1];
  f[0] = hd;
  if (h <= 0) {
    f[1] = 0.0;
  } else if (p->dim == 2) {
    f[1] = -(h + p->A * hd) / (p->law ? di_hertz_leff(p->law, h) : log(4.0 / h));
  } else {
    /* eq. (oppenheim): h'' = -k (h^{3/2} + A sqrt(h) h') = -k sqrt(h) (h + A h') */
    f[1] = -p->k * sqrt(h) * (h + p->A * hd);
  }
  return GSL_SUCCESS;
}

/* Event functions, + during contact, crossing to <= 0 at its end. */
static double ev_end(const double y[], const struct qs_par *p, enum di_qs_end end)
{
  return end == DI_QS_END_H0 ? y[0] : y[0] + p->A * y[1];  /* force = 0 <=> h + A h' = 0 */
}

struct locate {
  gsl_odeiv2_step *step;
  gsl_odeiv2_system *sys;
  const struct qs_par *p;
  double t0, y0[2], y[2];
  int which;  /* 0: h' (turning point), 1: end of contact */
  enum di_qs_end end;
};

static double loc_f(double dt, void *vp)
{
  struct locate *L = vp;
  double yerr[2];
  L->y[0] = L->y0[0];
  L->y[1] = L->y0[1];
  if (dt > 0) {
    gsl_odeiv2_step_reset(L->step);
    gsl_odeiv2_step_apply(L->step, L->t0, dt, L->y, yerr, NULL, NULL, L->sys);
  }
  return L->which == 0 ? L->y[1] : ev_end(L->y, L->p, L->end);
}

/* One rk8pd step from (t0, y0) of length dt* with g(dt*) = 0, dt* in [0, dt]; Brent. */
static int locate_event(struct locate *L, double dt, double *dts)
{
  gsl_function fn = { loc_f, L };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return GSL_ENOMEM;
  int st = gsl_root_fsolver_set(s, &fn, 0.0, dt);
  double x = dt;
  for (int it = 0; st == GSL_SUCCESS && it < 200; it++) {
    if ((st = gsl_root_fsolver_iterate(s))) break;
    x = gsl_root_fsolver_root(s);
    st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                1e-16 * (1.0 + L->t0), 1e-15);
    if (st == GSL_SUCCESS) break;
    if (st == GSL_CONTINUE) st = GSL_SUCCESS;
  }
  gsl_root_fsolver_free(s);
  *dts = x;
  loc_f(x, L);
  return st;
}

static int qs_check(int dim, double v, const struct di_qs_opts *o, const char *who, struct di_error *err)
{
  if (!(v > 0) || !isfinite(v)) return DI_FAIL(err, DI_EINVAL, "%s: impact speed must be > 0, got %g", who, v);
  if (dim == 2 && !(v < 1.0)) return DI_FAIL(err, DI_EINVAL, "%s: v = %g c is outside the quasi-static range 0 < v < 1", who, v);
  if (!(o->A >= 0) || !isfinite(o->A)) return DI_FAIL(err, DI_EINVAL, "%s: A must be >= 0, got %g", who, o->A);
  if (dim == 3 && !(o->k > 0)) return DI_FAIL(err, DI_EINVAL, "%s: k_h must be > 0, got %g", who, o->k);
  return DI_OK;
}

static int qs_run(int dim, double v, const struct di_qs_opts *o, struct di_qs_result *r,
                  struct di_error *err)
{
  const char *who = dim == 2 ? "quasistatic" : "quasistatic3d";
  int rc = qs_check(dim, v, o, who, err);
  if (rc) return rc;
  struct qs_par p = { dim, o->A, o->k, o->law };
  gsl_odeiv2_system sys = { qs_rhs, NULL, 2, &p };
  gsl_odeiv2_step *step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_step *lstep = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 2);
  gsl_odeiv2_control *ctl = gsl_odeiv2_control_standard_new(o->epsabs, o->epsrel, 1.0, 0.0);
  gsl_odeiv2_evolve *ev = gsl_odeiv2_evolve_alloc(2);
  rc = DI_OK;
  if (!step || !lstep || !ctl || !ev) {
    rc = DI_FAIL(err, DI_ENOMEM, "%s: out of memory", who);
    goto out;
  }
  /* time scale of the contact: 2D ~ pi sqrt(ln 4/v); 3D ~ 3 (v k^2)^{-1/5} */
  double tsc = dim == 2 ? 1.0 : pow(v * o->k * o->k, -0.2);
  double t = 0.0, y[2] = { 0.0, v }, dt = 1e-9 * tsc;
  r->h_max = 0.0;
  r->t_hmax = 0.0;
  r->steps = 0;
  int turned = 0;
  struct locate L = { lstep, &sys, &p, 0, { 0, 0 }, { 0, 0 }, 0, o->end };
  for (;;) {
    double tp = t, yp[2] = { y[0], y[1] };
    int st = gsl_odeiv2_evolve_apply(ev, ctl, step, &sys, &t, o->t_max, &dt, y);
    if (st != GSL_SUCCESS) {
      rc = DI_FAIL(err, DI_ELIB, "%s: odeiv2 failed at t = %g: %s", who, t, gsl_strerror(st));
      goto out;
    }
    r->steps++;
    if (!isfinite(y[0]) || !isfinite(y[1])) {
      rc = DI_FAIL(err, DI_ENUMERIC, "%s: non-finite state at t = %g", who, t);
      goto out;
    }
    L.t0 = tp;
    L.y0[0] = yp[0];
    L.y0[1] = yp[1];
    double dts;
    if (!turned && y[1] <= 0) {
      L.which = 0;
      if (locate_event(&L, t - tp, &dts) != GSL_SUCCESS) {
        rc = DI_FAIL(err, DI_ELIB, "%s: could not locate the turning point near t = %g", who, t);
        goto out;
      }
      r->h_max = L.y[0];
      r->t_hmax = tp + dts;
      turned = 1;
    }
    /* The end events can only happen after h > 0 (h = 0 at t = 0). */
    if (ev_end(y, &p, o->end) <= 0 && r->steps > 1) {
      L.which = 1;
      if (ev_end(yp, &p, o->end) <= 0) { /* already at the end at the step's start */
        dts = 0.0;
        L.y[0] = yp[0];
        L.y[1] = yp[1];
      } else if (locate_event(&L, t - tp, &dts) != GSL_SUCCESS) {
        rc = DI_FAIL(err, DI_ELIB, "%s: could not locate the end of contact near t = %g", who, t);
        goto out;
      }
      r->tau = tp + dts;
      r->e = -L.y[1] / v;
      break;
    }
    if (t >= o->t_max) {
      rc = DI_FAIL(err, DI_ENUMERIC, "%s: contact did not end before t_max = %g (A = %g too large for criterion '%s'?)",
                   who, o->t_max, o->A, o->end == DI_QS_END_H0 ? "h0" : "force");
      goto out;
    }
  }
out:
  if (ev) gsl_odeiv2_evolve_free(ev);
  if (ctl) gsl_odeiv2_control_free(ctl);
  if (step) gsl_odeiv2_step_free(step);
  if (lstep) gsl_odeiv2_step_free(lstep);
  return rc;
}

int di_qs2d_run(double v, const struct di_qs_opts *o, struct di_qs_result *r, struct di_error *err)
{
  return qs_run(2, v, o, r, err);
}

int di_qs3d_run(double v, const struct di_qs_opts *o, struct di_qs_result *r, struct di_error *err)
{
  return qs_run(3, v, o, r, err);
}

/* U(h) = int_0^h x/ln(4/x) dx; with x = 4 e^{-t}: 16 int_L^inf e^{-2t}/t dt = 16 E1(2L), L = ln(4/h). */
double di_qs2d_potential(double h)
{
  if (!(h > 0)) return 0.0;
  if (!(h < 4.0)) return INFINITY;
  double x = 2.0 * log(4.0 / h);
  if (x > 700.0) return h * h / (2.0 * log(4.0 / h)); /* E1(x) ~ e^{-x}/x (1 - 1/x + ...): avoid underflow */
  return 16.0 * gsl_sf_expint_E1(x);
}

struct tq_par {
  double hs, Us;
};

static double f_force(double x) { return x > 0 ? x / log(4.0 / x) : 0.0; }

/* U(h*) - U(h), h = h*(1 - s^2), without cancellation for small s. */
static double dU(const struct tq_par *q, double s)
{
  double w = s * s;
  if (w <= 0.5) {
    /* h* int_0^{w} f(h*(1-t)) dt on [h* / 2, h*] where f is smooth: 20-point Gauss-Legendre */
    static const double xg[10] = { 0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                                   0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                                   0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                                   0.9931285991850949 };
    static const double wg[10] = { 0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                                   0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                                   0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                                   0.0176140071391521 };
    double sum = 0.0, half = 0.5 * w;
    for (int i = 0; i < 10; i++)
      sum += wg[i] * (f_force(q->hs * (1.0 - (half + half * xg[i]))) + f_force(q->hs * (1.0 - (half - half * xg[i]))));
    return q->hs * half * sum;
  }
  return q->Us - di_qs2d_potential(q->hs * (1.0 - w));
}

static double tq_integrand(double s, void *vp)
{
  const struct tq_par *q = vp;
  if (s <= 0) {
    /* limit s -> 0: dU ~ h* f(h*) s^2 */
    return 1.0 / sqrt(2.0 * q->hs * f_force(q->hs));
  }
  return s / sqrt(2.0 * dU(q, s));
}

static double ustar_f(double lh, void *vp)
{
  double v2h = *(double *)vp;
  return di_qs2d_potential(exp(lh)) - v2h;
}

int di_qs2d_tau_quad(double v, double *tau, double *h_star, struct di_error *err)
{
  if (!(v > 0 && v < 1)) return DI_FAIL(err, DI_EINVAL, "contact time: need 0 < v < 1, got %g", v);
  double v2h = 0.5 * v * v;
  /* h*: U(h*) = v^2/2, Brent in ln h on (ln(v^2 * 1e-3), ln 3.99): U(h) ~ h^2/(2 ln(4/h)) */
  gsl_function fn = { ustar_f, &v2h };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return DI_FAIL(err, DI_ENOMEM, "contact time: out of memory");
  double lo = log(v * 1e-3), hi = log(3.99), x = 0;
  int st = gsl_root_fsolver_set(s, &fn, lo, hi);
  for (int it = 0; st == GSL_SUCCESS && it < 300; it++) {
    if ((st = gsl_root_fsolver_iterate(s))) break;
    x = gsl_root_fsolver_root(s);
    st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-16, 1e-16);
    if (st == GSL_SUCCESS) break;
    if (st == GSL_CONTINUE) st = GSL_SUCCESS;
  }
  gsl_root_fsolver_free(s);
  if (st != GSL_SUCCESS) return DI_FAIL(err, DI_ELIB, "contact time: h* root failed: %s", gsl_strerror(st));
  struct tq_par q = { exp(x), 0 };
  q.Us = di_qs2d_potential(q.hs);
  /* tau = 2 int_0^{h*} dh/sqrt(v^2 - 2U) = 4 h* int_0^1 s ds / sqrt(2 (U(h*) - U(h*(1-s^2)))) */
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  if (!w) return DI_FAIL(err, DI_ENOMEM, "contact time: out of memory");
  gsl_function g = { tq_integrand, &q };
  double val, aerr;
  st = gsl_integration_qags(&g, 0.0, 1.0, 0.0, 1e-13, 1000, w, &val, &aerr);
  gsl_integration_workspace_free(w);
  if (st && st != GSL_EROUND) return DI_FAIL(err, DI_ELIB, "contact time: qags: %s", gsl_strerror(st));
  *tau = 4.0 * q.hs * val;
  if (h_star) *h_star = q.hs;
  return DI_OK;
}

/* Hertz for spheres: F = (4/3) E* sqrt(R_eff) h^{3/2}, m_eff h'' = -F (Johnson 1985 §4.2).
 * Two identical spheres: 1/E* = 2(1-s^2)/Y0, R_eff = R/2, m_eff = M0/2 ->
 *   k = 2 sqrt(2R) Y0/(3(1-s^2) M0), i.e. eq. (3) holds with M0 the REDUCED mass (M/2).
 * Sphere on a rigid wall: E* = Y0/(1-s^2), R_eff = R, m_eff = M0 -> k = 4 sqrt(R) Y0/(3(1-s^2) M0). */
double di_kh_3d(enum di_kh_geometry g, double R, double Y0, double sigma, double M0)
{
  if (g == DI_KH_SPHERE_WALL) return 4.0 * sqrt(R) * Y0 / (3.0 * (1.0 - sigma * sigma) * M0);
  return 2.0 * sqrt(2.0 * R) * Y0 / (3.0 * (1.0 - sigma * sigma) * M0);
}

/* First order in A: Delta E/m = int k A sqrt(h) h'^2 dt along the elastic orbit
 * = 2 k A v h_max^{3/2} (2/5) B(3/5, 3/2), h_max = (5 v^2/(4k))^{2/5}; 1 - e = Delta E/v^2. */
double di_qs3d_c1(void)
{
  return sqrt(M_PI) * gsl_sf_gamma(0.6) / (pow(2.0, 0.2) * pow(5.0, 0.4) * gsl_sf_gamma(2.1));
}

/* ---- quasi-static curve, eq. (2d-quasi) in README units ---- */

/* The curve integrates qs_rhs above (dim 2); the force is the same expression. */
static double qs_leff(const struct di_hertz *law, double h) { return law ? di_hertz_leff(law, h) : log(4.0 / h); }

int di_qs2d_curve(double v, double e_target, int n, double *A_out, double *h, double *F, struct di_error *err)
{
  return di_qs2d_curve_law(v, e_target, n, NULL, A_out, h, F, err);
}

int di_qs2d_curve_law(double v, double e_target, int n, const struct di_hertz *law, double *A_out, double *h, double *F,
                      struct di_error *err)
{
  if (!(v > 0.0 && v < 1.0) || n < 2 || !(e_target > 0.0))
    return DI_FAIL(err, DI_EINVAL, "quasi-static curve: need 0 < v < 1, e > 0 and n >= 2 (got v = %g, e = %g, n = %d)",
                   v, e_target, n);
  struct di_qs_opts qo;
  di_qs_default(&qo);
  qo.law = law;
  struct di_qs_result qr;
  double A = 0.0;
  if (e_target < 1.0) {
    /* e(A) decreases with A: bisection in ln A on [1e-16, 1e3] */
    double lo = log(1e-16), hi = log(1e3);
    qo.A = exp(hi);
    int rc = di_qs2d_run(v, &qo, &qr, err);
    if (rc) return rc;
    if (qr.e > e_target)
      return DI_FAIL(err, DI_EINVAL, "quasi-static curve: e = %g is below the largest reachable e(A = 1e3) = %g", e_target, qr.e);
    for (int it = 0; it < 80; it++) {
      double mid = 0.5 * (lo + hi);
      qo.A = exp(mid);
      if ((rc = di_qs2d_run(v, &qo, &qr, err))) return rc;
      if (qr.e > e_target) lo = mid; else hi = mid;
    }
    A = exp(0.5 * (lo + hi));
  }
  qo.A = A;
  int rc = di_qs2d_run(v, &qo, &qr, err);
  if (rc) return rc;
  struct qs_par par = { 2, A, 0.0, law };
  gsl_odeiv2_system sys = { qs_rhs, NULL, 2, &par };
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-9, 1e-14, 1e-12);
  if (!d) return DI_FAIL(err, DI_ENOMEM, "quasi-static curve: out of memory");
  double t = 0.0, y[2] = { 0.0, v };
  h[0] = 0.0;
  F[0] = 0.0;
  for (int i = 1; i < n; i++) {
    double ti = qr.tau * i / (n - 1);
    int s = gsl_odeiv2_driver_apply(d, &t, ti, y);
    if (s != GSL_SUCCESS) {
      gsl_odeiv2_driver_free(d);
      return DI_FAIL(err, DI_ELIB, "quasi-static curve: GSL odeiv2 failed (%s) at t = %g", gsl_strerror(s), t);
    }
    h[i] = y[0];
    F[i] = y[0] > 0.0 ? (y[0] + A * y[1]) / qs_leff(law, y[0]) : 0.0;
  }
  gsl_odeiv2_driver_free(d);
  if (A_out) *A_out = A;
  return DI_OK;
}
