/* Two model A disks colliding head-on through the pair law (issue 14's A–A
 * contact), velocity Verlet written here (no scene interface). Independent
 * routes:
 * - total momentum and angular momentum conserved to round-off (central pair
 *   forces with an exact third law; Verlet's kicks and drifts keep both);
 * - energy error O(dt^2) (halving dt divides it by 4, within [3, 5.3]);
 * - mirror images (disk 2 = disk 1 reflected in y = Y_M, both at theta = 0, which
 *   the lattice maps onto itself): the motion stays mirror-symmetric to 1e-12;
 * - Galilean invariance: the same e when both disks get an extra velocity
 *   (the target moves), to 1e-10. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/lattice.h"
#include "diskimpact/pairs.h"
#include "test_util.h"

#define A0 25.0
#define RDISK 5.0
#define YM 50.0     /* mirror line: every point far above the disks' own rigid wall at y = 0 */

struct pairrun {
  const struct di_lattice *L;
  struct di_pair_law law;
  struct di_pair_cells *cells;
  int N;
  int *mirror;              /* point k of disk 1 <-> point mirror[k] of disk 2 (rest positions (x, y) <-> (x, -y)) */
  double *q[2], *p[2], *f[2], *work;
  double epair;
  long npairs;
};

struct pair_out { double e, energy_err, e0, dP, dL, mirror_err; int steps; };

static void forces(struct pairrun *S)
{
  const int N = S->N;
  for (int b = 0; b < 2; b++) S->L->body.model->force(&S->L->body, S->q[b], S->f[b], S->work);
  struct di_pair_set a = { S->q[0], S->q[0] + N, NULL, N, S->f[0], S->f[0] + N, 0, 0 };
  struct di_pair_set c = { S->q[1], S->q[1] + N, NULL, N, S->f[1], S->f[1] + N, 0, 0 };
  struct di_pair_sum sum;
  if (di_pair_eval(&S->law, &a, &c, S->cells, &sum, NULL, NULL)) { printf("FAIL: pair eval\n"); exit(1); }
  S->epair = sum.energy;
  S->npairs = sum.npairs;
}

static double energy(const struct pairrun *S)
{
  return S->L->body.model->energy(&S->L->body, S->q[0], S->p[0], S->work) +
         S->L->body.model->energy(&S->L->body, S->q[1], S->p[1], S->work) + S->epair;
}

/* total momentum (x, y) and angular momentum about the origin */
static void moments(const struct pairrun *S, double P[3])
{
  const int N = S->N;
  P[0] = P[1] = P[2] = 0;
  for (int b = 0; b < 2; b++)
    for (int k = 0; k < N; k++) {
      P[0] += S->p[b][k];
      P[1] += S->p[b][N + k];
      P[2] += S->q[b][k] * S->p[b][N + k] - S->q[b][N + k] * S->p[b][k];
    }
}

static double com_vy(const struct pairrun *S, int b)
{
  double s = 0;
  for (int k = 0; k < S->N; k++) s += S->p[b][S->N + k];
  return s / S->N;
}

/* Disk 1 below YM moving up at v/2, disk 2 its mirror image moving down, plus (ux, uy) on both. */
static void setup(struct pairrun *S, const struct di_lattice *L, double v, double ux, double uy)
{
  memset(S, 0, sizeof *S);
  S->L = L;
  S->N = L->npoints;
  const int N = S->N;
  struct di_error err;
  if (di_pair_law_init(&S->law, 0.5 * A0, A0, 1.0, 30.0, &err)) { printf("FAIL: %s\n", err.msg); exit(1); }
  S->cells = di_pair_cells_alloc();
  S->mirror = malloc(sizeof(int) * N);
  for (int k = 0; k < N; k++)
    for (int j = 0; j < N; j++)
      if (L->x0[j] == L->x0[k] && L->y0[j] == -L->y0[k]) S->mirror[k] = j;
  const size_t n = 2 * (size_t)N + DI_PAD;
  for (int b = 0; b < 2; b++) {
    S->q[b] = calloc(n, sizeof(double)); S->p[b] = calloc(n, sizeof(double)); S->f[b] = calloc(n, sizeof(double));
  }
  S->work = calloc(L->body.model->work_size(&L->body) + DI_PAD, sizeof(double));
  double ymax = -INFINITY;
  for (int k = 0; k < N; k++) ymax = fmax(ymax, L->y0[k]);
  const double yc = YM - 0.5 * (S->law.rc + 0.01) - ymax;   /* top of disk 1 and bottom of disk 2 rc + 0.01 apart */
  for (int k = 0; k < N; k++) {
    S->q[0][k] = L->x0[k];
    S->q[0][N + k] = yc + L->y0[k];
    S->q[1][k] = L->x0[k];
    S->q[1][N + k] = 2 * YM - (yc - L->y0[k]);   /* point k of disk 2 mirrors point mirror^-1(k) of disk 1 */
    S->p[0][k] = ux; S->p[0][N + k] = 0.5 * v + uy;
    S->p[1][k] = ux; S->p[1][N + k] = -0.5 * v + uy;
  }
}

