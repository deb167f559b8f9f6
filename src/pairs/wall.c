/* The elastic lattice wall of issue 13 (docs/pairs.md §2): a triangular
 * slab of mass points and nearest-neighbour springs, sides and bottom fixed,
 * as a body with its own model table ("lattice-wall", no wall of its own). */
#include "diskimpact/pairs.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/rng.h"

#define SQRT3 1.7320508075688772935274463
#define ABSENT INT_MIN

static const struct di_lwall *LW(const struct di_body *b) { return (const struct di_lwall *)b; }

void di_lwall_params_default(struct di_lwall_params *par, double radius)
{
  par->width = 8.0 * radius;
  par->thickness = 2.0 * radius;
  par->spacing = 1.0;
  par->kappa = 1.0;
  par->mass = 1.0;
  par->y_top = 0.0;
}

void di_lwall_free(struct di_lwall *w)
{
  if (!w) return;
  free(w->x0);
  free(w->y0);
  free(w->xf);
  free(w->yf);
  free(w->row);
  free(w->ba);
  free(w->bb);
  free(w->fa);
  free(w->fb);
  free(w->tri);
  free(w->gfree);
  free(w->gfixed);
  free(w->rstart);
  free(w->roff);
  free(w);
}

static int check_params(const struct di_lwall_params *p, struct di_error *err)
{
  if (!(p->width > 0.0) || !isfinite(p->width))
    return DI_FAIL(err, DI_EINVAL, "--wall-width must be a positive number (units of d0), got %g", p->width);
  if (!(p->thickness > 0.0) || !isfinite(p->thickness))
    return DI_FAIL(err, DI_EINVAL, "--wall-thickness must be a positive number (units of d0), got %g", p->thickness);
  if (!(p->spacing > 0.0) || !isfinite(p->spacing))
    return DI_FAIL(err, DI_EINVAL, "--wall-spacing must be a positive number (units of d0), got %g", p->spacing);
  if (!(p->kappa > 0.0) || !isfinite(p->kappa))
    return DI_FAIL(err, DI_EINVAL, "--wall-kappa must be a positive number (units of the disk's kappa), got %g", p->kappa);
  if (!(p->mass > 0.0) || !isfinite(p->mass))
    return DI_FAIL(err, DI_EINVAL, "--wall-mass must be a positive number (units of the disk's point mass m), got %g", p->mass);
  if (!isfinite(p->y_top))
    return DI_FAIL(err, DI_EINVAL, "wall y_top must be finite, got %g", p->y_top);
  const double rows = ceil(p->thickness / (0.5 * SQRT3 * p->spacing) - 1e-9) + 1.0;
  const double cols = floor(p->width / p->spacing + 1e-9) + 1.0;
  if (cols < 3.0 || rows < 2.0)
    return DI_FAIL(err, DI_EINVAL, "--wall-width must hold at least 3 points of spacing %g (got %g d0)", p->spacing, p->width);
  if (rows * cols > 5e7)
    return DI_FAIL(err, DI_EINVAL, "--wall-width x --wall-thickness holds %.3g points at spacing %g (limit 5e7)",
                   rows * cols, p->spacing);
  return DI_OK;
}

/* Grid of the slab: row j (0 = bottom) holds the points of integer abscissa u
 * = 2x/d with u = nrows - 1 - j (mod 2) and |u| <= U; code[] maps (j, u) to
 * a free index k >= 0 or a fixed one -k-1. */
struct grid { int nrows, U, width; int *code; };

static int *grid_at(const struct grid *g, int j, int u)
{
  if (j < 0 || j >= g->nrows || u < -g->U || u > g->U) return NULL;
  int *c = &g->code[(size_t)j * g->width + (size_t)(u + g->U)];
  return *c == ABSENT ? NULL : c;
}

static int row_parity(const struct grid *g, int j) { return (g->nrows - 1 - j) & 1; }

/* Number the points: free ones row by row from the bottom, fixed ones (bottom
 * row, both ends of each row) apart; positions into w. */
