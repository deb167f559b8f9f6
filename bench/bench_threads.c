/* Threads inside one large model-A impact: time per sym4 step (3 forces, 4
 * kicks, 3 drifts) of a disk pressed on the wall, and per force evaluation
 * alone, on 1 and on 2 threads, interleaved (1, 2, 1, 2, ...) so both see the
 * same machine load; medians.  The 1-minute load average is printed first.  The 2-thread
 * columns take the team step's measured split (scheme.c); each repetition also runs 2 threads
 * with the even split (di_team_split_fix) between the two, reported on a '#' line per radius
 * with the measured split's share of thread 0 and the threads' busy times (barrier waits excluded).
 * usage: bench_threads [reps] [steps] [radius ...] (default radii 20 60 80; prints a table; CPU columns: process CPU time
 * per step, all threads; with OMP_WAIT_POLICY=passive waiting threads sleep, so 2 over 1
 * is the work the second thread adds)
 * Each repetition ends with a control (session 7): two independent disks of the same radius at
 * once, one per OpenMP thread, each stepped serially on its own state (nothing shared); its time
 * per step (the slower thread's) over the 1-thread column's is how much the two cores slow each
 * other down at that moment (1.0 on free, equal cores; this VM's vCPUs sometimes run each other
 * at 0.6).  Unequal cores read above 1 too when the 1-thread column ran on the faster one: at
 * idle 1.26-1.30 with thread 0 on CPU 0, 0.98 with it on CPU 1 (bench/README.md, end of
 * session 7), so compare both placements.  The '#' line gives it and the team step's speed-up
 * in the repetitions whose control was below 1.1. */
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "diskimpact/clock.h"
#include "diskimpact/integrate.h"
#include "diskimpact/lattice.h"
#include "diskimpact/rng.h"

/* CPU seconds of the process (all threads): what 2 threads add over 1 on a shared machine */
static double cpu_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Seconds per sym4 step of a disk like bench's on the calling thread, serial steps (inside a
 * parallel region: no team), its own lattice and state (touched first by this thread). */
static double serial_step_s(const struct di_lattice_params *par, int steps)
{
  struct di_lattice *L;
  struct di_error err;
  struct di_state s;
  struct di_stepper st = { 0 };
  if (di_lattice_create(par, &L, &err)) return -1.0;
  const struct di_body *b = &L->body;
  const int N = L->npoints;
  if (di_state_alloc(&s, b, &err) || di_stepper_init(&st, di_scheme_find("sym4"), b, &err)) return -1.0;
  for (int k = 0; k < N; k++) {
    s.q[k] = L->x0[k];
    s.q[N + k] = L->y0[k] + par->radius + 0.02;
    s.p[k] = 0.0;
    s.p[N + k] = -0.1;
  }
  for (int i = 0; i < 10; i++) di_step(&st, b, &s, 5e-3);
  const double t0 = di_clock_seconds();
  for (int i = 0; i < steps; i++) di_step(&st, b, &s, 5e-3);
  const double t = (di_clock_seconds() - t0) / steps;
  di_stepper_free(&st);
  di_state_free(&s);
  di_lattice_free(L);
  return t;
}

