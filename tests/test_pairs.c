/* The pair law and its cell list (src/pairs/pair.c) against independent routes:
 * - the taper: V, -dV/dr and d2V/dr2 vanish at rc (finite differences), the
 *   force is -dV/dr, the relative error against the uncut exponential is the
 *   stated (1 + s + s^2/2) e^-s;
 * - the cell list finds exactly the pairs of the O(N^2) search, with equal
 *   forces (bitwise on set b, whose sums run in the same order; round-off on a)
 *   and equal energy, on disks over slabs, sparse and degenerate sets;
 * - the forces are -grad of the total energy (central differences);
 * - Newton's third law: total force and torque about one point sum to zero;
 * - O(N) work: candidate pairs per point and per pair found bounded as N grows 16-fold. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/pairs.h"
#include "diskimpact/rng.h"
#include "test_util.h"

static struct di_pair_law law_make(double v0, double a0, double r0, double cut)
{
  struct di_pair_law L;
  struct di_error err;
  if (di_pair_law_init(&L, v0, a0, r0, cut, &err)) {
    printf("FAIL: law: %s\n", err.msg);
    exit(1);
  }
  return L;
}

static void test_law(void)
{
  const struct di_pair_law L = law_make(2.0, 10.0, 1.0, 12.0);   /* rc = 2.2 */
  test_rel(L.rc, 2.2, 1e-15, "rc = r0 + cut/a0");
  const double rs[] = { 0.7, 1.0, 1.5, 2.0, 2.19 };
  for (int i = 0; i < 5; i++) {
    const double r = rs[i], h = 1e-5 * fmin(1.0, L.rc - r);   /* V ~ (rc - r)^3 near rc */
    const double fd = -(di_pair_energy(&L, r + h) - di_pair_energy(&L, r - h)) / (2 * h);
    char what[96];
    snprintf(what, sizeof what, "force = -dV/dr (central difference) at r = %g", r);
    test_rel(di_pair_force(&L, r), fd, 1e-7, what);
    const double unc = 2.0 * exp(-10.0 * (r - 1.0)), s = 10.0 * (2.2 - r);
    snprintf(what, sizeof what, "taper error (V_uncut - V)/V_uncut at r = %g", r);
    test_rel(di_pair_cut_error(&L, r), (unc - di_pair_energy(&L, r)) / unc, 1e-9, what);
    test_rel(di_pair_cut_error(&L, r), (1 + s + s * s / 2) * exp(-s), 1e-12, "stated formula (1 + s + s^2/2) e^-s");
  }
  /* C2 at rc: V ~ eps^3, F ~ eps^2, so V(rc - eps)/eps^3 and F/eps^2 tend to a0^3 V0 ec/6 and a0^2 V0 ec/2 */
  const double eps = 1e-3, p = 2.0 * L.ec;
  test_rel(di_pair_energy(&L, L.rc - eps) / (eps * eps * eps), p * 1000.0 / 6.0, 1e-2, "V(rc - eps) ~ a0^3 V0 ec eps^3/6");
  test_rel(di_pair_force(&L, L.rc - eps) / (eps * eps), p * 1000.0 / 2.0, 1e-2, "F(rc - eps) ~ a0^3 V0 ec eps^2/2");
  test_rel(di_pair_energy(&L, L.rc - 1e-9), p * 1e3 * 1e-27 / 6.0, 1e-6, "V(rc - 1e-9) from the series, not cancelled");
  test_true(di_pair_energy(&L, L.rc) == 0.0 && di_pair_force(&L, L.rc + 1) == 0.0, "zero at and beyond rc");
  for (double r = 0.5; r < L.rc; r += 0.001)
    if (!(di_pair_force(&L, r) > 0.0) || !(di_pair_energy(&L, r) > 0.0)) {
      test_true(0, "repulsive and positive on (0, rc)");
      break;
    }
  struct di_pair_law B;
  struct di_error err;
  test_true(di_pair_law_init(&B, 1.0, 0.0, 1.0, 30.0, &err) == DI_EINVAL && strstr(err.msg, "a0"), "a0 = 0 refused, named");
  test_true(di_pair_law_init(&B, -1.0, 1.0, 1.0, 30.0, &err) == DI_EINVAL && strstr(err.msg, "V0"), "V0 < 0 refused, named");
  test_true(di_pair_law_init(&B, 1.0, 1.0, 1.0, 0.0, &err) == DI_EINVAL && strstr(err.msg, "cut"), "cut = 0 refused, named");
}

