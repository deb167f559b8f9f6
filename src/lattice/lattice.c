/* Model A geometry: site-centred triangular lattice cut to a disk, its bonds
 * as contiguous segments (so the force kernel vectorises without gathers),
 * rim points and elementary triangles.  docs/models.md §2. */
#include "diskimpact/lattice.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/rng.h"

#define SQRT3 1.7320508075688772935274463
#define R_TOL 1e-12   /* relative tolerance of |r| <= R */

double di_lattice_young(void) { return 2.0 / SQRT3; }
double di_lattice_density(void) { return 2.0 / SQRT3; }

/* |i a1 + j a2|^2 with a1 = (1, 0), a2 = (1/2, sqrt(3)/2): exact in integers. */
static long norm2(long i, long j) { return i * i + i * j + j * j; }

static int inside(long i, long j, double r2max) { return (double)norm2(i, j) <= r2max; }

/* Row j holds the sites imin[j] .. imax[j] (a lattice line cuts a disk in one interval). */
struct rows {
  int J;            /* rows j = -J .. J */
  int *imin, *imax; /* per row, imax < imin for an empty row */
  int *start;       /* index of the first site of the row */
};

static int rows_build(double R, struct rows *rw, int *count)
{
  double r2max = R * R * (1.0 + R_TOL);
  int J = (int)floor(2.0 * R / SQRT3) + 1;
  int nr = 2 * J + 1;
  rw->J = J;
  rw->imin = malloc(sizeof(int) * nr);
  rw->imax = malloc(sizeof(int) * nr);
  rw->start = malloc(sizeof(int) * (nr + 1));
  if (!rw->imin || !rw->imax || !rw->start) return -1;
  int n = 0;
  for (int r = 0; r < nr; r++) {
    long j = r - J;
    /* i^2 + i j + j^2 <= R^2  <=>  i in [(-j - s)/2, (-j + s)/2], s = sqrt(4R^2 - 3j^2) */
    double disc = 4.0 * r2max - 3.0 * (double)(j * j);
    rw->start[r] = n;
    if (disc < 0) { rw->imin[r] = 0; rw->imax[r] = -1; continue; }
    double s = sqrt(disc);
    long lo = (long)floor((-j - s) / 2.0) - 1, hi = (long)ceil((-j + s) / 2.0) + 1;
    while (lo <= hi && !inside(lo, j, r2max)) lo++;
    while (hi >= lo && !inside(hi, j, r2max)) hi--;
    rw->imin[r] = (int)lo;
    rw->imax[r] = (int)hi;
    if (hi >= lo) n += (int)(hi - lo + 1);
  }
  rw->start[nr] = n;
  *count = n;
  return 0;
}

static void rows_free(struct rows *rw)
{
  free(rw->imin);
  free(rw->imax);
  free(rw->start);
}

/* Index of site (i, j) or -1. */
static int rows_index(const struct rows *rw, long i, long j)
{
  if (j < -rw->J || j > rw->J) return -1;
  int r = (int)j + rw->J;
  if (i < rw->imin[r] || i > rw->imax[r]) return -1;
  return rw->start[r] + (int)(i - rw->imin[r]);
}

int di_lattice_count(double radius)
{
  struct rows rw;
  int n = -1;
  if (rows_build(radius, &rw, &n) != 0) n = -1;
  rows_free(&rw);
  return n;
}

void di_lattice_free(struct di_lattice *L)
{
  if (!L) return;
  free(L->rim);
  free(L->ai);
  free(L->aj);
  free(L->x0);
  free(L->y0);
  free(L->seg);
  free(L->kbond);
  free(L->tri);
  free(L->kdir);
  free(L->rp);
  free(L);
}

/* Add the bond run between rows r (sites i .. ) and rr with index shift di:
 * bonds (i, j) - (i + di, j + dj) for i in [lo, hi]. */
static void add_seg(struct di_lattice *L, const struct rows *rw, int r, int rr, int di, long lo, long hi)
{
  if (hi < lo) return;
  struct di_bond_seg *s = &L->seg[L->nseg++];
  s->dir = di == 1 ? 0 : di == 0 ? 1 : 2;
  s->a = rw->start[r] + (int)(lo - rw->imin[r]);
  s->b = rw->start[rr] + (int)(lo + di - rw->imin[rr]);
  s->len = (int)(hi - lo + 1);
  L->nbonds += s->len;
  if (s->len > L->maxseg) L->maxseg = s->len;
}

