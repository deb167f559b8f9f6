/* Impacts of the paper's 1459-point disk (model A) checked against
 * independent routes: two integrators, the lattice's exact symmetries,
 * energy conservation bounds, insensitivity to the start/end thresholds,
 * detection of numerical failure, and reproducible thermal samples. */
#include <stdlib.h>

#include "diskimpact/impact.h"
#include "diskimpact/lattice.h"
#include "test_util.h"

static struct di_lattice *lat_a0(double theta_deg, int wall, double a0)
{
  struct di_lattice_params p = { .radius = 20, .theta = theta_deg * M_PI / 180, .a0 = a0, .wall = wall };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) exit(1);
  return L;
}

static struct di_lattice *lat(double theta_deg, int wall) { return lat_a0(theta_deg, wall, 100.0); }

static struct di_impact_result hit(struct di_lattice *L, const char *integ, double v, double dt,
                                   void (*tweak)(struct di_impact_opts *))
{
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find(integ);
  o.dt = dt > 0 ? dt : o.scheme->dt_default;
  o.v = v;
  if (tweak) tweak(&o);
  struct di_impact_result r;
  struct di_error err;
  int rc = di_impact_run(&L->body, &o, &r, &err);
  if (rc) {
    printf("FAIL: impact (%s, v = %g): %s\n", integ, v, err.msg);
    r.e = NAN;
  }
  return r;
}

static void tight_start(struct di_impact_opts *o) { o->gap_eps = 1e-16; }
static void tight_end(struct di_impact_opts *o) { o->end_eps = 1e-16; }
static void warm(struct di_impact_opts *o) { o->temperature = 1e-4; o->seed = 42; o->task = 3; }
static void warm2(struct di_impact_opts *o) { o->temperature = 1e-4; o->seed = 42; o->task = 4; }