static int number_points(struct di_lwall *w, struct grid *g)
{
  const double d = w->par.spacing, dy = 0.5 * SQRT3 * d;
  int nf = 0, nx = 0;
  for (int j = 0; j < g->nrows; j++) {
    const int umax = g->U - ((g->U - row_parity(g, j)) & 1), umin = -umax;
    for (int u = -g->U; u <= g->U; u++) {
      int *c = &g->code[(size_t)j * g->width + (size_t)(u + g->U)];
      if (((u - row_parity(g, j)) & 1) != 0) { *c = ABSENT; continue; }
      const int fixed = j == 0 || u == umin || u == umax;
      *c = fixed ? -(++nx) : nf++;
    }
  }
  w->nfree = nf;
  w->nfixed = nx;
  w->x0 = malloc(sizeof(double) * (size_t)(nf + 1));
  w->y0 = malloc(sizeof(double) * (size_t)(nf + 1));
  w->row = malloc(sizeof(int) * (size_t)(nf + 1));
  w->xf = malloc(sizeof(double) * (size_t)(nx + 1));
  w->yf = malloc(sizeof(double) * (size_t)(nx + 1));
  if (!w->x0 || !w->y0 || !w->row || !w->xf || !w->yf) return -1;
  w->gfree = malloc(sizeof(int) * (size_t)(nf + 1));
  w->gfixed = malloc(sizeof(int) * (size_t)(nx + 1));
  w->rstart = malloc(sizeof(int) * (size_t)(g->nrows + 1));
  w->roff = malloc(sizeof(int) * (size_t)(g->nrows + 1));
  if (!w->gfree || !w->gfixed || !w->rstart || !w->roff) return -1;
  int gi = 0;
  for (int j = 0; j < g->nrows; j++) {
    w->rstart[j] = gi;
    /* first u of row j is -U + (U - parity) mod 2; up-right of its point i is u + 1 */
    const int u0 = -g->U + ((g->U - row_parity(g, j)) & 1), u1 = -g->U + ((g->U - row_parity(g, j + 1)) & 1);
    w->roff[j] = (u0 + 1 - u1) / 2;
    for (int u = -g->U; u <= g->U; u++) {
      const int *c = grid_at(g, j, u);
      if (!c) continue;
      const double x = 0.5 * d * u, y = w->par.y_top - (double)(g->nrows - 1 - j) * dy;
      if (*c >= 0) { w->x0[*c] = x; w->y0[*c] = y; w->row[*c] = j; w->gfree[*c] = gi; }
      else { w->xf[-*c - 1] = x; w->yf[-*c - 1] = y; w->gfixed[-*c - 1] = gi; }
      gi++;
    }
    if (gi - w->rstart[j] > w->maxrow) w->maxrow = gi - w->rstart[j];
  }
  w->rstart[g->nrows] = gi;
  w->ngrid = gi;
  return 0;
}

/* Springs to the three neighbours (j, u+2), (j+1, u+1), (j+1, u-1) and the
 * triangles up (P, u+2, above-right) and down (P, above-right, above-left). */