static long lmax(long a, long b) { return a > b ? a : b; }
static long lmin(long a, long b) { return a < b ? a : b; }

/* The parameters di_lattice_create accepts (messages name the parameter). */
static int lattice_check(const struct di_lattice_params *par, struct di_error *err)
{
  if (!(par->radius >= 2.0) || !isfinite(par->radius) || par->radius > 2000.0)
    return DI_FAIL(err, DI_EINVAL, "radius must be a number in [2, 2000] (units of d0), got %g", par->radius);
  if (!(par->a0 > 0.0) || !isfinite(par->a0))
    return DI_FAIL(err, DI_EINVAL, "a0 must be a positive number (units of 1/d0), got %g", par->a0);
  if (!(par->kappa_disorder >= 0.0 && par->kappa_disorder < 1.0))
    return DI_FAIL(err, DI_EINVAL, "kappa-disorder must be in [0, 1), got %g", par->kappa_disorder);
  if (par->springs != DI_SPRINGS_NONLINEAR && par->springs != DI_SPRINGS_LINEAR)
    return DI_FAIL(err, DI_EINVAL, "springs must be linear or nonlinear");
  return DI_OK;
}

/* Rim = points with fewer than 6 neighbours; triangles up and down. */
static void rim_and_triangles(struct di_lattice *L, const struct rows *rwp)
{
  const struct rows rw = *rwp;
  const int n = L->npoints;
  static const int nb[6][2] = { { 1, 0 }, { 0, 1 }, { -1, 1 }, { -1, 0 }, { 0, -1 }, { 1, -1 } };
  for (int k = 0; k < n; k++) {
    long i = L->ai[k], j = L->aj[k];
    int c = 0;
    for (int d = 0; d < 6; d++) c += rows_index(&rw, i + nb[d][0], j + nb[d][1]) >= 0;
    if (c < 6) L->rim[L->nrim++] = k;
    int p1 = rows_index(&rw, i + 1, j), p2 = rows_index(&rw, i, j + 1), p3 = rows_index(&rw, i + 1, j + 1);
    if (p1 >= 0 && p2 >= 0) {
      int *t = &L->tri[3 * L->ntri++];
      t[0] = k; t[1] = p1; t[2] = p2;
    }
    if (p1 >= 0 && p2 >= 0 && p3 >= 0) {
      int *t = &L->tri[3 * L->ntri++];
      t[0] = p1; t[1] = p3; t[2] = p2;
    }
  }
}

/* Kernel layout: per-direction constants by a-site, and row pairs; -1 when out of memory. */
static int kernel_layout(struct di_lattice *L, const struct rows *rwp, int nr)
{
  const struct rows rw = *rwp;
  const int n = L->npoints;
  L->kdir = calloc(3 * (size_t)n, sizeof(double));
  L->rp = malloc(sizeof(struct di_row_pair) * (size_t)nr);
  if (!L->kdir || !L->rp) return -1;
  for (int sg = 0, bi = 0; sg < L->nseg; sg++)
    for (int k = 0; k < L->seg[sg].len; k++, bi++)
      L->kdir[(size_t)L->seg[sg].dir * n + L->seg[sg].a + k] = L->kbond ? L->kbond[bi] : 1.0;
  for (int r = 0; r + 1 < nr; r++) {
    if (rw.imax[r] < rw.imin[r] || rw.imax[r + 1] < rw.imin[r + 1]) continue;
    long lo = lmax(rw.imin[r], rw.imin[r + 1]), hi = lmin(rw.imax[r], rw.imax[r + 1] + 1);
    if (hi < lo) continue;
    struct di_row_pair *p = &L->rp[L->nrp++];
    p->a = rw.start[r] + (int)(lo - rw.imin[r]);
    p->b = rw.start[r + 1] + (int)(lo - rw.imin[r + 1]);
    p->len = (int)(hi - lo + 1);
    if (p->len > L->maxrp) L->maxrp = p->len;
  }
  return 0;
}

