/* Model B in 3D: the free-vibration modes of a traction-free elastic sphere
 * (src/sphere/modes.c), checked against routes that share no code with the
 * frequency equations: Rayleigh-Ritz on a polynomial basis with LAPACK
 * (src/sphere/ritz.c: no Bessel function, no boundary matrix), Lamb's closed
 * forms for l = 0 and the l = 1 torsional modes (trigonometric, coded here),
 * Lamb's printed numbers for lambda = mu, a point-by-point grid count,
 * orthonormality by quadrature over the ball, and the surface tractions of
 * the shapes by finite differences. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/sphere.h"
#include "test_util.h"

static const double SIGMAS[] = { 0.25, 0.3, -0.5, 0.45 };
#define NSIG 4

static const struct di_sphere_mode *find(const struct di_sphere_table *t, int family, int l, int n)
{
  for (int i = 0; i < t->count; i++)
    if (t->mode[i].family == family && t->mode[i].l == l && t->mode[i].n == n) return &t->mode[i];
  return NULL;
}

/* Ritz (nbasis 20) against the table: the 3 lowest of each (family, l <= 5). */
static void test_ritz(void)
{
  for (int is = 0; is < NSIG; is++) {
    struct di_sphere_table *t;
    struct di_error err = { 0 };
    if (di_sphere_modes_build(5, 16.0, SIGMAS[is], 0.0, &t, &err)) { test_true(0, err.msg); continue; }
    double worst = 0.0;
    int cmp = 0, missing = 0;
    for (int fam = 0; fam < 2; fam++)
      for (int l = fam; l <= 5; l++) {
        double w[3];
        int got = di_sphere_ritz(fam, l, SIGMAS[is], 20, 3, w, &err);
        for (int n = 0; n < got; n++) {
          const struct di_sphere_mode *m = find(t, fam, l, n);
          if (!m) { missing += w[n] < 16.0 - 1e-6; continue; }
          worst = fmax(worst, fabs(m->omega_ct - w[n]) / w[n]);
          cmp++;
        }
      }
    char what[160];
    snprintf(what, sizeof what, "sigma %g: %d frequencies (l <= 5, 3 per family) equal Ritz/LAPACK to 1e-8 (worst %.2e), none missing",
             SIGMAS[is], cmp, worst);
    test_true(cmp >= 30 && missing == 0 && worst < 1e-8, what);
    di_sphere_modes_free(t);
  }
}

/* Lamb's closed forms: breathing k cot k = 1 - K^2/4 (k = K c_t/c_l), i.e.
 * (4 - K^2) sin k - 4 k cos k = 0; torsional l = 1: j_2(K) = 0, i.e.
 * (3 - K^2) sin K - 3 K cos K = 0. */
struct cf { int which; double sigma; };
static double closed_form(double K, void *p)
{
  const struct cf *c = p;
  if (c->which == 1) return (3.0 - K * K) * sin(K) - 3.0 * K * cos(K);
  double k = K / di_sphere_ratio_lt(c->sigma);
  return (4.0 - K * K) * sin(k) - 4.0 * k * cos(k);
}

static double brent(struct cf *c, double a, double b)
{
  gsl_function F = { closed_form, c };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  double r = NAN;
  if (gsl_root_fsolver_set(s, &F, a, b) == 0)
    for (int it = 0; it < 200; it++) {
      gsl_root_fsolver_iterate(s);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-15) == GSL_SUCCESS) break;
    }
  r = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return r;
}

static void test_closed_forms(void)
{
  for (int is = 0; is < NSIG; is++) {
    struct di_sphere_table *t;
    struct di_error err = { 0 };
    if (di_sphere_modes_build(1, 30.0, SIGMAS[is], 0.0, &t, &err)) { test_true(0, err.msg); continue; }
    double worst = 0.0;
    int cmp = 0;
    for (int which = 0; which < 2; which++) {
      struct cf c = { which, SIGMAS[is] };
      double prev = closed_form(0.3, &c);
      int n = 0;
      for (double x = 0.3; x + 0.005 <= 30.0; x += 0.005) {   /* own scan of the closed form */
        double f = closed_form(x + 0.005, &c);
        if ((f < 0) != (prev < 0)) {
          const struct di_sphere_mode *m = find(t, which, which ? 1 : 0, n++);
          double r = brent(&c, x, x + 0.005);
          worst = m ? fmax(worst, fabs(m->omega_ct - r) / r) : INFINITY;
          cmp++;
        }
        prev = f;
      }
      int ntab = 0;
      for (int i = 0; i < t->count; i++) ntab += t->mode[i].family == which && t->mode[i].l == (which ? 1 : 0);
      char what[160];
      snprintf(what, sizeof what, "sigma %g: %s roots below 30 by Lamb's closed form: %d, table %d",
               SIGMAS[is], which ? "torsional l=1" : "breathing l=0", n, ntab);
      test_true(n == ntab && n >= 2, what);
    }
    char what[160];
    snprintf(what, sizeof what, "sigma %g: %d breathing + l=1 torsional roots equal the closed forms to 1e-12 (worst %.2e)",
             SIGMAS[is], cmp, worst);
    test_true(worst < 1e-12, what);
    di_sphere_modes_free(t);
  }
}