static int connect(struct di_lwall *w, const struct grid *g)
{
  const size_t np = (size_t)w->nfree + (size_t)w->nfixed;
  w->ba = malloc(sizeof(int) * 3 * np);
  w->bb = malloc(sizeof(int) * 3 * np);
  w->fa = malloc(sizeof(int) * 3 * np);
  w->fb = malloc(sizeof(int) * 3 * np);
  w->tri = malloc(sizeof(int) * 6 * np);
  if (!w->ba || !w->bb || !w->fa || !w->fb || !w->tri) return -1;
  static const int nb[3][2] = { { 0, 2 }, { 1, 1 }, { 1, -1 } };
  for (int j = 0; j < g->nrows; j++)
    for (int u = -g->U; u <= g->U; u++) {
      const int *p = grid_at(g, j, u);
      if (!p) continue;
      for (int t = 0; t < 3; t++) {
        const int *q = grid_at(g, j + nb[t][0], u + nb[t][1]);
        if (!q || (*p < 0 && *q < 0)) continue;
        if (*p >= 0 && *q >= 0) { w->ba[w->nbond] = *p; w->bb[w->nbond++] = *q; }
        else { w->fa[w->nbond_fix] = *p >= 0 ? *p : *q; w->fb[w->nbond_fix++] = *p >= 0 ? -*q - 1 : -*p - 1; }
      }
      const int *r = grid_at(g, j, u + 2), *s = grid_at(g, j + 1, u + 1), *l = grid_at(g, j + 1, u - 1);
      if (r && s && (*p >= 0 || *r >= 0 || *s >= 0)) {
        int *T = &w->tri[3 * w->ntri++];
        T[0] = *p; T[1] = *r; T[2] = *s;
      }
      if (s && l && (*p >= 0 || *s >= 0 || *l >= 0)) {
        int *T = &w->tri[3 * w->ntri++];
        T[0] = *p; T[1] = *s; T[2] = *l;
      }
    }
  return 0;
}

int di_lwall_create(const struct di_lwall_params *par, struct di_lwall **out, struct di_error *err)
{
  *out = NULL;
  int rc = check_params(par, err);
  if (rc) return rc;
  struct di_lwall *w = calloc(1, sizeof *w);
  struct grid g = { 0 };
  if (!w) goto nomem;
  w->par = *par;
  g.nrows = (int)(ceil(par->thickness / (0.5 * SQRT3 * par->spacing) - 1e-9) + 1.0);
  g.U = (int)floor(par->width / par->spacing + 1e-9);
  g.width = 2 * g.U + 1;
  w->nrows = g.nrows;
  g.code = malloc(sizeof(int) * (size_t)g.nrows * (size_t)g.width);
  if (!g.code || number_points(w, &g) || connect(w, &g)) goto nomem;
  free(g.code);
  if (w->nfree < 1) {
    di_lwall_free(w);
    return DI_FAIL(err, DI_EINVAL, "--wall-thickness %g leaves no free point (at least 3 rows of spacing %g needed)",
                   par->thickness, par->spacing);
  }
  w->body.model = &di_model_lattice_wall;
  w->body.n = 2 * (size_t)w->nfree;
  w->body.mass = w->nfree * par->mass;
  w->body.radius = 0.5 * par->width;
  w->body.c = par->spacing * sqrt(par->kappa / par->mass);   /* sqrt(Y/rho), Y = 2 k/sqrt3, rho = 2 m/(sqrt3 d^2) */
  w->body.a0 = 0.0;
  w->body.wall_v = 0.0;
  *out = w;
  return DI_OK;
nomem:
  free(g.code);
  di_lwall_free(w);
  return DI_FAIL(err, DI_ENOMEM, "out of memory building a %g x %g lattice wall", par->width, par->thickness);
}

/* ---- springs ------------------------------------------------------------- */

double di_lwall_spring_energy(const struct di_lwall *w, const double *q)
{
  const int N = w->nfree;
  const double *x = q, *y = q + N, d = w->par.spacing;
  double E = 0.0;
  for (int b = 0; b < w->nbond; b++) {
    const double dx = x[w->bb[b]] - x[w->ba[b]], dy = y[w->bb[b]] - y[w->ba[b]];
    const double s = sqrt(dx * dx + dy * dy) - d;
    E += s * s;
  }
  for (int b = 0; b < w->nbond_fix; b++) {
    const double dx = w->xf[w->fb[b]] - x[w->fa[b]], dy = w->yf[w->fb[b]] - y[w->fa[b]];
    const double s = sqrt(dx * dx + dy * dy) - d;
    E += s * s;
  }
  return 0.5 * w->par.kappa * E;
}

/* Force of the fixed points on the free ones into (fx, fy) at the free ends
 * (f may be NULL), totals returned. */
