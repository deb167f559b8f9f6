/* The elastic lattice wall (src/pairs/wall.c) against independent routes:
 * - geometry: every free point has 6 neighbours at distance d (counted from
 *   the bond lists and, independently, by an O(N^2) distance search over all
 *   points), the top row at y_top holds x = 0, the slab is mirror-symmetric
 *   about x = 0, the bottom row and both ends of every row are fixed;
 * - rest state: zero energy and force; forces = -grad E (central differences);
 * - the internal forces cancel: the sum of the spring forces on the free
 *   points equals the support force;
 * - the model table: energy = p^2/2m_w + springs, flow0 moves by h p/m_w,
 *   plastic flips counted;
 * - bad input named: width, thickness, spacing, kappa, mass; the path check. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/pairs.h"
#include "diskimpact/rng.h"
#include "test_util.h"

static struct di_lwall *make(double W, double H, double d, double k, double m)
{
  struct di_lwall_params p;
  di_lwall_params_default(&p, 6.0);
  p.width = W; p.thickness = H; p.spacing = d; p.kappa = k; p.mass = m; p.y_top = 3.0;
  struct di_lwall *w;
  struct di_error err;
  if (di_lwall_create(&p, &w, &err)) {
    printf("FAIL: create: %s\n", err.msg);
    exit(1);
  }
  return w;
}

static void test_geometry(void)
{
  struct di_lwall *w = make(48.0, 12.0, 1.0, 1.0, 1.0);
  const int N = w->nfree, M = w->nfixed;
  printf("wall 48 x 12 d0: %d free, %d fixed points, %d rows, %d + %d springs\n", N, M, w->nrows, w->nbond, w->nbond_fix);
  /* all points, free then fixed */
  double *X = malloc(sizeof(double) * (N + M)), *Y = malloc(sizeof(double) * (N + M));
  for (int k = 0; k < N; k++) { X[k] = w->x0[k]; Y[k] = w->y0[k]; }
  for (int k = 0; k < M; k++) { X[N + k] = w->xf[k]; Y[N + k] = w->yf[k]; }
  int *deg = calloc(N + M, sizeof(int)), *degb = calloc(N, sizeof(int)), ok_d = 1;
  for (int i = 0; i < N + M; i++)
    for (int j = i + 1; j < N + M; j++) {
      double r = hypot(X[j] - X[i], Y[j] - Y[i]);
      if (fabs(r - 1.0) < 1e-9) { deg[i]++; deg[j]++; }
      else if (r < 1.0 - 1e-9) ok_d = 0;
    }
  for (int b = 0; b < w->nbond; b++) {
    degb[w->ba[b]]++; degb[w->bb[b]]++;
    ok_d &= fabs(hypot(w->x0[w->bb[b]] - w->x0[w->ba[b]], w->y0[w->bb[b]] - w->y0[w->ba[b]]) - 1.0) < 1e-12;
  }
  for (int b = 0; b < w->nbond_fix; b++) degb[w->fa[b]]++;
  int six = 1, same = 1;
  double yt = -INFINITY;
  for (int k = 0; k < N; k++) yt = fmax(yt, w->y0[k]);
  for (int k = 0; k < N; k++) { six &= deg[k] == (w->y0[k] == yt ? 4 : 6); same &= degb[k] == deg[k]; }
  test_true(ok_d, "springs have rest length d and no two points are closer than d");
  test_true(six, "free points have 6 neighbours, 4 on the free top surface (brute-force distance search)");
  test_true(same, "the spring lists give each free point exactly those neighbours");
  /* top row, symmetry, fixed boundary */
  double ytop = -INFINITY, ybot = INFINITY, xmax = 0;
  int zero_on_top = 0, mirror = 1;
  for (int k = 0; k < N + M; k++) { ytop = fmax(ytop, Y[k]); ybot = fmin(ybot, Y[k]); xmax = fmax(xmax, fabs(X[k])); }
  for (int k = 0; k < N + M; k++) {
    zero_on_top |= Y[k] == ytop && X[k] == 0.0;
    int found = 0;
    for (int j = 0; j < N + M && !found; j++) found = X[j] == -X[k] && Y[j] == Y[k] && (j < N) == (k < N);
    mirror &= found;
  }
  test_rel(ytop, 3.0, 1e-15, "top surface at y_top");
  test_true(zero_on_top, "the top row holds x = 0");
  test_true(mirror, "points (free and fixed alike) are mirror-symmetric about x = 0, bitwise");
  test_true(3.0 - ybot >= 12.0 && 3.0 - ybot < 12.0 + 0.87 && xmax <= 24.0, "slab spans the thickness, within the width");
  int fixed_ok = 1;
  for (int k = 0; k < M; k++) {
    int bottom = w->yf[k] == ybot, end = 1;
    for (int j = 0; j < N; j++) if (w->y0[j] == w->yf[k] && fabs(w->x0[j]) > fabs(w->xf[k])) end = 0;
    fixed_ok &= bottom || end;
  }
  for (int k = 0; k < N; k++) fixed_ok &= w->y0[k] > ybot;
  test_true(fixed_ok, "fixed points = bottom row and the ends of every row");
  int *idx = malloc(sizeof(int) * N), ns = di_lwall_surface(w, 0.5, idx), top = 0;
  for (int k = 0; k < N; k++) top += w->y0[k] == ytop;
  test_true(ns == top && ns == 47, "surface of depth 0.5 d = the free points of the top row (47)");
  free(idx); free(X); free(Y); free(deg); free(degb);
  di_lwall_free(w);
}