/* The classic numbers for lambda = mu (sigma = 1/4; Lamb 1882, in
 * omega R / c_t): gravest spheroidal l = 2 mode 2.640, breathing mode 4.440,
 * gravest torsional l = 2 mode 2.501 (sigma-free).  These are the 4-digit
 * figures commonly quoted from Lamb's paper (the paper itself could not be
 * retrieved here); Ritz above is the route that checks all digits. */
static void test_published(void)
{
  struct di_sphere_table *t;
  struct di_error err = { 0 };
  if (di_sphere_modes_build(2, 6.0, 0.25, 0.0, &t, &err)) { test_true(0, err.msg); return; }
  test_abs(find(t, 0, 2, 0)->omega_ct, 2.640, 6e-4, "Lamb: spheroidal l=2 n=0 at sigma 1/4 (2.640)");
  test_abs(find(t, 0, 0, 0)->omega_ct, 4.440, 6e-4, "Lamb: breathing l=0 n=0 at sigma 1/4 (4.440)");
  test_abs(find(t, 1, 2, 0)->omega_ct, 2.501, 6e-4, "Lamb: torsional l=2 n=0 (2.501)");
  test_true(find(t, 0, 1, 0) && find(t, 0, 1, 0)->omega_ct > 3.0, "l=1 spheroidal: rigid translation (omega 0) not listed");
  di_sphere_modes_free(t);
}

/* Counts per (family, l) against a point-by-point grid at a quarter of the
 * build step, started 4x lower than the build's x_lo (so a root below x_lo
 * would be caught); l up to 40, cutoff 40. */
static void test_counts(void)
{
  for (int is = 0; is < NSIG; is++) {
    struct di_sphere_table *t;
    struct di_error err = { 0 };
    if (di_sphere_modes_build(40, 40.0, SIGMAS[is], 0.0, &t, &err)) { test_true(0, err.msg); continue; }
    int bad = 0, total = 0, deg = 0;
    for (int fam = 0; fam < 2; fam++)
      for (int l = 0; l <= 40; l++) {
        int grid = di_sphere_count_grid(fam, l, 40.0, SIGMAS[is], 0.25 * di_sphere_xlo(l) + 0.01, 0.0025);
        int tab = 0;
        for (int i = 0; i < t->count; i++) tab += t->mode[i].family == fam && t->mode[i].l == l;
        if (grid != tab) { bad++; printf("  family %d l %d: grid %d table %d\n", fam, l, grid, tab); }
        total += grid;
      }
    for (int i = 0; i < t->count; i++) deg += t->mode[i].multiplicity;
    char what[200];
    snprintf(what, sizeof what, "sigma %g: counts per (family, l <= 40) under omega R/c_t = 40 equal an independent grid count "
             "(%d multiplets, %d modes with 2l+1; min gap %.3f >> step 0.01)", SIGMAS[is], t->count, deg, t->min_gap);
    test_true(bad == 0 && total == t->count && t->min_gap > 0.05, what);
    di_sphere_modes_free(t);
  }
}

/* Gram matrix of all m = 0 modes (l <= 4, omega <= 14) by tensor Gauss-Legendre
 * over the ball: (3/4pi) int u_i . u_j dV = delta_ij (rho = 3M/4pi). */