static void fixed_bonds(const struct di_lwall *w, const double *q, double *f, double *sx, double *sy)
{
  const int N = w->nfree;
  const double *x = q, *y = q + N, d = w->par.spacing, k = w->par.kappa;
  double tx = 0.0, ty = 0.0;
  for (int b = 0; b < w->nbond_fix; b++) {
    const int a = w->fa[b];
    const double dx = w->xf[w->fb[b]] - x[a], dy = w->yf[w->fb[b]] - y[a];
    const double c = k * (1.0 - d / sqrt(dx * dx + dy * dy));   /* kappa (r - d)/r: a stretched spring pulls */
    if (f) {
      f[a] += c * dx;
      f[N + a] += c * dy;
    }
    tx += c * dx;
    ty += c * dy;
  }
  *sx = tx;
  *sy = ty;
}

void di_lwall_spring_forces(const struct di_lwall *w, const double *q, double *f)
{
  const int N = w->nfree;
  const double *x = q, *y = q + N, d = w->par.spacing, k = w->par.kappa;
  memset(f, 0, sizeof(double) * 2 * (size_t)N);
  for (int b = 0; b < w->nbond; b++) {
    const int i = w->ba[b], j = w->bb[b];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double c = k * (1.0 - d / sqrt(dx * dx + dy * dy));
    f[i] += c * dx;
    f[N + i] += c * dy;
    f[j] -= c * dx;
    f[N + j] -= c * dy;
  }
  double sx, sy;
  fixed_bonds(w, q, f, &sx, &sy);
}

/* ---- the row kernel --------------------------------------------------------
 * Every spring joins grid points g, g + 1 of one row, or point i of row j
 * and point i + roff (up-right) or i + roff - 1 (up-left) of row j + 1: three
 * runs of contiguous pairs per row. Bond forces go to scratch first, then to
 * the grid forces in separate loops, so each loop vectorises without
 * conflicts; sqrt and divide are exact, so the AVX-512 and AVX2 clones give the
 * same bits as the portable loop. */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#define LW_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define LW_CLONES
#endif

size_t di_lwall_work_size(const struct di_lwall *w) { return 4 * (size_t)w->ngrid + 2 * (size_t)w->maxrow + 16; }

/* tx, ty[i] = force on a[i] of the spring (a[i], b[i]), i < n */
static LW_CLONES void run_bonds(int n, const double *restrict xa, const double *restrict ya, const double *restrict xb,
                                const double *restrict yb, double k, double d, double *restrict tx, double *restrict ty)
{
  for (int i = 0; i < n; i++) {
    const double dx = xb[i] - xa[i], dy = yb[i] - ya[i];
    const double c = k - k * d / sqrt(dx * dx + dy * dy);   /* kappa (r - d)/r */
    tx[i] = c * dx;
    ty[i] = c * dy;
  }
}

static LW_CLONES void run_add(int n, double *restrict fa, double *restrict ga, double *restrict fb, double *restrict gb,
                              const double *restrict tx, const double *restrict ty)
{
  for (int i = 0; i < n; i++) { fa[i] += tx[i]; ga[i] += ty[i]; }
  for (int i = 0; i < n; i++) { fb[i] -= tx[i]; gb[i] -= ty[i]; }
}

/* Springs between run a (points a0 ..) and run b (points b0 ..), n pairs. */
static void run_pairs(const struct di_lwall *w, int a0, int b0, int n, const double *X, const double *Y, double *FX,
                      double *FY, double *tx, double *ty)
{
  if (n <= 0) return;
  run_bonds(n, X + a0, Y + a0, X + b0, Y + b0, w->par.kappa, w->par.spacing, tx, ty);
  run_add(n, FX + a0, FY + a0, FX + b0, FY + b0, tx, ty);
}

