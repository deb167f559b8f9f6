/* Model B timings (medians): mode-table build, one impact at v = 0.1 c for
 * the 437 and 1189 presets (424 and 1166 modes), plain loops vs cblas_dgemv
 * for the node x harmonic products.  Single thread (OpenBLAS pinned to 1).
 * Usage: bench_modal [repeats]   (default 7) */
#define _GNU_SOURCE 1   /* dladdr */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <cblas.h>

#include "diskimpact/clock.h"
#include "diskimpact/error.h"
#include "diskimpact/impact.h"
#include "diskimpact/integrate.h"
#include "diskimpact/modal.h"

void openblas_set_num_threads(int) __attribute__((weak));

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

int main(int argc, char **argv)
{
  di_gsl_quiet();
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  int reps = argc > 1 ? atoi(argv[1]) : 7;
  if (reps < 1) reps = 1;
  double *t = malloc(sizeof(double) * reps);
  struct di_error err;
  Dl_info info;
  if (dladdr((void *)cblas_dgemv, &info)) printf("cblas_dgemv from %s\n", info.dli_fname);

  int presets[2][2] = { { 30, 30 }, { 50, 50 } };
  for (int p = 0; p < 2; p++) {
    struct di_mode_table *tab;
    for (int r = 0; r < reps; r++) {
      double t0 = di_clock_seconds();
      if (di_modes_build(presets[p][0], presets[p][1], 1.0 / 3.0, 0, 0.0, &tab, &err)) { printf("%s\n", err.msg); return 1; }
      t[r] = di_clock_seconds() - t0;
      if (r + 1 < reps) di_modes_free(tab);
    }
    printf("mode table (nmax %d, kmax %d): %d modes, build median %.4f s\n", presets[p][0], presets[p][1], tab->count,
           median(t, reps));
    di_modes_free(tab);
  }
  for (int p = 0; p < 2; p++)
    for (int blas = 0; blas < 2; blas++) {
      struct di_modal_params mp = { .nmax = presets[p][0], .kmax = presets[p][1], .sigma = 1.0 / 3.0, .a0 = 500.0, .blas = blas };
      struct di_modal *m;
      if (di_modal_create(&mp, &m, &err)) { printf("%s\n", err.msg); return 1; }
      struct di_impact_opts o;
      di_impact_opts_default(&o);
      o.scheme = di_scheme_find("sym4");
      o.dt = 5e-3;
      o.v = 0.1;
      struct di_impact_result res;
      for (int r = 0; r < reps; r++) {
        if (di_impact_run((struct di_body *)m, &o, &res, &err)) { printf("%s\n", err.msg); return 1; }
        t[r] = res.elapsed_s;
      }
      printf("impact v=0.1c preset %s (N = %d, nquad %d, %s): median %.4f s, e = %.15g, energy error %.3g, %zu steps\n",
             p ? "1189" : "437", di_modal_nmodes(m), di_modal_nquad(m), blas ? "cblas_dgemv" : "plain loops",
             median(t, reps), res.e, res.energy_error, res.steps);
      di_modal_free(m);
    }
  free(t);
  return 0;
}