static void teardown(struct pairrun *S)
{
  di_pair_cells_free(S->cells);
  free(S->mirror); free(S->work);
  for (int b = 0; b < 2; b++) { free(S->q[b]); free(S->p[b]); free(S->f[b]); }
}

/* max over points of the distance between disk 2 and the mirror image of disk 1 (positions) */
static double mirror_error(const struct pairrun *S)
{
  const int N = S->N;
  double m = 0;
  for (int k = 0; k < N; k++) {
    const int j = S->mirror[k];
    m = fmax(m, fabs(S->q[1][j] - S->q[0][k]) + fabs(S->q[1][N + j] - (2 * YM - S->q[0][N + k])));
  }
  return m;
}

static struct pair_out run(const struct di_lattice *L, double v, double ux, double uy, double dt)
{
  struct pairrun S;
  setup(&S, L, v, ux, uy);
  struct pair_out o = { 0 };
  const size_t n = 2 * (size_t)S.N;
  forces(&S);
  o.e0 = energy(&S);
  double M0[3], M1[3];
  moments(&S, M0);
  const double vrel_in = com_vy(&S, 1) - com_vy(&S, 0);
  int touched = 0;
  for (int step = 1; step < 1000000; step++) {
    for (int b = 0; b < 2; b++) for (size_t i = 0; i < n; i++) S.p[b][i] += 0.5 * dt * S.f[b][i];
    for (int b = 0; b < 2; b++) for (size_t i = 0; i < n; i++) S.q[b][i] += dt * S.p[b][i];
    forces(&S);
    for (int b = 0; b < 2; b++) for (size_t i = 0; i < n; i++) S.p[b][i] += 0.5 * dt * S.f[b][i];
    o.energy_err = fmax(o.energy_err, fabs(energy(&S) - o.e0));
    if (ux == 0.0 && uy == 0.0) o.mirror_err = fmax(o.mirror_err, mirror_error(&S));
    moments(&S, M1);
    o.dP = fmax(o.dP, fabs(M1[0] - M0[0]) + fabs(M1[1] - M0[1]));
    o.dL = fmax(o.dL, fabs(M1[2] - M0[2]));
    touched |= S.npairs > 0;
    if (touched && S.npairs == 0 && com_vy(&S, 1) - com_vy(&S, 0) > 0) { o.steps = step; break; }
  }
  o.e = (com_vy(&S, 1) - com_vy(&S, 0)) / -vrel_in;
  teardown(&S);
  return o;
}

int main(void)
{
  struct di_lattice_params lp = { .radius = RDISK, .theta = 0.0, .a0 = A0, .wall = DI_WALL_ALL };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&lp, &L, &err)) { printf("FAIL: %s\n", err.msg); return 1; }
  const double v = 0.2;   /* relative speed: each disk at 0.1 c */
  struct pair_out a = run(L, v, 0, 0, 0.02), b = run(L, v, 0, 0, 0.01);
  printf("A-A head-on, R = %g (%d points each), v_rel = %g: e = %.12f (dt 0.02), %.12f (dt 0.01); max |dE| %.3g, %.3g "
         "(E0 %.4g); %d steps\n", RDISK, L->npoints, v, a.e, b.e, a.energy_err, b.energy_err, a.e0, b.steps);
  char what[200];
  const double ratio = a.energy_err / b.energy_err;
  snprintf(what, sizeof what, "energy error O(dt^2): ratio %.3f in [3, 5.3], max |dE|/E0 = %.2g at dt 0.01", ratio,
           b.energy_err / b.e0);
  test_true(ratio >= 3 && ratio <= 5.3 && b.energy_err / b.e0 < 1e-5, what);
  const double Pscale = L->npoints * v, Lscale = Pscale * YM;
  snprintf(what, sizeof what, "total momentum conserved to round-off (max |dP| %.2g, scale %.3g)", b.dP, Pscale);
  test_true(b.dP <= 1e-13 * Pscale, what);
  snprintf(what, sizeof what, "angular momentum conserved to round-off (max |dL| %.2g, scale %.3g)", b.dL, Lscale);
  test_true(b.dL <= 1e-13 * Lscale, what);
  snprintf(what, sizeof what, "mirror images stay mirror-symmetric: max position error %.2g <= 1e-12", b.mirror_err);
  test_true(b.mirror_err <= 1e-12, what);
  struct pair_out g = run(L, v, 0.03, 0.02, 0.01);
  snprintf(what, sizeof what, "Galilean invariance: e = %.12f with both disks moving by (0.03, 0.02), |diff| %.2g", g.e,
           fabs(g.e - b.e));
  test_true(fabs(g.e - b.e) <= 1e-10 && b.e > 0.5 && b.e < 1.0, what);
  test_true(g.dP <= 1e-13 * Pscale, "moving frame: momentum conserved");
  di_lattice_free(L);
  return test_summary();
}
