/* One model B impact (437 preset: nmax = kmax = 30, 424 modes, a0 = 500/R,
 * v = 0.1c, sym4, dt = 5e-3 R/c, plain loops), timed in CPU seconds of the
 * calling thread (CLOCK_THREAD_CPUTIME_ID) as well as wall seconds, so a run
 * on a loaded machine still compares like with like.  Written against the API
 * that both the fused-wall code (before issue 10's contact laws) and the
 * contact-law code export, so the same source builds against either library
 * (bench/README.md, "Model B impact through the contact law").
 * Usage: bench_modal_impact [repeats] [nmax]   (default 15, 30); prints one line
 * "cpu_median wall_median e steps". */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "diskimpact/error.h"
#include "diskimpact/impact.h"
#include "diskimpact/integrate.h"
#include "diskimpact/modal.h"

static int cmpd(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmpd);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double cpu_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
  di_gsl_quiet();
  int reps = argc > 1 ? atoi(argv[1]) : 15, nmax = argc > 2 ? atoi(argv[2]) : 30;
  if (reps < 1) reps = 1;
  double *tc = malloc(sizeof(double) * reps), *tw = malloc(sizeof(double) * reps);
  struct di_error err;
  struct di_modal_params mp = { .nmax = nmax, .kmax = nmax, .sigma = 1.0 / 3.0, .a0 = 500.0 };
  struct di_modal *m;
  if (di_modal_create(&mp, &m, &err)) { printf("%s\n", err.msg); return 1; }
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find("sym4");
  o.dt = 5e-3;
  o.v = 0.1;
  struct di_impact_result res;
  for (int r = 0; r < reps; r++) {
    double c0 = cpu_seconds();
    if (di_impact_run((struct di_body *)m, &o, &res, &err)) { printf("%s\n", err.msg); return 1; }
    tc[r] = cpu_seconds() - c0;
    tw[r] = res.elapsed_s;
  }
  printf("%.5f %.5f %.15g %zu\n", median(tc, reps), median(tw, reps), res.e, res.steps);
  di_modal_free(m);
  free(tc);
  free(tw);
  return 0;
}