static void test_forces(void)
{
  struct di_lwall *w = make(20.0, 6.0, 0.5, 3.0, 0.25);
  const struct di_body *b = &w->body;
  const int n = (int)b->n, N = w->nfree;
  double *q = calloc(n, sizeof(double)), *p = calloc(n, sizeof(double)), *f = calloc(n, sizeof(double));
  double *work = calloc(b->model->work_size(b), sizeof(double)), *fl = calloc(n, sizeof(double));
  for (int k = 0; k < N; k++) { q[k] = w->x0[k]; q[N + k] = w->y0[k]; }
  b->model->force(b, q, f, work);
  double fm = 0;
  for (int i = 0; i < n; i++) fm = fmax(fm, fabs(f[i]));
  test_true(fm < 1e-14 && di_lwall_spring_energy(w, q) < 1e-28, "rest lattice: zero force and energy (to round-off)");
  struct di_rng rng;
  di_rng_init(&rng, 5, 0);
  for (int i = 0; i < n; i++) { q[i] += 0.05 * (di_rng_uniform(&rng) - 0.5); p[i] = di_rng_uniform(&rng) - 0.5; }
  b->model->force(b, q, f, work);
  double worst = 0, scale = 0;
  for (int t = 0; t < 40; t++) {
    int i = (int)(di_rng_uniform(&rng) * n);
    double h = 1e-6, u = q[i];
    q[i] = u + h; double ep = di_lwall_spring_energy(w, q);
    q[i] = u - h; double em = di_lwall_spring_energy(w, q);
    q[i] = u;
    worst = fmax(worst, fabs(-(ep - em) / (2 * h) - f[i]));
    scale = fmax(scale, fabs(f[i]));
  }
  char what[128];
  snprintf(what, sizeof what, "spring forces (row kernel) = -grad E (max diff %.2g of %.2g)", worst, scale);
  test_true(scale > 1e-3 && worst <= 1e-7 * scale, what);
  di_lwall_spring_forces(w, q, fl);
  double dl = 0;
  for (int i = 0; i < n; i++) dl = fmax(dl, fabs(fl[i] - f[i]));
  snprintf(what, sizeof what, "row kernel = spring-list forces to round-off (max diff %.2g of %.2g)", dl, scale);
  test_true(dl <= 1e-14 * scale, what);
  double sx = 0, sy = 0, fx = 0, fy = 0, G = 0;
  for (int k = 0; k < N; k++) { fx += f[k]; fy += f[N + k]; G += fabs(f[k]) + fabs(f[N + k]); }
  di_lwall_support_force(w, q, &sx, &sy);
  snprintf(what, sizeof what, "sum of spring forces on free points = support force (%.3g, %.3g)", sx, sy);
  test_true(fabs(fx - sx) <= 1e-13 * G && fabs(fy - sy) <= 1e-13 * G && hypot(sx, sy) > 1e-3, what);
  /* model table: energy, flow0, deriv */
  double K = 0;
  for (int i = 0; i < n; i++) K += p[i] * p[i] / (2 * 0.25);
  test_rel(b->model->energy(b, q, p, NULL), K + di_lwall_spring_energy(w, q), 1e-14, "energy = p^2/2m_w + springs");
  double q5 = q[5];
  b->model->flow0(b, 0.1, q, p);
  test_rel(q[5], q5 + 0.1 * p[5] / 0.25, 1e-15, "flow0 moves q by h p/m_w");
  double *dq = calloc(n, sizeof(double)), *dp = calloc(n, sizeof(double));
  b->model->deriv(b, q, p, dq, dp, work);
  b->model->force(b, q, f, work);
  test_true(dq[7] == p[7] / 0.25 && memcmp(dp, f, sizeof(double) * n) == 0, "deriv = (p/m_w, force)");
  test_true(b->model->defects(b, q) == 0, "no flipped triangle at small strain");
  int k = N / 2;   /* push one point across its upper neighbours: flips */
  q[N + k] += 1.2 * 0.5;
  test_true(b->model->defects(b, q) > 0, "a point pushed through its neighbours flips triangles");
  test_true(b->model->size(b) == N && strcmp(b->model->name, "lattice-wall") == 0, "model table: name and size");
  struct di_wall wo;
  b->model->wall(b, q, &wo);
  test_true(wo.force == 0.0 && wo.energy == 0.0, "no wall of its own");
  free(q); free(p); free(f); free(dq); free(dp); free(work); free(fl);
  di_lwall_free(w);
}