void di_lwall_spring_forces_rows(const struct di_lwall *w, const double *q, double *f, double *work)
{
  const int G = w->ngrid, N = w->nfree;
  double *X = work, *Y = X + G, *FX = Y + G, *FY = FX + G, *tx = FY + G, *ty = tx + w->maxrow + 8;
  for (int k = 0; k < N; k++) { X[w->gfree[k]] = q[k]; Y[w->gfree[k]] = q[N + k]; }
  for (int k = 0; k < w->nfixed; k++) { X[w->gfixed[k]] = w->xf[k]; Y[w->gfixed[k]] = w->yf[k]; }
  memset(FX, 0, sizeof(double) * 2 * (size_t)G);
  for (int j = 0; j < w->nrows; j++) {
    const int s = w->rstart[j], n = w->rstart[j + 1] - s;
    run_pairs(w, s, s + 1, n - 1, X, Y, FX, FY, tx, ty);   /* along the row */
    if (j + 1 == w->nrows) continue;
    const int s1 = w->rstart[j + 1], n1 = w->rstart[j + 2] - s1;
    for (int t = 0; t < 2; t++) {   /* up-right (offset roff), up-left (roff - 1): i + o in [0, n1) */
      const int o = w->roff[j] - t, i0 = o < 0 ? -o : 0, i1 = n < n1 - o ? n : n1 - o;
      run_pairs(w, s + i0, s1 + i0 + o, i1 - i0, X, Y, FX, FY, tx, ty);
    }
  }
  for (int k = 0; k < N; k++) { f[k] = FX[w->gfree[k]]; f[N + k] = FY[w->gfree[k]]; }
}

void di_lwall_support_force(const struct di_lwall *w, const double *q, double *fx, double *fy)
{
  fixed_bonds(w, q, NULL, fx, fy);
}

int di_lwall_surface(const struct di_lwall *w, double depth, int *idx)
{
  int n = 0;
  for (int k = 0; k < w->nfree; k++)
    if (w->y0[k] >= w->par.y_top - depth) idx[n++] = k;
  return n;
}

/* ---- the disk's path during contact ---------------------------------------- */

double di_lwall_contact_time_bound(double R, double c, double vn, double kappa_w)
{
  const double l = log(4.0 * c / fabs(vn));
  return 2.0 * M_PI * (R / c) * sqrt(l > 1.0 ? l : 1.0) * sqrt(1.0 + 1.0 / kappa_w);
}

double di_lwall_path_halfwidth(const struct di_lwall_params *par, double R, double c, double vn, double vt, double x0)
{
  return fabs(x0) + fabs(vt) * di_lwall_contact_time_bound(R, c, vn, par->kappa) + R + 2.0 * par->spacing;
}

int di_lwall_check_path(struct di_lwall_params *par, double R, double c, double vn, double vt, double x0,
                        int widen, struct di_error *err)
{
  if (!(vn != 0.0) || !isfinite(vn) || !isfinite(vt) || !isfinite(x0) || !(R > 0.0) || !(c > 0.0))
    return DI_FAIL(err, DI_EINVAL, "wall path: needs a finite nonzero normal speed --v and finite --vt (got %g, %g)", vn, vt);
  const double need = 2.0 * di_lwall_path_halfwidth(par, R, c, vn, vt, x0);
  if (par->width >= need) return DI_OK;
  if (widen) {
    par->width = need;
    return DI_OK;
  }
  return DI_FAIL(err, DI_EINVAL,
                 "--wall-width %g d0 is narrower than the disk's path during contact: at least %.4g d0 needed "
                 "(R = %g, vt = %g, contact time bound %.4g)", par->width, need, R, vt,
                 di_lwall_contact_time_bound(R, c, vn, par->kappa));
}

/* ---- the model table ------------------------------------------------------- */

static int lw_size(const struct di_body *b) { return LW(b)->nfree; }
static size_t lw_work_size(const struct di_body *b) { return di_lwall_work_size(LW(b)); }
static void lw_free(struct di_body *b) { di_lwall_free((struct di_lwall *)b); }

/* The wall at rest in its lattice (ini->v and y_gap do not apply: the wall
 * does not move as a whole); at T > 0 Maxwellian momenta, variance m_w T. */
