/* Model B in 3D (axisymmetric sphere, src/sphere/modal3d.c): build time of
 * the body, CPU time of one impact, e and the contact time against Hertz.
 * usage: bench_sphere LMAX A0 DT V [V ...]   (wmax = lmax, sigma = 1/3, sym4)
 * Results and the commands of docs/sphere.md §8 and bench/sphere.md. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "diskimpact/impact.h"
#include "diskimpact/integrate.h"
#include "diskimpact/sphere.h"

static double cpu_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
  if (argc < 5) {
    fprintf(stderr, "usage: bench_sphere LMAX A0 DT V [V ...]\n");
    return 2;
  }
  gsl_set_error_handler_off();
  struct di_sphere_modal_params p;
  di_sphere_modal_params_default(&p);
  p.lmax = atoi(argv[1]);
  p.wmax = p.lmax;
  p.a0 = atof(argv[2]);
  const double dt = atof(argv[3]);
  struct di_sphere_modal *m;
  struct di_error err = { 0 };
  double c0 = cpu_s();
  if (di_sphere_modal_create(&p, &m, &err)) { fprintf(stderr, "%s\n", err.msg); return 3; }
  const double tbuild = cpu_s() - c0;
  const int N = di_sphere_modal_nmodes(m), nq = di_sphere_modal_nnodes(m);
  /* body tables: nq x (lmax + 2) Legendre values, 3 node arrays, 5 per-mode arrays, the mode table */
  const double mib = (8.0 * nq * (p.lmax + 5) + 40.0 * N + (double)sizeof(struct di_sphere_mode) * 2 * N) / 1048576.0;
  printf("v,e,one_minus_e,contact_time,t_hertz,energy_error,max_h,cpu_s,n_modes,nodes,lmax,a0,dt,build_cpu_s,body_MiB,run_MiB\n");
  const double Es = 3.0 / (4.0 * M_PI) / (1.0 - p.sigma * p.sigma);
  for (int i = 4; i < argc; i++) {
    struct di_impact_opts o;
    di_impact_opts_default(&o);
    o.scheme = di_scheme_find("sym4");
    o.dt = dt;
    o.v = atof(argv[i]);
    struct di_impact_result r;
    struct di_impact_plan plan;
    double run_mib = di_impact_plan((const struct di_body *)m, &o, &plan, &err) ? NAN : plan.bytes / 1048576.0;
    double t0 = cpu_s();
    int rc = di_impact_run((const struct di_body *)m, &o, &r, &err);
    double t1 = cpu_s() - t0, tH = 2.87 * pow(1.0 / (Es * Es * o.v), 0.2);
    if (rc) printf("%g,nan,nan,nan,%.6g,nan,nan,%.3f,%d,%d,%d,%g,%g,%.3f,%.2f,%.2f\n", o.v, tH, t1, N, nq, p.lmax, p.a0, dt, tbuild, mib, run_mib);
    else
      printf("%g,%.10f,%.4e,%.6f,%.6f,%.2e,%.6f,%.3f,%d,%d,%d,%g,%g,%.3f,%.2f,%.2f\n", o.v, r.e, 1.0 - r.e, r.contact_time, tH,
             r.energy_error, r.max_h, t1, N, nq, p.lmax, p.a0, dt, tbuild, mib, run_mib);
    fflush(stdout);
  }
  di_sphere_modal_free(m);
  return 0;
}