static void test_orthonormal(void)
{
  struct di_sphere_table *t;
  struct di_error err = { 0 };
  const double sigma = 0.3;
  if (di_sphere_modes_build(4, 14.0, sigma, 0.0, &t, &err)) { test_true(0, err.msg); return; }
  const int N = t->count, nr = 80, nt = 24;
  gsl_integration_glfixed_table *gr = gsl_integration_glfixed_table_alloc(nr), *gt = gsl_integration_glfixed_table_alloc(nt);
  double *G = calloc((size_t)N * N, sizeof(double)), *u = malloc(sizeof(double) * 3 * N);
  for (int a = 0; a < nr; a++)
    for (int b = 0; b < nt; b++) {
      double r, wr, x, wt;
      gsl_integration_glfixed_point(0.0, 1.0, a, &r, &wr, gr);
      gsl_integration_glfixed_point(-1.0, 1.0, b, &x, &wt, gt);
      for (int i = 0; i < N; i++) di_sphere_mode_field(&t->mode[i], sigma, r, acos(x), u + 3 * i);
      double w = 3.0 / (4.0 * M_PI) * 2.0 * M_PI * wr * wt * r * r;
      for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) G[i * N + j] += w * (u[3 * i] * u[3 * j] + u[3 * i + 1] * u[3 * j + 1] + u[3 * i + 2] * u[3 * j + 2]);
    }
  double dmax = 0.0, omax = 0.0;
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      if (i == j) dmax = fmax(dmax, fabs(G[i * N + j] - 1.0));
      else omax = fmax(omax, fabs(G[i * N + j]));
    }
  char what[200];
  snprintf(what, sizeof what, "%d m=0 modes (both families, l <= 4): rho int u_i.u_j dV = M delta_ij, max |G_ii - 1| = %.2e, "
           "max |G_ij| = %.2e (tol 1e-10)", N, dmax, omax);
  test_true(N >= 25 && dmax < 1e-10 && omax < 1e-10, what);
  free(G);
  free(u);
  gsl_integration_glfixed_table_free(gr);
  gsl_integration_glfixed_table_free(gt);
  di_sphere_modes_free(t);
}

/* Tractions at r = R from the shapes by central differences (not the boundary
 * matrix): sigma_rr/mu = (lambda/mu) div u + 2 U', div u = U' + 2U/r - L V/r,
 * sigma_rtheta/mu = V' - V/r + U/r, torsional W' - W/r; relative to the strain scale. */
static void test_traction(void)
{
  for (int is = 0; is < NSIG; is++) {
    const double sigma = SIGMAS[is], lam = 2.0 * sigma / (1.0 - 2.0 * sigma), h = 1e-5;
    struct di_sphere_table *t;
    struct di_error err = { 0 };
    if (di_sphere_modes_build(12, 25.0, sigma, 0.0, &t, &err)) { test_true(0, err.msg); continue; }
    double worst = 0.0;
    for (int i = 0; i < t->count; i++) {
      const struct di_sphere_mode *m = &t->mode[i];
      const double L = (double)m->l * (m->l + 1);
      double U, V, Up, Vp, Um, Vm;
      di_sphere_mode_radial(m, sigma, 1.0, &U, &V);
      di_sphere_mode_radial(m, sigma, 1.0 + h, &Up, &Vp);
      di_sphere_mode_radial(m, sigma, 1.0 - h, &Um, &Vm);
      double dU = (Up - Um) / (2 * h), dV = (Vp - Vm) / (2 * h);
      double scale = fabs(dU) + fabs(dV) + fabs(U) + (1.0 + L) * fabs(V);
      double srr = lam * (dU + 2.0 * U - L * V) + 2.0 * dU, srt = dV - V + U;
      if (m->family == DI_SPHERE_TORSIONAL) srr = 0.0, srt = dV - V;
      if (m->l == 0) srt = 0.0;   /* sigma_rtheta carries dY/dtheta = 0 */
      double rel = fmax(fabs(srr), fabs(srt)) / scale;
      if (rel > 1e-6) printf("  family %d l %d n %d omega %.6f: sigma_rr %.3g sigma_rt %.3g (scale %.3g)\n", m->family, m->l, m->n,
                             m->omega_ct, srr, srt, scale);
      worst = fmax(worst, rel);
    }
    char what[160];
    snprintf(what, sizeof what, "sigma %g: free surface, %d multiplets (l <= 12): max |traction| / strain scale = %.2e (tol 1e-6)",
             sigma, t->count, worst);
    test_true(worst < 1e-6, what);
    di_sphere_modes_free(t);
  }
}

/* Surface values: u_theta is V(R) dY/dtheta with the sign of d/dtheta (finite
 * difference of u_r / U(R)), and the table's U1, V1 are the shape at r = R. */