int main(void)
{
  struct di_lattice *L0 = lat(0, DI_WALL_ALL);
  char what[768];

  struct di_impact_result rk = hit(L0, "rk4", 0.1, 0, NULL), sy = hit(L0, "sym4", 0.1, 0, NULL);
  snprintf(what, sizeof what, "RK4 (dt 1.6e-3) and sym4 (dt 5e-3) agree on e at v = 0.1c: %.12f vs %.12f", rk.e, sy.e);
  test_abs(sy.e, rk.e, 1e-5, what);
  test_true(rk.e > 0.9 && rk.e < 1.0, "0.9 < e < 1 at v = 0.1c (paper Fig. 2: e ~ 0.96-0.97)");
  /* bounds ~10x above the measured values: a broken integrator or a force that
   * is not the gradient of the energy breaks them by orders of magnitude */
  test_abs(rk.energy_error, 0, 1e-9, "RK4 relative energy error at dt 1.6e-3");
  test_abs(sy.energy_error, 0, 1e-8, "sym4 relative energy error at dt 5e-3");
  struct di_impact_result vv = hit(L0, "verlet", 0.1, 0, NULL);
  test_abs(vv.energy_error, 0, 1e-5, "Verlet relative energy error at dt 5e-3");
  test_abs(vv.e, rk.e, 1e-5, "Verlet e within 1e-5 of RK4 at dt 5e-3");
  struct di_impact_result rn = hit(L0, "rkn4", 0.1, 0, NULL);
  test_abs(rn.energy_error, 0, 1e-10, "rkn4 relative energy error at dt 5e-3");
  test_abs(rn.e, rk.e, 1e-7, "rkn4 e within 1e-7 of RK4");
  test_true(rk.defects == 0 && rk.defects_max == 0, "no flipped triangle at v = 0.1c, T = 0");
  test_rel(rk.v_in, 0.1, 1e-12, "impact speed is exactly the requested one at T = 0");

  /* Six-fold symmetry: theta and theta + 60 degrees are the same body. Mirror
   * symmetry: theta and -theta are mirror images (x -> -x). */
  struct di_lattice *La = lat(7.5, DI_WALL_ALL), *Lb = lat(67.5, DI_WALL_ALL), *Lc = lat(-7.5, DI_WALL_ALL);
  double ea = hit(La, "sym4", 0.1, 0, NULL).e, eb = hit(Lb, "sym4", 0.1, 0, NULL).e, ec = hit(Lc, "sym4", 0.1, 0, NULL).e;
  test_abs(eb, ea, 1e-10, "six-fold symmetry: e(7.5 deg) = e(67.5 deg)");
  test_abs(ec, ea, 1e-10, "mirror symmetry: e(7.5 deg) = e(-7.5 deg)");
  snprintf(what, sizeof what, "orientation matters: e(0) = %.8f, e(7.5 deg) = %.8f differ", sy.e, ea);
  test_true(fabs(ea - sy.e) > 1e-6, what);

  /* the protocol's thresholds do not bias e */
  test_abs(hit(L0, "sym4", 0.1, 0, tight_start).e, sy.e, 1e-9, "e independent of the start gap (1e-12 vs 1e-16 of KE)");
  test_abs(hit(L0, "sym4", 0.1, 0, tight_end).e, sy.e, 1e-9, "e independent of the end threshold (1e-12 vs 1e-16 of KE)");

  /* e decreases with v (paper Fig. 2) */
  double e05 = hit(L0, "sym4", 0.05, 0, NULL).e, e20 = hit(L0, "sym4", 0.2, 0, NULL).e;
  snprintf(what, sizeof what, "e decreases with v: e(0.05) = %.6f > e(0.1) = %.6f > e(0.2) = %.6f", e05, sy.e, e20);
  test_true(e05 > sy.e && sy.e > e20, what);

  /* rim-only wall: the paper finds no significant difference. At a0 = 100/d0
   * interior points never come within reach (a0 y < 60), so compare at the
   * softer a0 = 25/d0 of Fig. 2, where they do. */
  struct di_lattice *Lr = lat_a0(0, DI_WALL_RIM, 25.0), *Ls = lat_a0(0, DI_WALL_ALL, 25.0);
  double er = hit(Lr, "sym4", 0.1, 0, NULL).e, es = hit(Ls, "sym4", 0.1, 0, NULL).e;
  snprintf(what, sizeof what, "rim-only wall changes e little at v = 0.1c, a0 = 25/d0: %.8f vs %.8f", er, es);
  test_true(fabs(er - es) < 2e-3 && er != es, what);
  di_lattice_free(Ls);

  /* a time step far too large is reported, not printed as a COR */
  {
    struct di_impact_opts o;
    di_impact_opts_default(&o);
    o.scheme = di_scheme_find("sym4");
    o.dt = 0.9;
    o.v = 0.1;
    struct di_impact_result r;
    struct di_error err = { 0 };
    int rc = di_impact_run(&L0->body, &o, &r, &err);
    snprintf(what, sizeof what, "dt = 0.9 sqrt(m/kappa) is a numerical failure (rc %d: %s)", rc, err.msg);
    test_true(rc == DI_ENUMERIC, what);
  }

  /* thermal samples: reproducible per (seed, task), distinct across tasks,
   * drift removed so v_in is exact */
  struct di_impact_result t1 = hit(L0, "sym4", 0.1, 0, warm), t2 = hit(L0, "sym4", 0.1, 0, warm),
                          t3 = hit(L0, "sym4", 0.1, 0, warm2);
  test_true(t1.e == t2.e && t1.steps == t2.steps, "same (seed, task): bitwise identical e");
  test_true(t1.e != t3.e, "different task: different thermal sample");
  test_rel(t1.v_in, 0.1, 1e-12, "T > 0 with drift removed: impact speed exactly v");

  di_lattice_free(L0);
  di_lattice_free(La);
  di_lattice_free(Lb);
  di_lattice_free(Lc);
  di_lattice_free(Lr);
  return test_summary();
}
