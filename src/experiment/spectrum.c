/* Lattice Hessian spectrum (model A, free rim) vs continuum modes (model B).
 *
 * Spring energy (1/2) sum (|r_a - r_b| - 1)^2 (units d0 = m = kappa = 1).
 * At rest every bond has length 1, so its Hessian is the projector on the
 * bond direction u: blocks +uu^T on (a,a), (b,b) and -uu^T on (a,b), (b,a).
 * Coordinates are interleaved (x_0, y_0, x_1, ...), so with the points stored
 * row by row a bond spans at most one lattice row: a band of half-width
 * 2 max|a - b| + 1, which the band solver exploits. */
#include "diskimpact/spectrum.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Visit every bond (a, b) with its rest unit vector. */
typedef void (*bond_fn)(void *ctx, int a, int b, double ux, double uy);

static void for_bonds(const struct di_lattice *L, bond_fn fn, void *ctx)
{
  for (int s = 0; s < L->nseg; s++) {
    const struct di_bond_seg *sg = &L->seg[s];
    for (int k = 0; k < sg->len; k++) {
      int a = sg->a + k, b = sg->b + k;
      double dx = L->x0[b] - L->x0[a], dy = L->y0[b] - L->y0[a], r = hypot(dx, dy);
      fn(ctx, a, b, dx / r, dy / r);
    }
  }
}

struct dense_ctx { double *H; size_t n; };

static void dense_add(void *ctx, int a, int b, double ux, double uy)
{
  struct dense_ctx *c = ctx;
  const double P[2][2] = { { ux * ux, ux * uy }, { ux * uy, uy * uy } };
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) {
      c->H[(2 * (size_t)a + i) * c->n + 2 * a + j] += P[i][j];
      c->H[(2 * (size_t)b + i) * c->n + 2 * b + j] += P[i][j];
      c->H[(2 * (size_t)a + i) * c->n + 2 * b + j] -= P[i][j];
      c->H[(2 * (size_t)b + i) * c->n + 2 * a + j] -= P[i][j];
    }
}

struct band_ctx { double *ab; int kd, ldab; int maxd; };

/* Column-major upper band storage: A(i, j), i <= j, at ab[kd + i - j + j ldab]. */
static void band_put(struct band_ctx *c, int i, int j, double v)
{
  if (i > j) { int t = i; i = j; j = t; }
  c->ab[(size_t)(c->kd + i - j) + (size_t)j * c->ldab] += v;
}

static void band_add(void *ctx, int a, int b, double ux, double uy)
{
  struct band_ctx *c = ctx;
  const double P[2][2] = { { ux * ux, ux * uy }, { ux * uy, uy * uy } };
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) {
      if (2 * a + i <= 2 * a + j) band_put(c, 2 * a + i, 2 * a + j, P[i][j]);
      if (2 * b + i <= 2 * b + j) band_put(c, 2 * b + i, 2 * b + j, P[i][j]);
      band_put(c, 2 * a + i, 2 * b + j, -P[i][j]);   /* (a,b) block: all four entries are off-diagonal */
    }
}

static void maxd_fn(void *ctx, int a, int b, double ux, double uy)
{
  (void)ux; (void)uy;
  struct band_ctx *c = ctx;
  int d = abs(a - b);
  if (d > c->maxd) c->maxd = d;
}