/* A jittered disk of n ~ pi R^2 points centred (0, yc) and a jittered slab
 * of spacing d below y = 0, width w. */
struct cloud { int n; double *x, *y, *fx, *fy; };

static struct cloud cloud_alloc(int cap)
{
  struct cloud c = { 0, calloc(cap, sizeof(double)), calloc(cap, sizeof(double)), calloc(cap, sizeof(double)),
                     calloc(cap, sizeof(double)) };
  return c;
}

static void cloud_free(struct cloud *c) { free(c->x); free(c->y); free(c->fx); free(c->fy); }

static struct cloud make_disk(double R, double ybot, double jit, struct di_rng *rng)
{
  struct cloud c = cloud_alloc((int)(4 * (R + 2) * (R + 2)) + 8);
  const int J = (int)(R / 0.8660254037844386) + 1;
  double ymin = INFINITY;
  for (int j = -J; j <= J; j++)
    for (int i = -2 * J; i <= 2 * J; i++) {
      double x = i + 0.5 * j, y = 0.8660254037844386 * j;
      if (x * x + y * y > R * R) continue;
      c.x[c.n] = x + jit * (di_rng_uniform(rng) - 0.5);
      c.y[c.n] = y + jit * (di_rng_uniform(rng) - 0.5);
      ymin = fmin(ymin, c.y[c.n++]);
    }
  for (int k = 0; k < c.n; k++) c.y[k] += ybot - ymin;
  return c;
}

static struct cloud make_slab(double w, double h, double d, double jit, struct di_rng *rng)
{
  int nx = (int)(w / d) + 1, ny = (int)(h / d) + 1;
  struct cloud c = cloud_alloc(nx * ny + 8);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      c.x[c.n] = -0.5 * w + d * (i + 0.5 * (j & 1)) + jit * (di_rng_uniform(rng) - 0.5);
      c.y[c.n++] = -d * 0.8660254037844386 * j + jit * (di_rng_uniform(rng) - 0.5);
    }
  return c;
}

static struct di_pair_set set_of(struct cloud *c, const int *idx, int n, double cx, double cy)
{
  struct di_pair_set s = { c->x, c->y, idx, n, c->fx, c->fy, cx, cy };
  return s;
}

static int cmp_pair(const void *a, const void *b)
{
  const int *p = a, *q = b;
  return p[0] != q[0] ? (p[0] > q[0]) - (p[0] < q[0]) : (p[1] > q[1]) - (p[1] < q[1]);
}

