/* Free-vibration modes of a traction-free elastic disk (plane elastodynamics,
 * 2D Lame constants), docs/modal.md; the derivation is in docs/modal.md.
 *
 * Units R = 1, c = sqrt(Y/rho) = 1.  x = k_l R is the root variable; the
 * shear wavenumber is q R = x c_l/c_t = x sqrt(2/(1 - sigma)).
 *
 * Potentials Phi = A J_n(k r) cos(n phi), Psi = B J_n(q r) sin(n phi), with
 * u = grad Phi + curl(Psi e_z):
 *   u_r   =  A k J_n'(k r) + B (n/r) J_n(q r)        (x cos n phi)
 *   u_phi = -A (n/r) J_n(k r) - B q J_n'(q r)        (x sin n phi)
 * Free rim, divided by mu (lambda/mu = 2 sigma/(1 - sigma)), at r = R = 1, eq. (bc):
 *   sigma_rr/mu   = A [-(lambda/mu) k^2 J_n(k) - 2 (k J_n'(k) + (k^2 - n^2) J_n(k))]
 *                 + B [2 n (q J_n'(q) - J_n(q))]
 *   sigma_rphi/mu = A [2 n (J_n(k) - k J_n'(k))]
 *                 + B [2 q J_n'(q) + (q^2 - 2 n^2) J_n(q)]
 * (Bessel's equation removed J_n''.)  The frequency equation is det = 0; each
 * column depends on one argument only, so dividing column 1 by
 * env(k) = (1 + k^2 + n^2) sqrt(J_n(k)^2 + J_n'(k)^2) (> 0: J_n and J_n' have
 * no common zero for x > 0) and column 2 by env(q) gives an O(1) function
 * with the same zeros and no poles (eq. freq).  For n = 0 the matrix is
 * diagonal: breathing (sigma_rr = 0, B = 0) and torsion (J_2(q) = 0, A = 0). */
#include "diskimpact/modal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

double di_modal_cl(double sigma) { return 1.0 / sqrt(1.0 - sigma * sigma); }

/* c_l / c_t = sqrt(2 / (1 - sigma)). */
static double ratio_lt(double sigma) { return sqrt(2.0 / (1.0 - sigma)); }

/* J_{n-1}, J_n, J_{n+1} at x, with J_{-1} = -J_1. Returns 0 or a GSL status. */
static int bessel3(int n, double x, double *jm, double *j0, double *jp)
{
  gsl_sf_result r;
  int st = 0;
  st |= gsl_sf_bessel_Jn_e(n, x, &r);
  *j0 = r.val;
  st |= gsl_sf_bessel_Jn_e(n + 1, x, &r);
  *jp = r.val;
  if (n == 0) *jm = -*jp;
  else {
    st |= gsl_sf_bessel_Jn_e(n - 1, x, &r);
    *jm = r.val;
  }
  return st;
}

/* Boundary matrix (eq. bc) from J_{n-1}, J_n, J_{n+1} at k and at q. */
static void bc_matrix(int n, double k, double q, double lm, const double jk[3], const double jq[3], double m[4])
{
  const double Jk = jk[1], Jkp = 0.5 * (jk[0] - jk[2]);   /* J_n' = (J_{n-1} - J_{n+1})/2 */
  const double Jq = jq[1], Jqp = 0.5 * (jq[0] - jq[2]);
  const double nn = (double)n * n;
  m[0] = -lm * k * k * Jk - 2.0 * (k * Jkp + (k * k - nn) * Jk);
  m[1] = 2.0 * n * (q * Jqp - Jq);
  m[2] = 2.0 * n * (Jk - k * Jkp);
  m[3] = 2.0 * q * Jqp + (q * q - 2.0 * nn) * Jq;
}

static double envelope(int n, double x, const double j[3])
{
  double jp = 0.5 * (j[0] - j[2]);
  return (1.0 + x * x + (double)n * n) * sqrt(j[1] * j[1] + jp * jp);
}

/* Scaled frequency function from Bessel values (eq. freq). */
static double freqfun_j(int n, double x, double sigma, const double jk[3], const double jq[3])
{
  const double q = x * ratio_lt(sigma), lm = 2.0 * sigma / (1.0 - sigma);
  double m[4];
  bc_matrix(n, x, q, lm, jk, jq, m);
  const double ek = envelope(n, x, jk);
  if (n == 0) return m[0] / ek;   /* breathing: sigma_rr = 0 alone */
  const double eq = envelope(n, q, jq);
  return (m[0] * m[3] - m[1] * m[2]) / (ek * eq);
}

double di_mode_freqfun(int n, double x, double sigma)
{
  double jk[3], jq[3];
  bessel3(n, x, &jk[0], &jk[1], &jk[2]);
  bessel3(n, x * ratio_lt(sigma), &jq[0], &jq[1], &jq[2]);
  return freqfun_j(n, x, sigma, jk, jq);
}