static void test_surface(void)
{
  struct di_sphere_table *t;
  struct di_error err = { 0 };
  if (di_sphere_modes_build(6, 10.0, 0.3, 0.0, &t, &err)) { test_true(0, err.msg); return; }
  double worst = 0.0;
  int checked = 0;
  for (int i = 0; i < t->count; i++) {
    const struct di_sphere_mode *m = &t->mode[i];
    if (m->family != DI_SPHERE_SPHEROIDAL || m->l == 0 || fabs(m->U1) < 0.1 || fabs(m->V1) < 0.1) continue;
    for (double th = 0.2; th < 3.0; th += 0.4) {
      double urp, urm, ur, ut, d;
      di_sphere_mode_surface(m, th + 1e-6, &urp, &d);
      di_sphere_mode_surface(m, th - 1e-6, &urm, &d);
      di_sphere_mode_surface(m, th, &ur, &ut);
      double dY = (urp - urm) / 2e-6 / m->U1;
      worst = fmax(worst, fabs(ut / m->V1 - dY) / (1.0 + fabs(dY)));
      double u[3], U, V;
      di_sphere_mode_field(m, 0.3, 1.0, th, u);
      di_sphere_mode_radial(m, 0.3, 1.0, &U, &V);
      worst = fmax(worst, fabs(u[0] - ur) + fabs(u[1] - ut) + fabs(U - m->U1) + fabs(V - m->V1));
      checked++;
    }
  }
  char what[160];
  snprintf(what, sizeof what, "surface: u_theta = V(R) dY/dtheta (finite difference) and shapes at r=R = table (%d points, worst %.2e)",
           checked, worst);
  test_true(checked > 20 && worst < 1e-6, what);
  di_sphere_modes_free(t);
}

/* The CSV writer (the CLI's modes --body sphere goes through it): header
 * first, '#' lines, one row per multiplet whose omega_ct reads back to the
 * same double. */
static void test_csv(void)
{
  struct di_sphere_table *t;
  struct di_error err = { 0 };
  if (di_sphere_modes_build(6, 12.0, 0.3, 0.0, &t, &err)) { test_true(0, err.msg); return; }
  FILE *fp = tmpfile();
  char *argv[] = { "diskimpact", "modes", "--body", "sphere" };
  int rc = fp ? di_sphere_modes_write_csv(fp, t, 4, argv) : -1;
  char line[1024];
  int rows = 0, same = 0, first = 1, header = 0;
  if (fp) rewind(fp);
  while (fp && fgets(line, sizeof line, fp)) {
    if (first) header = strcmp(line, "family,n,l,omega_ct,omega_cl,multiplicity,U_R,V_R\n") == 0;
    first = 0;
    if (line[0] != 's' && line[0] != 't') continue;
    char fam[16];
    int n, l;
    double w;
    if (sscanf(line, "%15[a-z],%d,%d,%lf", fam, &n, &l, &w) == 4 && rows < t->count) {
      const struct di_sphere_mode *m = &t->mode[rows];
      same += w == m->omega_ct && n == m->n && l == m->l && (strcmp(fam, "torsional") == 0) == (m->family == 1);
    }
    rows++;
  }
  char what[160];
  snprintf(what, sizeof what, "CSV: header line, %d rows for %d multiplets, %d read back exactly", rows, t->count, same);
  test_true(rc == 0 && header && rows == t->count && same == t->count, what);
  if (fp) fclose(fp);
  di_sphere_modes_free(t);
}

static void test_bad_input(void)
{
  struct di_sphere_table *t = (void *)1;
  struct di_error err = { 0 };
  test_true(di_sphere_modes_build(4, 10.0, 0.5, 0.0, &t, &err) == DI_EINVAL && t == NULL, "sigma = 0.5 refused (DI_EINVAL)");
  test_true(di_sphere_modes_build(-1, 10.0, 0.3, 0.0, &t, &err) == DI_EINVAL, "lmax = -1 refused");
  test_true(di_sphere_modes_build(4, 0.0, 0.3, 0.0, &t, &err) == DI_EINVAL, "cutoff 0 refused");
}

int main(void)
{
  gsl_set_error_handler_off();
  test_published();
  test_ritz();
  test_closed_forms();
  test_counts();
  test_orthonormal();
  test_traction();
  test_surface();
  test_csv();
  test_bad_input();
  return test_summary();
}
