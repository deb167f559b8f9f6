/* The control experiment of bench/README.md "Session 7: thr3": does work on the two cores of one
 * process slow each other down when it shares nothing?  A model-A disk of radius R pressed on the
 * wall, sym4 steps on one thread (the team step off), first alone, then two independent disks at
 * once, one per OpenMP thread of the same process (each allocates and touches its own state);
 * then the same for a disk of radius R / sqrt(2) (half the points: what each thread of a team
 * step holds).  Medians of reps runs, us per step.
 * usage: bench_indep [reps] [steps] [radius]   (run with DI_INNER_THREADS=0) */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "diskimpact/clock.h"
#include "diskimpact/integrate.h"
#include "diskimpact/lattice.h"

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* us per sym4 step of one disk of radius R on the calling thread (20 steps of warm-up) */
static double run(double R, int steps)
{
  struct di_lattice_params par = { .radius = R, .theta = 0.0436, .a0 = 100.0, .wall = DI_WALL_ALL };
  struct di_lattice *L;
  struct di_error err;
  struct di_state s;
  struct di_stepper st = { 0 };
  if (di_lattice_create(&par, &L, &err)) { fprintf(stderr, "%s\n", err.msg); exit(1); }
  const struct di_body *b = &L->body;
  const int N = L->npoints;
  if (di_state_alloc(&s, b, &err) || di_stepper_init(&st, di_scheme_find("sym4"), b, &err)) exit(1);
  for (int k = 0; k < N; k++) {
    s.q[k] = L->x0[k];
    s.q[N + k] = L->y0[k] + R + 0.02;
    s.p[k] = 0.0;
    s.p[N + k] = -0.1;
  }
  for (int i = 0; i < 20; i++) di_step(&st, b, &s, 5e-3);
  const double t0 = di_clock_seconds();
  for (int i = 0; i < steps; i++) di_step(&st, b, &s, 5e-3);
  const double t = 1e6 * (di_clock_seconds() - t0) / steps;
  di_stepper_free(&st);
  di_state_free(&s);
  di_lattice_free(L);
  return t;
}

int main(int argc, char **argv)
{
  const int reps = argc > 1 ? atoi(argv[1]) : 5, steps = argc > 2 ? atoi(argv[2]) : 200;
  const double R0 = argc > 3 ? atof(argv[3]) : 60.0;
  if (reps < 1 || reps > 64 || steps < 1) { fprintf(stderr, "usage: bench_indep [reps 1-64] [steps] [radius]\n"); return 2; }
  double la = -1.0;
  getloadavg(&la, 1);
  printf("# load average (1 min) at start: %.2f\n", la);
  printf("radius_d0,us_per_step_alone,us_per_step_thread0_both_busy,us_per_step_thread1_both_busy\n");
  for (int ir = 0; ir < 2; ir++) {
    const double R = ir == 0 ? R0 : R0 / sqrt(2.0);
    double a[64], t0[64], t1[64];
    for (int r = 0; r < reps; r++) {
      a[r] = run(R, steps);
      double t[2] = { 0.0, 0.0 };
#pragma omp parallel num_threads(2)
      t[omp_get_thread_num() & 1] = run(R, steps);
      t0[r] = t[0];
      t1[r] = t[1];
    }
    qsort(a, reps, sizeof(double), cmp);
    qsort(t0, reps, sizeof(double), cmp);
    qsort(t1, reps, sizeof(double), cmp);
    printf("%.4g,%.2f,%.2f,%.2f\n", R, a[reps / 2], t0[reps / 2], t1[reps / 2]);
  }
  return 0;
}