/* n = 0 torsion: sigma_rphi = mu B q^2 J_2(q) ... = 0  <=>  J_2(q) = 0 (q > 0). */
static double torsion_fun(double x, double sigma)
{
  double q = x * ratio_lt(sigma);
  return gsl_sf_bessel_Jn(2, q) * sqrt(q);
}

/* Lowest grid point per n: every root lies above it (the lowest root of order
 * n is a Rayleigh-like rim wave, k_l R ~ 0.53 n; for n <= 3 it is > 1.3). */
static double x_lo(int n) { return 0.1 + 0.25 * n; }

int di_mode_count_grid(int n, double kmax, double sigma, double xl, double dx)
{
  int count = 0;
  double fa = di_mode_freqfun(n, xl, sigma);
  for (double xa = xl; xa < kmax;) {
    double xb = fmin(xa + dx, kmax);
    double fb = di_mode_freqfun(n, xb, sigma);
    if (isfinite(fa) && isfinite(fb) && ((fa < 0) != (fb < 0))) count++;
    xa = xb;
    fa = fb;
  }
  return count;
}

struct fparams { int n; double sigma; int torsion; };

static double root_fn(double x, void *p)
{
  const struct fparams *fp = p;
  return fp->torsion ? torsion_fun(x, fp->sigma) : di_mode_freqfun(fp->n, x, fp->sigma);
}

/* Brent on [a, b] with a sign change. */
static int polish(gsl_root_fsolver *s, struct fparams *fp, double a, double b, double *root)
{
  gsl_function F = { root_fn, fp };
  int st = gsl_root_fsolver_set(s, &F, a, b);
  if (st) return st;
  for (int it = 0; it < 200; it++) {
    st = gsl_root_fsolver_iterate(s);
    if (st) return st;
    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(lo, hi, 0.0, 4e-16) == GSL_SUCCESS) {
      *root = gsl_root_fsolver_root(s);
      return 0;
    }
  }
  return GSL_EMAXITER;
}

/* Lommel integral I_m(a, b) = int_0^1 J_m(a r) J_m(b r) r dr, m >= 0 (J_{-1} handled by the caller). */
static double lommel(int m, double a, double b)
{
  double jam = m == 0 ? -gsl_sf_bessel_J1(a) : gsl_sf_bessel_Jn(m - 1, a);
  double ja = gsl_sf_bessel_Jn(m, a);
  if (fabs(a - b) < 1e-12 * fabs(a)) {
    double jap = gsl_sf_bessel_Jn(m + 1, a);
    return 0.5 * (ja * ja - jam * jap);
  }
  double jbm = m == 0 ? -gsl_sf_bessel_J1(b) : gsl_sf_bessel_Jn(m - 1, b);
  double jb = gsl_sf_bessel_Jn(m, b);
  return (b * jbm * ja - a * jam * jb) / (a * a - b * b);
}

/* int_0^1 (u_r^2 + u_phi^2) r dr for amplitudes (A, B), exact (docs/modal.md):
 * k^2 J_n'^2 + (n J_n/r)^2 = (k^2/2)(J_{n-1}^2 + J_{n+1}^2) and the cross term
 * 2 A B k q [J_{n-1}(kr) J_{n-1}(qr) - J_{n+1}(kr) J_{n+1}(qr)] / 2 reduce
 * everything to Lommel integrals of orders |n-1| and n+1 (J_{-1} = -J_1
 * enters only squared or in products of two). */
static double norm2_radial(int n, double k, double q, double A, double B)
{
  const int mm = abs(n - 1), mp = n + 1;
  double s = 0.0;
  if (A != 0.0) s += 0.5 * A * A * k * k * (lommel(mm, k, k) + lommel(mp, k, k));
  if (B != 0.0) s += 0.5 * B * B * q * q * (lommel(mm, q, q) + lommel(mp, q, q));
  if (A != 0.0 && B != 0.0) s += A * B * k * q * (lommel(mm, k, q) - lommel(mp, k, q));
  return s;
}

void di_mode_shape(const struct di_mode *md, double sigma, double r, double *ur, double *uphi)
{
  const int n = md->n;
  const double k = md->kR, q = md->kR * ratio_lt(sigma);
  double jk[3], jq[3];
  bessel3(n, k * r, &jk[0], &jk[1], &jk[2]);
  bessel3(n, q * r, &jq[0], &jq[1], &jq[2]);
  const double Jkp = 0.5 * (jk[0] - jk[2]), Jqp = 0.5 * (jq[0] - jq[2]);
  /* n J_n(x r)/r = x (J_{n-1} + J_{n+1})/2: regular at r = 0 */
  const double nJk_r = 0.5 * k * (jk[0] + jk[2]), nJq_r = 0.5 * q * (jq[0] + jq[2]);
  if (n == 0) {
    *ur = md->A * k * Jkp;
    *uphi = -md->B * q * Jqp;
    return;
  }
  *ur = md->A * k * Jkp + md->B * nJq_r;
  *uphi = -md->A * nJk_r - md->B * q * Jqp;
}

