/* Model A's force kernel on large disks (the threaded pass, R >= 55 d0):
 *  - bitwise the same force on 1 and on 2 threads (the phase-2 accumulation
 *    keeps the serial order of every point's terms), with and without
 *    spring disorder, for both wall modes;
 *  - equal to an independent bond-by-bond route (the segment list, sqrt and
 *    divide, no SIMD) to 1e-12 of the largest force component;
 *  - the drift (flow0) is element-wise, so its threaded loop is bitwise too;
 *  - whole integrator steps in one parallel region (the team step, scheme.c: force,
 *    wall pass, kicks and drifts of every stage with barriers between them) give
 *    bitwise the states, forces and wall observables of the serial steps on 2 and 3
 *    threads, for verlet, sym4 and rkn4, and the same force count, with the split of the points
 *    that follows the threads' measured speeds and with fixed uneven splits (boundaries moved);
 *  - all of it for the portable kernel as well (DI_KERNEL=generic, in a child). */
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "diskimpact/integrate.h"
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

/* nsteps steps of scheme sc from the same start on nt threads into s (allocated by the caller). */
/* orient 0: the disk as built (its first rows, thread 0's slab, at the wall); 1: upside down (the
 * last rows at the wall: the team force's wall pass continues on them, force.c); 2: turned by 90
 * degrees (points of every slab within reach) */
static void run_steps(const struct di_body *b, const struct di_lattice *L, const char *sc, int nt, int nsteps,
                      struct di_state *s, struct di_wall *w, double *ycom, int orient)
{
  const int N = L->npoints;
  struct di_rng rng;
  di_rng_init(&rng, 5, 0);
  for (int k = 0; k < N; k++) {   /* the lowest points within reach of the wall, moving in, thermal noise */
    s->q[k] = orient == 2 ? L->y0[k] : L->x0[k];
    s->q[N + k] = (orient == 0 ? L->y0[k] : orient == 1 ? -L->y0[k] : L->x0[k]) + L->par.radius + 0.01;
    s->p[k] = 0.05 * di_rng_normal(&rng);
    s->p[N + k] = -0.2 + 0.05 * di_rng_normal(&rng);
  }
  s->f_valid = 0;
  s->force_evals = 0;
  s->t = 0;
  struct di_stepper st = { 0 };
  struct di_error err;
  if (di_stepper_init(&st, di_scheme_find(sc), b, &err)) exit(1);
  omp_set_num_threads(nt);
  for (int i = 0; i < nsteps; i++) di_step(&st, b, s, 5e-3);
  b->model->observed(b, s, w, ycom);
  di_stepper_free(&st);
}

static void check_steps(double disorder)
{
  struct di_lattice_params p = { .radius = 60, .theta = 0.2, .a0 = 100, .wall = DI_WALL_ALL, .kappa_disorder = disorder,
                                 .disorder_seed = 4 };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) exit(1);
  const struct di_body *b = &L->body;
  struct di_state s1, s2;
  if (di_state_alloc(&s1, b, &err) || di_state_alloc(&s2, b, &err)) exit(1);
  test_true(b->model->team && b->model->team(b), "R = 60: the model takes team steps (DI_INNER_THREADS=1, >= 2 threads)");
  const char *schemes[] = { "verlet", "sym4", "rkn4" };
  char what[200];
  const char *orients[] = { "", ", upside down", ", turned by 90 degrees" };
  for (int isc = 0; isc < 6; isc++) {
    struct di_wall w1, w2;
    double y1, y2;
    /* sym4 for the turned disks; the last: upside down in a field (the slabs far from the wall
     * take the field at once, the one on the wall after thread 0's law) */
    const int orient = isc < 3 ? 0 : isc < 5 ? isc - 2 : 1, sci = isc < 3 ? isc : 1;
    L->body.g = isc == 5 ? 2e-3 : 0.0;
    run_steps(b, L, schemes[sci], 1, 60, &s1, &w1, &y1, orient);
    test_true(w1.force > 0.0, "  (the disk is in contact with the wall at the end of the steps)");
    for (int nt = 2; nt <= 3; nt++)
      for (int split = nt == 2 ? 0 : 1; split < 2; split++) {   /* the measured split (2 threads), then a fixed uneven one */
        /* thread 0 holds 1/3 of the points on 2 threads; 2/9, 4/9, 1/3 on 3 (boundaries moved
         * away from the even split's rows) */
        const double w[3] = { nt == 2 ? 1.0 : 2.0, nt == 2 ? 2.0 : 4.0, 3.0 };
        di_team_split_fix(split ? w : NULL, nt);
        run_steps(b, L, schemes[sci], nt, 60, &s2, &w2, &y2, orient);
        di_team_split_fix(NULL, 0);
        double frac[8];
        const int got = di_team_last(DI_TEAM_FORCE, frac, NULL);
        double sfrac[8];
        di_team_last(DI_TEAM_SHARE, sfrac, NULL);
        snprintf(what, sizeof what, "team step, %s%s%s, disorder %g, %d threads, %s split (thread 0 holds %.3f): q, p, f bitwise "
                 "the serial steps'", schemes[sci], orients[orient], L->body.g != 0.0 ? ", field g = 2e-3" : "", disorder, nt,
                 split ? "uneven" : "measured", frac[0]);
        const size_t nb = sizeof(double) * b->n;   /* q, p, f: each its own run of cache lines (di_state_alloc) */
        test_true(memcmp(s1.q, s2.q, nb) == 0 && memcmp(s1.p, s2.p, nb) == 0 && memcmp(s1.f, s2.f, nb) == 0 &&
                  s1.f_valid == s2.f_valid, what);
        test_true(s1.force_evals == s2.force_evals, "  ... the same number of force evaluations");
        test_true(memcmp(&w1, &w2, sizeof w1) == 0 && memcmp(&y1, &y2, sizeof y1) == 0,
                  "  ... wall energy, force, lowest point and COM height bitwise");
        if (split)   /* the fixed weights reached the shares (rounded to row starts: a row is < 2% of the points) */
          test_true(got == nt && fabs(frac[0] - w[0] / (w[0] + w[1] + (nt == 3 ? w[2] : 0.0))) < 0.02 && sfrac[0] == frac[0],
                    "  ... the boundaries moved to the fixed split");
      }
  }
  L->body.g = 0.0;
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
    check_steps(0.0);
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
  check_steps(0.0);
  check_steps(0.2);
  return test_summary();
}