int di_lattice_create(const struct di_lattice_params *par, struct di_lattice **out,
                      struct di_error *err)
{
  *out = NULL;
  int rc = lattice_check(par, err);
  if (rc) return rc;
  struct di_lattice *L = calloc(1, sizeof *L);
  struct rows rw = { 0 };
  int n = 0;
  if (!L || rows_build(par->radius, &rw, &n) != 0) goto nomem;
  L->par = *par;
  L->npoints = n;
  int nr = 2 * rw.J + 1;
  L->ai = malloc(sizeof(int) * n);
  L->aj = malloc(sizeof(int) * n);
  L->x0 = malloc(sizeof(double) * n);
  L->y0 = malloc(sizeof(double) * n);
  L->seg = malloc(sizeof(struct di_bond_seg) * 3 * nr);
  L->rim = malloc(sizeof(int) * n);
  L->tri = malloc(sizeof(int) * 6 * n);
  if (!L->ai || !L->aj || !L->x0 || !L->y0 || !L->seg || !L->rim || !L->tri) goto nomem;

  const double ct = cos(par->theta), st = sin(par->theta);
  for (int r = 0; r < nr; r++) {
    long j = r - rw.J;
    for (long i = rw.imin[r]; i <= rw.imax[r]; i++) {
      int k = rw.start[r] + (int)(i - rw.imin[r]);
      double X = (double)i + 0.5 * (double)j, Y = 0.5 * SQRT3 * (double)j;
      L->ai[k] = (int)i;
      L->aj[k] = (int)j;
      L->x0[k] = ct * X - st * Y;
      L->y0[k] = st * X + ct * Y;
    }
  }
  /* Bonds, three directions: a1 = (1,0) -> (i+1, j); a2 -> (i, j+1); a2 - a1 -> (i-1, j+1). */
  for (int r = 0; r < nr; r++) {
    if (rw.imax[r] < rw.imin[r]) continue;
    add_seg(L, &rw, r, r, 1, rw.imin[r], rw.imax[r] - 1);
    if (r + 1 < nr && rw.imax[r + 1] >= rw.imin[r + 1]) {
      add_seg(L, &rw, r, r + 1, 0, lmax(rw.imin[r], rw.imin[r + 1]), lmin(rw.imax[r], rw.imax[r + 1]));
      add_seg(L, &rw, r, r + 1, -1, lmax(rw.imin[r], rw.imin[r + 1] + 1), lmin(rw.imax[r], rw.imax[r + 1] + 1));
    }
  }
  rim_and_triangles(L, &rw);
  if (par->kappa_disorder > 0.0) {
    L->kbond = malloc(sizeof(double) * L->nbonds);
    if (!L->kbond) goto nomem;
    struct di_rng rng;
    di_rng_init(&rng, par->disorder_seed, 0xD15C0u);
    for (int b = 0; b < L->nbonds; b++)
      L->kbond[b] = 1.0 + par->kappa_disorder * (2.0 * di_rng_uniform(&rng) - 1.0);
  }
  if (kernel_layout(L, &rw, nr)) goto nomem;
  rows_free(&rw);

  L->body.model = &di_model_lattice;
  L->body.n = 2 * (size_t)n;
  L->body.mass = n;
  L->body.radius = par->radius;
  L->body.c = 1.0;
  L->body.a0 = par->a0;
  L->body.wall_v = 0.5 * par->a0;  /* V0 = m c^2 a0 d0 / 2 */
  *out = L;
  return DI_OK;

nomem:
  rows_free(&rw);
  di_lattice_free(L);
  return DI_FAIL(err, DI_ENOMEM, "out of memory building a lattice of radius %g", par->radius);
}

int di_lattice_flipped(const struct di_lattice *L, const double *q)
{
  const double *x = q, *y = q + L->npoints;
  int c = 0;
  for (int t = 0; t < L->ntri; t++) {
    const int *v = &L->tri[3 * t];
    double ax = x[v[1]] - x[v[0]], ay = y[v[1]] - y[v[0]];
    double bx = x[v[2]] - x[v[0]], by = y[v[2]] - y[v[0]];
    c += (ax * by - ay * bx) < 0.0;
  }
  return c;
}