/* Fill amplitudes and rim values of a root. */
static int mode_fill(struct di_mode *md, double sigma)
{
  const int n = md->n;
  const double k = md->kR, q = k * ratio_lt(sigma), lm = 2.0 * sigma / (1.0 - sigma);
  double A, B;
  if (md->parity == DI_MODE_TORSION) { A = 0.0; B = 1.0; }
  else if (n == 0) { A = 1.0; B = 0.0; }
  else {
    double jk[3], jq[3], m[4];
    bessel3(n, k, &jk[0], &jk[1], &jk[2]);
    bessel3(n, q, &jq[0], &jq[1], &jq[2]);
    bc_matrix(n, k, q, lm, jk, jq, m);
    /* null vector from the row with the larger norm (the other is ~0 times it) */
    if (hypot(m[0], m[1]) >= hypot(m[2], m[3])) { A = m[1]; B = -m[0]; }
    else { A = m[3]; B = -m[2]; }
  }
  /* rho int |w|^2 dA = M: radial integral = 1 (n >= 1, cos^2 averages to 1/2) or 1/2 (n = 0) */
  double target = n == 0 ? 0.5 : 1.0;
  double s = norm2_radial(n, k, q, A, B);
  if (!(s > 0.0) || !isfinite(s)) return -1;
  double f = sqrt(target / s);
  md->A = A * f;
  md->B = B * f;
  double ur, up;
  di_mode_shape(md, sigma, 1.0, &ur, &up);
  /* sign convention: C = u_r(R) >= 0 (torsion: S > 0) */
  if (ur < 0.0 || (md->parity == DI_MODE_TORSION && up < 0.0) || (ur == 0.0 && up < 0.0)) {
    md->A = -md->A;
    md->B = -md->B;
    ur = -ur;
    up = -up;
  }
  md->C = ur + 0.0;   /* + 0.0: no negative zeros in the tables */
  md->S = up + 0.0;
  return 0;
}

void di_modes_free(struct di_mode_table *t)
{
  if (!t) return;
  free(t->mode);
  free(t);
}

static int push_mode(struct di_mode_table *t, int *cap, const struct di_mode *md)
{
  if (t->count == *cap) {
    int nc = *cap ? 2 * *cap : 256;
    struct di_mode *nm = realloc(t->mode, sizeof *nm * (size_t)nc);
    if (!nm) return -1;
    t->mode = nm;
    *cap = nc;
  }
  t->mode[t->count++] = *md;
  return 0;
}

/* Grid of the scaled frequency function for all n at once (fgrid[n nx + i] at
 * x_i = i dx, clamped to kmax): one gsl_sf_bessel_Jn_array call per argument
 * (downward recurrence, stable). */
static void modes_grid(int nmax, double kmax, double sigma, double dx, int nx, double *fgrid, double *jk, double *jq)
{
  const double rq = ratio_lt(sigma);
  for (int i = 0; i < nx; i++) {
    double x = fmin(i * dx, kmax);
    if (i == 0) x = 0.5 * dx;
    int s1 = gsl_sf_bessel_Jn_array(0, nmax + 1, x, jk);
    int s2 = gsl_sf_bessel_Jn_array(0, nmax + 1, x * rq, jq);
    for (int n = 0; n <= nmax; n++) {
      double v = NAN;
      if (x >= x_lo(n) || i == nx - 1) {
        double ak[3] = { n ? jk[n - 1] : -jk[1], jk[n], jk[n + 1] };
        double aq[3] = { n ? jq[n - 1] : -jq[1], jq[n], jq[n + 1] };
        if ((s1 || s2) && (ak[1] == 0.0 || aq[1] == 0.0)) v = NAN;   /* underflow: below every root */
        else v = freqfun_j(n, x, sigma, ak, aq);
      }
      fgrid[(size_t)n * nx + i] = v;
    }
  }
}

