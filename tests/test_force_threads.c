/* Model A's force kernel on large disks (the threaded pass, R >= 55 d0):
 *  - bitwise the same force on 1 and on 2 threads (the phase-2 accumulation
 *    keeps the serial order of every point's terms), with and without
 *    spring disorder, for both wall modes;
 *  - equal to an independent bond-by-bond route (the segment list, sqrt and
 *    divide, no SIMD) to 1e-12 of the largest force component;
 *  - the drift (flow0) is element-wise, so its threaded loop is bitwise too;
 *  - all of it for the portable kernel as well (DI_KERNEL=generic, in a child). */
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "diskimpact/lattice.h"
#include "diskimpact/rng.h"
#include "test_util.h"

static void reference_force(const struct di_lattice *L, const double *q, double *f)
{
  const int N = L->npoints;
  const double *x = q, *y = q + N;
  memset(f, 0, sizeof(double) * 2 * (size_t)N);
  const double *kb = L->kbond;
  for (int sg = 0; sg < L->nseg; sg++) {
    const struct di_bond_seg *s = &L->seg[sg];
    for (int k = 0; k < s->len; k++) {
      int i = s->a + k, j = s->b + k;
      double dx = x[j] - x[i], dy = y[j] - y[i], r = sqrt(dx * dx + dy * dy);
      double c = (kb ? kb[k] : 1.0) * (r - 1.0) / r;
      f[i] += c * dx;
      f[N + i] += c * dy;
      f[j] -= c * dx;
      f[N + j] -= c * dy;
    }
    if (kb) kb += s->len;
  }
  const double a0 = L->body.a0, V0 = L->body.wall_v;
  for (int k = 0; k < N; k++) {
    int rim = 0;
    for (int r = 0; r < L->nrim; r++) rim |= L->rim[r] == k;
    if (L->par.wall == DI_WALL_ALL || rim) f[N + k] += a0 * V0 * exp(-a0 * y[k]);
  }
}

static void check(double disorder, int wall)
{
  struct di_lattice_params p = { .radius = 60, .theta = 0.3, .a0 = 100, .wall = wall, .kappa_disorder = disorder,
                                 .disorder_seed = 3 };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) exit(1);
  const struct di_body *b = &L->body;
  const int N = L->npoints;
  struct di_state s1, s2;
  if (di_state_alloc(&s1, b, &err) || di_state_alloc(&s2, b, &err)) exit(1);
  struct di_rng rng;
  di_rng_init(&rng, 11, 0);
  for (int k = 0; k < N; k++) {   /* strained, disordered, the lowest points within reach of the wall */
    s1.q[k] = 0.97 * L->x0[k] + 0.02 * di_rng_normal(&rng);
    s1.q[N + k] = 0.97 * (L->y0[k] + p.radius) + 0.02 * di_rng_normal(&rng) + 0.05;
  }
  memcpy(s2.q, s1.q, sizeof(double) * b->n);
  omp_set_num_threads(1);
  b->model->force(b, s1.q, s1.f, s1.work);
  char what[200];
  for (int nt = 2; nt <= 3; nt++) {   /* 3: slab bounds not at the middle row, two seams */
    memset(s2.f, 0xAB, sizeof(double) * b->n);
    omp_set_num_threads(nt);
    b->model->force(b, s2.q, s2.f, s2.work);
    snprintf(what, sizeof what, "R = 60 (%d points), disorder %g, wall %s: force bitwise equal on 1 and %d threads", N,
             disorder, wall == DI_WALL_ALL ? "all" : "rim", nt);
    test_true(memcmp(s1.f, s2.f, sizeof(double) * b->n) == 0, what);
  }
  /* at rest most bond forces are exact zeros of either sign: the signs must match too */
  for (int k = 0; k < N; k++) {
    s2.q[k] = L->x0[k];
    s2.q[N + k] = L->y0[k] + p.radius + 0.05;
  }
  omp_set_num_threads(1);
  b->model->force(b, s2.q, s1.f, s1.work);
  omp_set_num_threads(2);
  b->model->force(b, s2.q, s2.f, s2.work);
  test_true(memcmp(s1.f, s2.f, sizeof(double) * b->n) == 0, "  ... and at rest (signed zeros), 1 against 2 threads");
  memcpy(s2.q, s1.q, sizeof(double) * b->n);
  b->model->force(b, s2.q, s2.f, s2.work);
  double *fr = malloc(sizeof(double) * b->n), dmax = 0.0, fmax = 0.0;
  reference_force(L, s1.q, fr);
  for (size_t i = 0; i < b->n; i++) {
    if (fabs(fr[i] - s2.f[i]) > dmax) dmax = fabs(fr[i] - s2.f[i]);
    if (fabs(fr[i]) > fmax) fmax = fabs(fr[i]);
  }
  snprintf(what, sizeof what, "  ... and equal to the bond-by-bond route to 1e-12 of max |f| (max |f| = %.3g)", fmax);
  test_abs(dmax / fmax, 0.0, 1e-12, what);
  test_true(fmax > 1e-3, "  ... the configuration is strained (max |f| > 1e-3)");
  /* drift */
  for (size_t i = 0; i < b->n; i++) s1.p[i] = s2.p[i] = fr[i];
  omp_set_num_threads(1);
  b->model->flow0(b, 0.37, s1.q, s1.p);
  omp_set_num_threads(2);
  b->model->flow0(b, 0.37, s2.q, s2.p);
  test_true(memcmp(s1.q, s2.q, sizeof(double) * b->n) == 0, "  ... drift bitwise equal on 1 and 2 threads");
  free(fr);
  di_state_free(&s1);
  di_state_free(&s2);
  di_lattice_free(L);
}

int main(void)
{
  /* threads inside the force pass whatever the machine's load (the default skips them on busy cores) */
  setenv("DI_INNER_THREADS", "1", 1);
  /* the portable kernel too (what CPUs without AVX-512 run): in a child, before any force call */
  fflush(stdout);
  pid_t pid = fork();
  if (pid == 0) {
    setenv("DI_KERNEL", "generic", 1);
    printf("-- portable kernel (DI_KERNEL=generic)\n");
    check(0.0, DI_WALL_ALL);
    check(0.2, DI_WALL_ALL);
    fflush(stdout);
    _exit(test_summary() ? 1 : 0);
  }
  int st = 0;
  waitpid(pid, &st, 0);
  test_true(pid > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0, "portable kernel: all checks passed (child process)");
  printf("-- the kernel this CPU picks\n");
  check(0.0, DI_WALL_ALL);
  check(0.2, DI_WALL_ALL);
  check(0.0, DI_WALL_RIM);
  return test_summary();
}