int di_lattice_hessian_lowest(const struct di_lattice *L, int nev, int method, double *w, struct di_error *err)
{
  const int n = 2 * L->npoints;
  if (nev < 1 || nev > n) return DI_FAIL(err, DI_EINVAL, "asked for %d eigenvalues of a %d x %d Hessian", nev, n, n);
  int m = 0, info;
  int *ifail = malloc(sizeof(int) * (size_t)n), *isuppz = malloc(sizeof(int) * 2 * (size_t)nev);
  double *wall = malloc(sizeof(double) * (size_t)n), z = 0.0;
  if (!ifail || !isuppz || !wall) { free(ifail); free(isuppz); free(wall); return DI_FAIL(err, DI_ENOMEM, "out of memory"); }
  if (method == DI_HESSIAN_DENSE) {
    struct dense_ctx c = { calloc((size_t)n * n, sizeof(double)), (size_t)n };
    if (!c.H) { free(ifail); free(isuppz); free(wall); return DI_FAIL(err, DI_ENOMEM, "out of memory for the %d x %d Hessian", n, n); }
    for_bonds(L, dense_add, &c);
    info = LAPACKE_dsyevr(LAPACK_ROW_MAJOR, 'N', 'I', 'U', n, c.H, n, 0.0, 0.0, 1, nev, 0.0, &m, wall, &z, 1, isuppz);
    free(c.H);
  } else {
    struct band_ctx c = { NULL, 0, 0, 0 };
    for_bonds(L, maxd_fn, &c);
    c.kd = 2 * c.maxd + 1;
    c.ldab = c.kd + 1;
    c.ab = calloc((size_t)c.ldab * n, sizeof(double));
    if (!c.ab) { free(ifail); free(isuppz); free(wall); return DI_FAIL(err, DI_ENOMEM, "out of memory for the band Hessian"); }
    for_bonds(L, band_add, &c);
    double qdum = 0.0;
    info = LAPACKE_dsbevx(LAPACK_COL_MAJOR, 'N', 'I', 'U', n, c.kd, c.ab, c.ldab, &qdum, 1, 0.0, 0.0, 1, nev, 0.0, &m,
                          wall, &z, 1, ifail);
    free(c.ab);
  }
  free(ifail);
  free(isuppz);
  if (info != 0 || m != nev) {
    free(wall);
    return DI_FAIL(err, DI_ELIB, "LAPACK eigenvalue solver failed (info %d, %d of %d eigenvalues)", info, m, nev);
  }
  memcpy(w, wall, sizeof(double) * (size_t)nev);
  free(wall);
  return DI_OK;
}

struct cont { double omega; int n, l, parity; };

static int cont_cmp(const void *a, const void *b)
{
  double x = ((const struct cont *)a)->omega, y = ((const struct cont *)b)->omega;
  return (x > y) - (x < y);
}

int di_spectrum_compare(double radius, int nrows, int method, struct di_spectrum_row *rows, struct di_error *err)
{
  struct di_lattice_params lp = { .radius = radius, .theta = 0.0, .a0 = 100.0 };
  struct di_lattice *L;
  int rc = di_lattice_create(&lp, &L, err);
  if (rc) return rc;
  const int nev = nrows + 3;
  double *w = malloc(sizeof(double) * nev);
  if (!w) { di_lattice_free(L); return DI_FAIL(err, DI_ENOMEM, "out of memory"); }
  rc = di_lattice_hessian_lowest(L, nev, method, w, err);
  di_lattice_free(L);
  if (rc) { free(w); return rc; }
  /* the three rigid-body zeros: two translations, one rotation */
  for (int i = 0; i < 3; i++)
    if (fabs(w[i]) > 1e-8) {
      double wi = w[i];
      free(w);
      return DI_FAIL(err, DI_ENUMERIC, "lattice Hessian: eigenvalue %d is %g, expected a rigid-body zero", i, wi);
    }

  /* Continuum modes up to a little above the highest lattice frequency
   * (omega R / c_l = k_l R); cos parity, its sin partner for n >= 1, torsion. */
  const double sigma = 1.0 / 3.0, cl = di_modal_cl(sigma);
  double wtop = sqrt(fmax(w[nev - 1], 0.0));
  double kmax = 1.3 * wtop * radius / cl + 2.0;
  struct di_mode_table *t;
  rc = di_modes_build((int)ceil(kmax / 0.5) + 2, kmax, sigma, 1, 0.0, &t, err);
  if (rc) { free(w); return rc; }
  struct cont *cs = malloc(sizeof *cs * 2 * (size_t)t->count);
  int nc = 0;
  if (!cs) { free(w); di_modes_free(t); return DI_FAIL(err, DI_ENOMEM, "out of memory"); }
  for (int i = 0; i < t->count; i++) {
    const struct di_mode *md = &t->mode[i];
    double om = md->kR * cl / radius;   /* c = 1 in lattice units */
    cs[nc++] = (struct cont){ om, md->n, md->l, md->parity };
    if (md->n >= 1) cs[nc++] = (struct cont){ om, md->n, md->l, 1 };
  }
  di_modes_free(t);
  qsort(cs, (size_t)nc, sizeof *cs, cont_cmp);
  if (nc < nrows) { free(w); free(cs); return DI_FAIL(err, DI_ENUMERIC, "continuum table too short (%d < %d)", nc, nrows); }
  for (int i = 0; i < nrows; i++) {
    rows[i].omega_lattice = sqrt(fmax(w[i + 3], 0.0));
    rows[i].omega_continuum = cs[i].omega;
    rows[i].n = cs[i].n;
    rows[i].l = cs[i].l;
    rows[i].parity = cs[i].parity;
    rows[i].rel = rows[i].omega_lattice / rows[i].omega_continuum - 1.0;
  }
  free(w);
  free(cs);
  return DI_OK;
}