/* Cos parity of order n (n = 0: breathing): sign changes of its grid row -> Brent. */
static int modes_cos_roots(struct di_mode_table *t, int *cap, gsl_root_fsolver *solver, int n, const double *f, int nx,
                           double dx, struct di_error *err)
{
  const double kmax = t->kmax, sigma = t->sigma;
  struct fparams fp = { n, sigma, 0 };
  int l = 0;
  double prev = -1.0;
  for (int i = 0; i + 1 < nx; i++) {
    double xa = i == 0 ? 0.5 * dx : i * dx, xb = fmin((i + 1) * dx, kmax);
    if (!isfinite(f[i]) || !isfinite(f[i + 1])) continue;
    if ((f[i] < 0) == (f[i + 1] < 0) && f[i + 1] != 0.0) continue;
    double root;
    if (f[i + 1] == 0.0) root = xb;
    else if (polish(solver, &fp, xa, xb, &root))
      return DI_FAIL(err, DI_ELIB, "root polishing failed for n = %d near k_l R = %g", n, xa);
    if (!(root > 0.0 && root <= kmax)) continue;
    struct di_mode md = { .n = n, .l = l, .parity = DI_MODE_COS, .kR = root, .omega = root * di_modal_cl(sigma) };
    if (mode_fill(&md, sigma)) return DI_FAIL(err, DI_ENUMERIC, "mode (n = %d, k_l R = %g) cannot be normalised", n, root);
    if (push_mode(t, cap, &md)) return DI_FAIL(err, DI_ENOMEM, "out of memory for the mode table");
    if (l > 0 && root - prev < t->min_gap) t->min_gap = root - prev;
    prev = root;
    l++;
  }
  return DI_OK;
}

/* n = 0 torsion (other parity): zeros of J_2(q), q > 0; q = 0 is the rigid rotation. */
static int modes_torsion_roots(struct di_mode_table *t, int *cap, gsl_root_fsolver *solver, int nx, double dx,
                               struct di_error *err)
{
  const double kmax = t->kmax, sigma = t->sigma;
  struct fparams fp = { 0, sigma, 1 };
  int l = 0;
  double fa = torsion_fun(0.5 * dx, sigma);
  for (int i = 0; i + 1 < nx; i++) {
    double xa = i == 0 ? 0.5 * dx : i * dx, xb = fmin((i + 1) * dx, kmax);
    double fb = torsion_fun(xb, sigma);
    if ((fa < 0) != (fb < 0)) {
      double root;
      if (polish(solver, &fp, xa, xb, &root)) return DI_FAIL(err, DI_ELIB, "root polishing failed (torsion)");
      struct di_mode md = { .n = 0, .l = l++, .parity = DI_MODE_TORSION, .kR = root, .omega = root * di_modal_cl(sigma) };
      if (mode_fill(&md, sigma) || push_mode(t, cap, &md)) return DI_FAIL(err, DI_ENOMEM, "torsional mode failed");
    }
    fa = fb;
  }
  return DI_OK;
}

int di_modes_build(int nmax, double kmax, double sigma, int with_torsion, double dx,
                   struct di_mode_table **out, struct di_error *err)
{
  *out = NULL;
  if (nmax < 0 || nmax > 2000) return DI_FAIL(err, DI_EINVAL, "nmax must be in [0, 2000], got %d", nmax);
  if (!(kmax > 0.0) || !isfinite(kmax) || kmax > 2000.0)
    return DI_FAIL(err, DI_EINVAL, "kmax must be in (0, 2000], got %g", kmax);
  if (!(sigma > -1.0 && sigma < 1.0)) return DI_FAIL(err, DI_EINVAL, "sigma must be in (-1, 1), got %g", sigma);
  if (dx <= 0.0) dx = 0.01;

  struct di_mode_table *t = calloc(1, sizeof *t);
  int nx = (int)ceil(kmax / dx) + 1;   /* grid x_i = i dx, last point clamped to kmax */
  double *fgrid = malloc(sizeof(double) * (size_t)nx * (size_t)(nmax + 1));
  double *jk = malloc(sizeof(double) * (size_t)(nmax + 2)), *jq = malloc(sizeof(double) * (size_t)(nmax + 2));
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int cap = 0, rc = DI_OK;
  if (!t || !fgrid || !jk || !jq || !solver) { rc = DI_FAIL(err, DI_ENOMEM, "out of memory for the mode table"); goto out; }
  t->sigma = sigma;
  t->nmax = nmax;
  t->kmax = kmax;
  t->min_gap = INFINITY;
  modes_grid(nmax, kmax, sigma, dx, nx, fgrid, jk, jq);
  for (int n = 0; n <= nmax && !rc; n++) rc = modes_cos_roots(t, &cap, solver, n, fgrid + (size_t)n * nx, nx, dx, err);
  if (!rc && with_torsion) rc = modes_torsion_roots(t, &cap, solver, nx, dx, err);
  if (rc) goto out;
  *out = t;
  t = NULL;
out:
  if (solver) gsl_root_fsolver_free(solver);
  free(fgrid);
  free(jk);
  free(jq);
  di_modes_free(t);
  return rc;
}