/* Cell list against brute force on sets a, b; returns 1 when equal. */
static int compare_routes(const struct di_pair_law *L, struct cloud *A, struct cloud *B, const int *ib, int nb,
                          struct di_pair_cells *cells, const char *name)
{
  const int na = A->n;
  long cap = 4L * (na + B->n) * 40 + 64;
  struct di_pair_list l1 = { malloc(sizeof(int) * 2 * cap), cap, 0 }, l2 = { malloc(sizeof(int) * 2 * cap), cap, 0 };
  double *fa = malloc(sizeof(double) * 2 * na), *fb = malloc(sizeof(double) * 2 * B->n);
  struct di_pair_sum s1, s2;
  memset(A->fx, 0, sizeof(double) * na); memset(A->fy, 0, sizeof(double) * na);
  memset(B->fx, 0, sizeof(double) * B->n); memset(B->fy, 0, sizeof(double) * B->n);
  struct di_pair_set a = set_of(A, NULL, na, 0.3, 5.0), b = set_of(B, ib, nb, -1.0, -2.0);
  di_pair_eval_brute(L, &a, &b, &s1, &l1);
  memcpy(fa, A->fx, sizeof(double) * na); memcpy(fa + na, A->fy, sizeof(double) * na);
  memcpy(fb, B->fx, sizeof(double) * B->n); memcpy(fb + B->n, B->fy, sizeof(double) * B->n);
  memset(A->fx, 0, sizeof(double) * na); memset(A->fy, 0, sizeof(double) * na);
  memset(B->fx, 0, sizeof(double) * B->n); memset(B->fy, 0, sizeof(double) * B->n);
  struct di_error err;
  int ok = di_pair_eval(L, &a, &b, cells, &s2, &l2, &err) == DI_OK;
  ok = ok && l1.n == l2.n && l1.n <= cap;
  if (ok) {
    qsort(l1.ij, l1.n, 2 * sizeof(int), cmp_pair);
    qsort(l2.ij, l2.n, 2 * sizeof(int), cmp_pair);
    ok = memcmp(l1.ij, l2.ij, sizeof(int) * 2 * l1.n) == 0;
  }
  int bitwise_b = memcmp(fb, B->fx, sizeof(double) * B->n) == 0 && memcmp(fb + B->n, B->fy, sizeof(double) * B->n) == 0;
  double fmax = 1e-300, dmax = 0.0;
  for (int k = 0; k < na; k++) {
    fmax = fmax > fabs(fa[k]) + fabs(fa[na + k]) ? fmax : fabs(fa[k]) + fabs(fa[na + k]);
    double d = fabs(fa[k] - A->fx[k]) + fabs(fa[na + k] - A->fy[k]);
    dmax = d > dmax ? d : dmax;
  }
  char what[160];
  snprintf(what, sizeof what, "%s: cell list finds the brute-force pairs (%ld pairs, %ld b points binned of %d)", name,
           l1.n, s2.nbinned, nb);
  test_true(ok && l1.n == s1.npairs && s2.npairs == s1.npairs, what);
  snprintf(what, sizeof what, "%s: forces on b bitwise equal", name);
  test_true(bitwise_b, what);
  snprintf(what, sizeof what, "%s: forces on a equal to round-off (max diff %.2g of max %.2g)", name, dmax, fmax);
  test_true(dmax <= 1e-13 * fmax, what);
  snprintf(what, sizeof what, "%s: energy equal", name);
  test_rel(s2.energy, s1.energy, 1e-13, what);
  free(l1.ij); free(l2.ij); free(fa); free(fb);
  return ok;
}

