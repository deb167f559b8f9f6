/* bench_lammps_data — write model A's impact as a LAMMPS data file, for the
 * side-by-side benchmark against LAMMPS (bench/lammps/, issue 2 item (c)).
 *
 * The disk is the one `diskimpact impact` builds (radius R, orientation
 * theta, wall a0); the start is exactly the one di_impact_run uses: lattice
 * sites shifted so the lowest point sits at the start gap y_gap, all
 * velocities (0, -v).  To get y_gap and the step count without replicating
 * the protocol, the impact is run once here with velocity Verlet at the same
 * dt (res.y_gap, res.steps, res.e); LAMMPS then runs res.steps steps and its
 * final COM velocity / v must reproduce res.e.
 *
 * Atoms: atom_style bond (id mol type x y z), one type, mass m = 1; bonds:
 * every nearest-neighbour pair, walked through the bond segments of struct
 * di_lattice (bond (a + k, b + k), ids are our indices + 1).  Floats %.17g,
 * so LAMMPS reads the very same doubles.
 *
 * usage: bench_lammps_data OUT.data [--v V] [--dt DT] [--radius R] [--theta DEG] [--a0 A0]
 * stdout: "key value" lines (steps, y_gap, e, v_in, elapsed_s, n_points, n_bonds, ...). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/impact.h"
#include "diskimpact/integrate.h"
#include "diskimpact/lattice.h"

static int usage(void)
{
  fprintf(stderr, "usage: bench_lammps_data OUT.data [--v V] [--dt DT] [--radius R] [--theta DEG] [--a0 A0]\n");
  return 2;
}

int main(int argc, char **argv)
{
  if (argc < 2 || argv[1][0] == '-') return usage();
  const char *out = argv[1];
  double v = 0.1, dt = 0.005, radius = 20.0, theta_deg = 0.0, a0 = 100.0;
  for (int i = 2; i < argc; i++) {
    double *dst = NULL;
    if (!strcmp(argv[i], "--v")) dst = &v;
    else if (!strcmp(argv[i], "--dt")) dst = &dt;
    else if (!strcmp(argv[i], "--radius")) dst = &radius;
    else if (!strcmp(argv[i], "--theta")) dst = &theta_deg;
    else if (!strcmp(argv[i], "--a0")) dst = &a0;
    if (!dst || i + 1 >= argc) return usage();
    char *end;
    *dst = strtod(argv[++i], &end);
    if (*end) return usage();
  }

  struct di_error err = { 0 };
  struct di_lattice_params par = { .radius = radius, .theta = theta_deg * M_PI / 180.0, .a0 = a0,
                                   .wall = DI_WALL_ALL };
  struct di_lattice *L;
  if (di_lattice_create(&par, &L, &err)) {
    fprintf(stderr, "bench_lammps_data: %s\n", err.msg);
    return 1;
  }
  const struct di_body *b = &L->body;
  const int N = L->npoints;

  /* The reference run: our velocity Verlet, the impact protocol of impact.h. */
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find("verlet");
  o.dt = dt;
  o.v = v;
  struct di_impact_result res;
  if (di_impact_run(b, &o, &res, &err)) {
    fprintf(stderr, "bench_lammps_data: %s\n", err.msg);
    di_lattice_free(L);
    return 1;
  }

  /* The initial state of that run (T = 0: no random stream involved). */
  struct di_state s;
  if (di_state_alloc(&s, b, &err)) {
    fprintf(stderr, "bench_lammps_data: %s\n", err.msg);
    di_lattice_free(L);
    return 1;
  }
  struct di_init ini = { .v = v, .y_gap = res.y_gap };
  if (b->model->init_state(b, &ini, &s, NULL, &err)) {
    fprintf(stderr, "bench_lammps_data: %s\n", err.msg);
    return 1;
  }

  FILE *fp = fopen(out, "w");
  if (!fp) {
    perror(out);
    return 1;
  }
  fprintf(fp, "LAMMPS data: diskimpact model A, R = %.17g d0, theta = %.17g deg, a0 = %.17g/d0, "
              "v = %.17g, y_gap = %.17g, dt = %.17g, steps = %zu, e_ours = %.17g\n\n",
          radius, theta_deg, a0, v, res.y_gap, dt, res.steps, res.e);
  fprintf(fp, "%d atoms\n%d bonds\n1 atom types\n1 bond types\n\n", N, L->nbonds);
  /* Box: fixed (f f p) and wide enough that nothing ever leaves it; z is the
   * dummy periodic direction of a 2D run. */
  fprintf(fp, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\n",
          -1.5 * radius - 2.0, 1.5 * radius + 2.0, -0.5 * radius - 2.0, 3.0 * radius + 2.0);
  fprintf(fp, "Masses\n\n1 1\n\nAtoms # bond\n\n");
  for (int k = 0; k < N; k++) fprintf(fp, "%d 1 1 %.17g %.17g 0\n", k + 1, s.q[k], s.q[N + k]);
  fprintf(fp, "\nVelocities\n\n");
  for (int k = 0; k < N; k++) fprintf(fp, "%d %.17g %.17g 0\n", k + 1, s.p[k], s.p[N + k]);
  fprintf(fp, "\nBonds\n\n");
  int id = 0;
  for (int g = 0; g < L->nseg; g++) {
    const struct di_bond_seg *sg = &L->seg[g];
    for (int k = 0; k < sg->len; k++) fprintf(fp, "%d 1 %d %d\n", ++id, sg->a + k + 1, sg->b + k + 1);
  }
  int bad = ferror(fp) | (fclose(fp) != 0);
  if (bad || id != L->nbonds) {
    fprintf(stderr, "bench_lammps_data: writing %s failed\n", out);
    return 1;
  }

  printf("n_points %d\nn_bonds %d\nsteps %zu\ny_gap %.17g\nv %.17g\nv_in %.17g\ne %.17g\n"
         "energy_error %.17g\nelapsed_s %.9g\nwall_v0 %.17g\na0 %.17g\n",
         N, L->nbonds, res.steps, res.y_gap, v, res.v_in, res.e, res.energy_error, res.elapsed_s,
         b->wall_v, b->a0);
  di_state_free(&s);
  di_lattice_free(L);
  return 0;
}