static int lw_init_state(const struct di_body *b, const struct di_init *ini, struct di_state *s,
                         struct di_rng *rng, struct di_error *err)
{
  const struct di_lwall *w = LW(b);
  const int N = w->nfree;
  if (ini->temperature > 0.0 && !rng) return DI_FAIL(err, DI_EINVAL, "a temperature > 0 needs a random stream");
  const double sd = ini->temperature > 0.0 ? sqrt(w->par.mass * ini->temperature) : 0.0;
  for (int k = 0; k < N; k++) {
    s->q[k] = w->x0[k];
    s->q[N + k] = w->y0[k];
    s->p[k] = sd > 0.0 ? sd * di_rng_normal(rng) : 0.0;
    s->p[N + k] = sd > 0.0 ? sd * di_rng_normal(rng) : 0.0;
  }
  s->t = 0.0;
  s->f_valid = 0;
  s->force_evals = 0;
  return DI_OK;
}

static void lw_flow0(const struct di_body *b, double h, double *q, double *p)
{
  const double hm = h / LW(b)->par.mass;
  for (size_t i = 0; i < b->n; i++) q[i] += hm * p[i];
}

static void lw_force(const struct di_body *b, const double *q, double *f, double *work)
{
  di_lwall_spring_forces_rows(LW(b), q, f, work);
}

static void lw_deriv(const struct di_body *b, const double *q, const double *p, double *dq, double *dp, double *work)
{
  const double im = 1.0 / LW(b)->par.mass;
  for (size_t i = 0; i < b->n; i++) dq[i] = im * p[i];
  di_lwall_spring_forces_rows(LW(b), q, dp, work);
}

static double lw_energy(const struct di_body *b, const double *q, const double *p, double *work)
{
  double K = 0.0;
  for (size_t i = 0; i < b->n; i++) K += p[i] * p[i];
  return 0.5 * K / LW(b)->par.mass + di_lwall_spring_energy(LW(b), q);
}

/* No wall of its own: zero force and energy; ymin = its lowest free point. */
static void lw_wall(const struct di_body *b, const double *q, struct di_wall *wo)
{
  const int N = LW(b)->nfree;
  double ymin = INFINITY;
  for (int k = 0; k < N; k++) ymin = q[N + k] < ymin ? q[N + k] : ymin;
  wo->force = 0.0;
  wo->energy = 0.0;
  wo->ymin = ymin;
}

static void lw_com(const struct di_body *b, const double *q, const double *p, double *y, double *vy)
{
  const struct di_lwall *w = LW(b);
  const int N = w->nfree;
  double sy = 0.0, sp = 0.0;
  for (int k = 0; k < N; k++) { sy += q[N + k]; sp += p[N + k]; }
  *y = sy / N;
  *vy = sp / (N * w->par.mass);
}

/* Triangles with negative signed area (fixed corners at their fixed place). */
static int lw_defects(const struct di_body *b, const double *q)
{
  const struct di_lwall *w = LW(b);
  const int N = w->nfree;
  int c = 0;
  for (int t = 0; t < w->ntri; t++) {
    double px[3], py[3];
    for (int v = 0; v < 3; v++) {
      const int k = w->tri[3 * t + v];
      px[v] = k >= 0 ? q[k] : w->xf[-k - 1];
      py[v] = k >= 0 ? q[N + k] : w->yf[-k - 1];
    }
    c += (px[1] - px[0]) * (py[2] - py[0]) - (py[1] - py[0]) * (px[2] - px[0]) < 0.0;
  }
  return c;
}

const struct di_model di_model_lattice_wall = {
  .name = "lattice-wall",
  .doc = "elastic wall: triangular-lattice slab of mass points and springs, sides and bottom fixed",
  .size_name = "points",
  .size_key = "n_points",
  .length_unit = "d0",
  .time_unit = "sqrt(m/kappa)",
  .energy_unit = "m c^2",
  .default_scheme = "rk4",
  .size = lw_size,
  .work_size = lw_work_size,
  .free = lw_free,
  .init_state = lw_init_state,
  .flow0 = lw_flow0,
  .force = lw_force,
  .deriv = lw_deriv,
  .energy = lw_energy,
  .wall = lw_wall,
  .com = lw_com,
  .defects = lw_defects,
};