static void test_routes(void)
{
  struct di_rng rng;
  di_rng_init(&rng, 7, 1);
  const struct di_pair_law L = law_make(50.0, 10.0, 1.0, 20.0);   /* rc = 3 */
  struct di_pair_cells *cells = di_pair_cells_alloc();
  struct cloud A = make_disk(8.0, 1.2, 0.4, &rng), B = make_slab(64.0, 6.0, 1.0, 0.3, &rng);
  compare_routes(&L, &A, &B, NULL, B.n, cells, "disk over slab");
  /* a subset of b by index list (every third point, the top rows only) */
  int *ib = malloc(sizeof(int) * B.n), nb = 0;
  for (int k = 0; k < B.n; k += 3) if (B.y[k] > -2.5) ib[nb++] = k;
  compare_routes(&L, &A, &B, ib, nb, cells, "disk over an index subset of the slab");
  /* the disk pressed into the slab (many pairs), then out of reach (none) */
  for (int k = 0; k < A.n; k++) A.y[k] -= 2.0;
  compare_routes(&L, &A, &B, NULL, B.n, cells, "disk pressed into the slab");
  for (int k = 0; k < A.n; k++) A.y[k] += 50.0;
  compare_routes(&L, &A, &B, NULL, B.n, cells, "disk out of reach");
  cloud_free(&A);
  /* sparse b over a huge box (the cell size is enlarged to bound memory) and a line of points */
  struct cloud S = cloud_alloc(400), T = cloud_alloc(400);
  for (int k = 0; k < 300; k++) {
    S.x[k] = 1e4 * di_rng_uniform(&rng); S.y[k] = 1e4 * di_rng_uniform(&rng);
    T.x[k] = S.x[k] + 4.0 * (di_rng_uniform(&rng) - 0.5); T.y[k] = S.y[k] + 4.0 * (di_rng_uniform(&rng) - 0.5);
  }
  S.n = T.n = 300;
  compare_routes(&L, &S, &T, NULL, T.n, cells, "sparse sets over a 1e4 box");
  for (int k = 0; k < 300; k++) { S.y[k] = 0.0; T.y[k] = 0.5; S.x[k] = 0.37 * k; T.x[k] = 0.41 * k; }
  compare_routes(&L, &S, &T, NULL, T.n, cells, "two parallel lines (flat boxes)");
  cloud_free(&S); cloud_free(&T); cloud_free(&B);
  free(ib);
  di_pair_cells_free(cells);
}

/* Total energy of a configuration (forces discarded). */
static double energy_of(const struct di_pair_law *L, struct cloud *A, struct cloud *B, struct di_pair_cells *c)
{
  struct di_pair_set a = { A->x, A->y, NULL, A->n, NULL, NULL, 0, 0 }, b = { B->x, B->y, NULL, B->n, NULL, NULL, 0, 0 };
  struct di_pair_sum s;
  di_pair_eval(L, &a, &b, c, &s, NULL, NULL);
  return s.energy;
}

static void test_gradient_and_third_law(void)
{
  struct di_rng rng;
  di_rng_init(&rng, 11, 2);
  const struct di_pair_law L = law_make(5.0, 6.0, 1.0, 25.0);
  struct di_pair_cells *cells = di_pair_cells_alloc();
  struct cloud A = make_disk(6.0, 0.9, 0.3, &rng), B = make_slab(30.0, 4.0, 0.7, 0.2, &rng);
  struct di_pair_set a = set_of(&A, NULL, A.n, 0.0, 6.6), b = set_of(&B, NULL, B.n, 0.0, 6.6);
  struct di_pair_sum s;
  di_pair_eval(&L, &a, &b, cells, &s, NULL, NULL);
  test_true(s.npairs > 50, "gradient test has many pairs");
  double worst = 0.0, fscale = 0.0;
  for (int t = 0; t < 24; t++) {
    struct cloud *C = t & 1 ? &B : &A;
    int k = (int)(di_rng_uniform(&rng) * C->n);
    if (C == &B) k = (int)(di_rng_uniform(&rng) * (C->n / 4));   /* the slab's top rows: they feel the disk */
    double *u = t & 2 ? &C->y[k] : &C->x[k], f = t & 2 ? C->fy[k] : C->fx[k], h = 1e-6, u0 = *u;
    *u = u0 + h; double ep = energy_of(&L, &A, &B, cells);
    *u = u0 - h; double em = energy_of(&L, &A, &B, cells);
    *u = u0;
    double fd = -(ep - em) / (2 * h);
    worst = fmax(worst, fabs(fd - f));
    fscale = fmax(fscale, fabs(f));
  }
  char what[128];
  snprintf(what, sizeof what, "forces = -grad E by central differences (max diff %.2g, max |f| %.2g)", worst, fscale);
  test_true(fscale > 1e-3 && worst <= 1e-6 * fscale + 1e-9, what);
  /* Newton's third law: sum over both sets of the per-point forces, and the torque about one point */
  double Fx = 0, Fy = 0, G = 0;
  for (int k = 0; k < A.n; k++) { Fx += A.fx[k]; Fy += A.fy[k]; G += fabs(A.fx[k]) + fabs(A.fy[k]); }
  for (int k = 0; k < B.n; k++) { Fx += B.fx[k]; Fy += B.fy[k]; G += fabs(B.fx[k]) + fabs(B.fy[k]); }
  snprintf(what, sizeof what, "sum of all forces = 0 to round-off (|F| = %.2g, sum |f| = %.2g)", hypot(Fx, Fy), G);
  test_true(G > 1.0 && hypot(Fx, Fy) <= 1e-14 * G, what);
  test_true(fabs(s.fx[0] + s.fx[1]) <= 1e-14 * G && fabs(s.fy[0] + s.fy[1]) <= 1e-14 * G, "totals on a and b opposite");
  test_true(fabs(s.torque[0] + s.torque[1]) <= 1e-13 * G * 10.0, "torques about a common centre cancel (central forces)");
  /* torque about another centre: tau_b(c') = tau_b(c) - (c' - c) x F_b */
  struct di_pair_set b2 = set_of(&B, NULL, B.n, 3.0, -1.0);
  struct di_pair_sum s2;
  a.fx = a.fy = NULL; b2.fx = b2.fy = NULL;
  di_pair_eval(&L, &a, &b2, cells, &s2, NULL, NULL);
  test_rel(s2.torque[1], s.torque[1] - (3.0 * s.fy[1] - (-1.0 - 6.6) * s.fx[1]), 1e-12, "torque moves with its centre");
  cloud_free(&A); cloud_free(&B);
  di_pair_cells_free(cells);
}