static void test_bad_input(void)
{
  struct di_lwall_params p;
  struct di_lwall *w;
  struct di_error err;
  const struct { double W, H, d, k, m; const char *name; } bad[] = {
    { 0, 12, 1, 1, 1, "--wall-width" }, { -5, 12, 1, 1, 1, "--wall-width" }, { 48, 0, 1, 1, 1, "--wall-thickness" },
    { 48, -2, 1, 1, 1, "--wall-thickness" }, { 48, 12, 0, 1, 1, "--wall-spacing" }, { 48, 12, 1, -1, 1, "--wall-kappa" },
    { 48, 12, 1, 1, 0, "--wall-mass" }, { 1, 12, 1, 1, 1, "--wall-width" }, { 48, NAN, 1, 1, 1, "--wall-thickness" },
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    di_lwall_params_default(&p, 6.0);
    p.width = bad[i].W; p.thickness = bad[i].H; p.spacing = bad[i].d; p.kappa = bad[i].k; p.mass = bad[i].m;
    char what[128];
    snprintf(what, sizeof what, "W = %g, H = %g, d = %g, k = %g, m = %g refused naming %s", bad[i].W, bad[i].H, bad[i].d,
             bad[i].k, bad[i].m, bad[i].name);
    int rc = di_lwall_create(&p, &w, &err);
    test_true(rc == DI_EINVAL && w == NULL && strstr(err.msg, bad[i].name) != NULL, what);
  }
  /* the path during contact: R = 6, c = 1, vn = 0.1: t_c bound = 2 pi 6 sqrt(ln 40) sqrt(2) at kappa_w = 1 */
  di_lwall_params_default(&p, 6.0);
  const double tc = di_lwall_contact_time_bound(6.0, 1.0, 0.1, 1.0);
  test_rel(tc, 2 * M_PI * 6.0 * sqrt(log(40.0)) * sqrt(2.0), 1e-14, "contact time bound formula");
  test_true(di_lwall_check_path(&p, 6.0, 1.0, 0.1, 0.1, 0.0, 0, &err) == DI_OK, "8R wall holds the path at vt = 0.1");
  const double need = 2 * (0.5 * tc + 6.0 + 2.0);
  int rc = di_lwall_check_path(&p, 6.0, 1.0, 0.1, 0.5, 0.0, 0, &err);
  test_true(rc == DI_EINVAL && strstr(err.msg, "--wall-width") && p.width == 48.0, "vt = 0.5: too narrow, refused naming --wall-width");
  rc = di_lwall_check_path(&p, 6.0, 1.0, 0.1, 0.5, 0.0, 1, &err);
  test_true(rc == DI_OK && fabs(p.width - need) < 1e-12, "with widen the width becomes the path's");
}

int main(void)
{
  test_geometry();
  test_forces();
  test_bad_input();
  return test_summary();
}
