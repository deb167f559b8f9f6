/* Force-kernel benchmark: ns per bond of model A's spring + wall force,
 * median of repeated timings, for several disk sizes.
 * usage: bench_kernel [reps]   (prints a table) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "diskimpact/lattice.h"
#include "diskimpact/rng.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
  int reps = argc > 1 ? atoi(argv[1]) : 15;
  const double radii[] = { 20, 40, 80 };
  printf("radius_d0,points,bonds,evals_per_rep,ns_per_bond_median,ns_per_bond_min,ns_per_eval_median\n");
  for (int ir = 0; ir < 3; ir++) {
    struct di_lattice_params par = { .radius = radii[ir], .theta = 0.1, .a0 = 100.0, .wall = DI_WALL_ALL };
    struct di_lattice *L;
    struct di_error err;
    if (di_lattice_create(&par, &L, &err)) { fprintf(stderr, "%s\n", err.msg); return 1; }
    const struct di_body *b = &L->body;
    struct di_state s;
    di_state_alloc(&s, b, &err);
    struct di_rng rng;
    di_rng_init(&rng, 7, 0);
    const int N = L->npoints;
    /* strained, slightly disordered configuration touching the wall */
    for (int k = 0; k < N; k++) {
      s.q[k] = 0.98 * L->x0[k] + 0.01 * di_rng_normal(&rng);
      s.q[N + k] = 0.98 * (L->y0[k] + par.radius) + 0.01 * di_rng_normal(&rng);
    }
    int evals = (int)(2e8 / L->nbonds);
    if (evals < 10) evals = 10;
    double *t = malloc(sizeof(double) * reps);
    double sink = 0;
    for (int r = 0; r < reps; r++) {
      double t0 = now_s();
      for (int e = 0; e < evals; e++) {
        b->model->force(b, s.q, s.f, s.work);
        sink += s.f[e % N];
      }
      t[r] = (now_s() - t0) / evals;
    }
    qsort(t, reps, sizeof(double), cmp);
    printf("%g,%d,%d,%d,%.4f,%.4f,%.1f\n", radii[ir], N, L->nbonds, evals, 1e9 * t[reps / 2] / L->nbonds,
           1e9 * t[0] / L->nbonds, 1e9 * t[reps / 2]);
    if (sink == 12345.678) printf("#\n");
    free(t);
    di_state_free(&s);
    di_lattice_free(L);
  }
  return 0;
}