/* The control: two independent disks at once, one per thread; the slower thread's seconds per step. */
static double indep_step_s(const struct di_lattice_params *par, int steps)
{
  double t[2] = { 0.0, 0.0 };
  omp_set_num_threads(2);
#pragma omp parallel num_threads(2)
  t[omp_get_thread_num() & 1] = serial_step_s(par, steps);
  return t[0] > t[1] ? t[0] : t[1];
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
  int reps = argc > 1 ? atoi(argv[1]) : 7, steps = argc > 2 ? atoi(argv[2]) : 200;
  double radii[8] = { 20, 60, 80 };
  int nr = 3;
  if (argc > 3) {   /* radii given */
    nr = 0;
    for (int i = 3; i < argc && nr < 8; i++) radii[nr++] = atof(argv[i]);
  }
  double la = -1.0;
  getloadavg(&la, 1);
  printf("# load average (1 min) at start: %.2f\n", la);
  printf("radius_d0,points,us_per_step_1thread,us_per_step_2threads,speedup_median,speedup_of_medians,"
         "us_per_force_1thread,us_per_force_2threads,force_speedup_of_medians,cpu_us_per_step_1thread,cpu_us_per_step_2threads,cpu_ratio_2_over_1\n");
  for (int ir = 0; ir < nr; ir++) {
    struct di_lattice_params par = { .radius = radii[ir], .theta = 0.0436, .a0 = 100.0, .wall = DI_WALL_ALL };
    struct di_lattice *L;
    struct di_error err;
    if (di_lattice_create(&par, &L, &err)) { fprintf(stderr, "%s\n", err.msg); return 1; }
    const struct di_body *b = &L->body;
    const int N = L->npoints;
    struct di_state s;
    struct di_stepper st = { 0 };
    if (di_state_alloc(&s, b, &err) || di_stepper_init(&st, di_scheme_find("sym4"), b, &err)) return 1;
    double *q0 = malloc(sizeof(double) * 2 * b->n);
    for (int k = 0; k < N; k++) {   /* in contact: lowest point a few 1/a0 above the wall, moving in */
      q0[k] = L->x0[k];
      q0[N + k] = L->y0[k] + par.radius + 0.02;
      q0[b->n + k] = 0.0;
      q0[b->n + N + k] = -0.1;
    }
    double *t1 = malloc(sizeof(double) * reps), *t2 = malloc(sizeof(double) * reps), *sp = malloc(sizeof(double) * reps);
    double *f1 = malloc(sizeof(double) * reps), *f2 = malloc(sizeof(double) * reps);
    double *c1 = malloc(sizeof(double) * reps), *c2 = malloc(sizeof(double) * reps);
    double *te = malloc(sizeof(double) * reps), *spe = malloc(sizeof(double) * reps);
    double *fr0 = malloc(sizeof(double) * reps), *bz0 = malloc(sizeof(double) * reps), *bz1 = malloc(sizeof(double) * reps);
    double *fs0 = malloc(sizeof(double) * reps), *bs0 = malloc(sizeof(double) * reps), *bs1 = malloc(sizeof(double) * reps);
    double *ctl = malloc(sizeof(double) * reps), *spq = malloc(sizeof(double) * reps);
    int nq = 0;
    for (int r = 0; r < reps; r++) {
      for (int o = 0; o < 3; o++) {   /* 1 thread, 2 threads with the even split (nt 0, di_team_split_fix), the measured split */
        const int nt = o == 0 ? 1 : o == 1 ? 0 : 2;
        memcpy(s.q, q0, sizeof(double) * b->n);
        memcpy(s.p, q0 + b->n, sizeof(double) * b->n);
        s.f_valid = 0;
        omp_set_num_threads(nt == 0 ? 2 : nt);
        const double even[2] = { 1.0, 1.0 };
        di_team_split_fix(nt == 0 ? even : NULL, 2);
        double t0 = di_clock_seconds(), u0 = cpu_now(), bz[4] = { 0, 0, 0, 0 }, fr[2] = { 0, 0 };
        for (int i = 0; i < steps; i++) {
          di_step(&st, b, &s, 5e-3);
          double fi[8], bi[8];
          for (int pass = 0; pass < 2; pass++)   /* DI_TEAM_FORCE, DI_TEAM_SHARE */
            if (nt == 2 && di_team_last(pass, fi, bi) == 2) {
              fr[pass] += fi[0] / steps;
              bz[2 * pass] += bi[0] / steps;
              bz[2 * pass + 1] += bi[1] / steps;
            }
        }
        double t = (di_clock_seconds() - t0) / steps, u = (cpu_now() - u0) / steps;
        di_team_split_fix(NULL, 0);
        if (nt == 0) {
          te[r] = t;
          spe[r] = t1[r] / t;
          continue;
        }
        if (nt == 1) c1[r] = u; else c2[r] = u;
        if (nt == 1) t1[r] = t;
        else {
          t2[r] = t;
          sp[r] = t1[r] / t;
          fr0[r] = fr[0];
          fs0[r] = fr[1];
          bz0[r] = bz[0];
          bz1[r] = bz[1];
          bs0[r] = bz[2];
          bs1[r] = bz[3];
        }
        t0 = di_clock_seconds();
        for (int i = 0; i < 3 * steps; i++) b->model->force(b, s.q, s.f, s.work);
        t = (di_clock_seconds() - t0) / (3 * steps);
        if (nt == 1) f1[r] = t; else f2[r] = t;
      }
      ctl[r] = indep_step_s(&par, steps) / t1[r];
      if (ctl[r] < 1.1) spq[nq++] = sp[r];
    }
    qsort(t1, reps, sizeof(double), cmp);
    qsort(t2, reps, sizeof(double), cmp);
    qsort(sp, reps, sizeof(double), cmp);
    qsort(f1, reps, sizeof(double), cmp);
    qsort(f2, reps, sizeof(double), cmp);
    qsort(c1, reps, sizeof(double), cmp);
    qsort(c2, reps, sizeof(double), cmp);
    qsort(te, reps, sizeof(double), cmp);
    qsort(spe, reps, sizeof(double), cmp);
    qsort(fr0, reps, sizeof(double), cmp);
    qsort(bz0, reps, sizeof(double), cmp);
    qsort(bz1, reps, sizeof(double), cmp);
    qsort(fs0, reps, sizeof(double), cmp);
    qsort(bs0, reps, sizeof(double), cmp);
    qsort(bs1, reps, sizeof(double), cmp);
    qsort(ctl, reps, sizeof(double), cmp);
    qsort(spq, nq, sizeof(double), cmp);
    printf("%g,%d,%.2f,%.2f,%.3f,%.3f,%.2f,%.2f,%.3f,%.2f,%.2f,%.3f\n", radii[ir], N, 1e6 * t1[reps / 2], 1e6 * t2[reps / 2], sp[reps / 2],
           t1[reps / 2] / t2[reps / 2], 1e6 * f1[reps / 2], 1e6 * f2[reps / 2], f1[reps / 2] / f2[reps / 2], 1e6 * c1[reps / 2],
           1e6 * c2[reps / 2], c2[reps / 2] / c1[reps / 2]);
    if (fr0[reps / 2] > 0.0)
      printf("#   R = %g: 2 threads, even split %.2f us per step (speed-up %.3f, median of pairs); measured split: thread 0 "
             "holds %.3f of the force pass, busy %.2f / %.2f us per step on threads 0 / 1, and %.3f of the kicks and drifts, "
             "busy %.2f / %.2f us (medians)\n",
             radii[ir], 1e6 * te[reps / 2], spe[reps / 2], fr0[reps / 2], 1e6 * bz0[reps / 2], 1e6 * bz1[reps / 2],
             fs0[reps / 2], 1e6 * bs0[reps / 2], 1e6 * bs1[reps / 2]);
    printf("#   R = %g: control, two independent disks at once: %.3f (%.3f-%.3f) x the 1-thread time per step; team "
           "speed-up in the %d of %d repetitions with control < 1.1: %s",
           radii[ir], ctl[reps / 2], ctl[0], ctl[reps - 1], nq, reps, nq ? "" : "none\n");
    if (nq) printf("median %.3f (%.3f-%.3f)\n", spq[nq / 2], spq[0], spq[nq - 1]);
    free(ctl); free(spq);
    free(te); free(spe); free(fr0); free(bz0); free(bz1); free(fs0); free(bs0); free(bs1);
    free(t1); free(t2); free(sp); free(f1); free(f2); free(c1); free(c2); free(q0);
    di_stepper_free(&st);
    di_state_free(&s);
    di_lattice_free(L);
  }
  return 0;
}