/* O(N): candidate pairs tested per point stay bounded while N grows 16-fold
 * (brute force would grow them 16-fold). */
static void test_linear_work(void)
{
  struct di_rng rng;
  di_rng_init(&rng, 3, 3);
  const struct di_pair_law L = law_make(50.0, 100.0, 1.0, 30.0);
  struct di_pair_cells *cells = di_pair_cells_alloc();
  double per[3], eff[3];   /* disk pressed 0.1 R deep into the reach of the slab: contact ~ R */
  const double Rs[3] = { 10, 20, 40 };
  for (int i = 0; i < 3; i++) {
    double R = Rs[i];
    struct cloud A = make_disk(R, 1.0 - 0.1 * R, 0.0, &rng), B = make_slab(8 * R, 2 * R, 1.0, 0.0, &rng);
    struct di_pair_set a = set_of(&A, NULL, A.n, 0, 0), b = set_of(&B, NULL, B.n, 0, 0);
    struct di_pair_sum s;
    di_pair_eval(&L, &a, &b, cells, &s, NULL, NULL);
    per[i] = (double)s.ntested / (A.n + B.n);
    eff[i] = (double)s.ntested / (s.npairs + 1);
    printf("R = %g: %d + %d points, %ld pairs, %ld tested, %ld binned\n", R, A.n, B.n, s.npairs, s.ntested, s.nbinned);
    cloud_free(&A); cloud_free(&B);
  }
  char what[128];
  snprintf(what, sizeof what, "tested pairs per point bounded: %.3g, %.3g, %.3g at R = 10, 20, 40", per[0], per[1], per[2]);
  test_true(per[0] > 0.0 && per[2] <= 1.5 * per[0] && per[1] <= 1.5 * per[0], what);
  snprintf(what, sizeof what, "tested per pair found bounded: %.3g, %.3g, %.3g", eff[0], eff[1], eff[2]);
  test_true(eff[0] < 20 && eff[1] < 20 && eff[2] < 20, what);
  di_pair_cells_free(cells);
}

int main(void)
{
  test_law();
  test_routes();
  test_gradient_and_third_law();
  test_linear_work();
  return test_summary();
}
