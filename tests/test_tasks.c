/* Task lists (tasks.h) and the a0 x N extrapolation (extrapolate.h):
 *  - a task list gives bitwise the impact run directly on the same body, for
 *    1 and 2 threads, and reports each body's size and units;
 *  - di_extrap_grid_fit recovers the limit of data that is exactly linear in
 *    1/(a0 R) and 1/sqrt(N) (an analytic answer), by both orders;
 *  - a grid cell is bitwise the impact built by hand from its definition. */
#include <math.h>
#include <string.h>

#include "diskimpact/body.h"
#include "diskimpact/defaults.h"
#include "diskimpact/extrapolate.h"
#include "diskimpact/tasks.h"
#include "diskimpact/units.h"
#include "test_util.h"

static void test_list(void)
{
  struct di_body_params bp[3];
  struct di_impact_opts o[3];
  const double v[3] = { 0.05, 0.1, 0.2 };
  const double R[3] = { 4.0, 5.0, 4.0 };
  for (int k = 0; k < 3; k++) {
    memset(&bp[k], 0, sizeof bp[k]);
    bp[k].model = di_model_find("lattice");
    bp[k].lattice = (struct di_lattice_params){ .radius = R[k], .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
    di_impact_opts_default(&o[k]);
    o[k].scheme = di_scheme_find("sym4");
    o[k].dt = di_model_dt_default(bp[k].model, o[k].scheme);
  }
  const int order[3] = { 1, 0, 2 };
  struct di_sweep_row rows[2][3];
  int sizes[3];
  struct di_units u[3];
  struct di_error err = { 0 };
  for (int th = 1; th <= 2; th++) {
    struct di_task_list t = { .n = 3, .body = bp, .impact = o, .v = v, .order = th == 2 ? order : NULL, .threads = th };
    test_true(di_task_list_run(&t, rows[th - 1], sizes, u, NULL, NULL, &err) == 0, "task list runs");
  }
  for (int k = 0; k < 3; k++) {
    struct di_body *b;
    di_body_create(&bp[k], &b, &err);
    struct di_impact_opts ok = o[k];
    ok.v = v[k] * b->c;
    struct di_impact_result r;
    int st = di_impact_run(b, &ok, &r, &err);
    char what[128];
    snprintf(what, sizeof what, "task %d: e bitwise equal to di_impact_run (both thread counts), size and length unit", k);
    test_true(st == 0 && rows[0][k].status == 0 && rows[0][k].res.e == r.e && rows[1][k].res.e == r.e &&
              rows[0][k].res.contact_time == r.contact_time && sizes[k] == di_body_size(b) && u[k].length == b->radius, what);
    di_body_free(b);
  }
  test_true(rows[0][0].res.e != rows[0][1].res.e, "different tasks give different e (not one result copied)");
}

static void test_fit(void)
{
  const double a0[3] = { 250, 500, 1000 };
  const int K[3] = { 10, 20, 30 };
  const int nm[9] = { 40, 40, 40, 150, 150, 150, 330, 330, 330 };
  const double E = 0.87, p = -12.0, q = -0.4;
  double e[9];
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) e[j * 3 + i] = E + p / a0[i] + q / sqrt((double)nm[j * 3 + i]);
  struct di_extrap_grid g = { .v = 0.1, .a0 = a0, .na = 3, .K = K, .nk = 3 };
  struct di_extrap_fit f;
  struct di_error err = { 0 };
  test_true(di_extrap_grid_fit(&g, e, nm, &f, &err) == 0, "fit of an exactly linear grid");
  test_abs(f.limit.c0, E, 1e-12, "a0 -> inf then N -> inf gives E");
  test_abs(f.other.c0, E, 1e-12, "N -> inf then a0 -> inf gives E");
  test_abs(f.per_K[0].c0, E + q / sqrt(40.0), 1e-12, "step 1 at K = 10: E + q/sqrt(N)");
  test_abs(f.per_a0[2].c0, E + p / 1000.0, 1e-12, "N -> inf at a0 = 1000: E + p/a0");
  test_abs(f.per_K[1].c1, p, 1e-9, "slope in 1/(a0 R) is p");
  test_true(di_extrap_grid_fit(&(struct di_extrap_grid){ .a0 = a0, .na = 1, .K = K, .nk = 3 }, e, nm, &f, &err) == DI_EINVAL,
            "one wall stiffness is refused");
}

static void test_grid(void)
{
  /* every cell is the documented impact: model B, nmax = kmax = K, sym4,
   * dt = dt0 min(1, 500/a0), T = 0; checked against a direct run of the stiffest cell */
  const double a0[3] = { 250, 500, 1000 };
  const int K[2] = { 6, 8 };
  double e[6];
  int nm[6];
  struct di_extrap_grid g = { .v = 0.1, .sigma = 1.0 / 3.0, .dt0 = 5e-3, .a0 = a0, .na = 3, .K = K, .nk = 2 };
  struct di_error err = { 0 };
  test_true(di_extrap_grid_run(&g, e, NULL, nm, &err) == 0, "a 3 x 2 modal grid");
  test_true(nm[0] == nm[1] && nm[1] == nm[2] && nm[3] == nm[5] && nm[3] > nm[0], "mode count depends on K only, grows with K");
  struct di_body_params bp;
  memset(&bp, 0, sizeof bp);
  bp.model = di_model_find("modal");
  bp.modal = (struct di_modal_params){ .nmax = 8, .kmax = 8, .sigma = 1.0 / 3.0, .a0 = 1000.0 };
  struct di_body *b;
  struct di_impact_opts o;
  struct di_impact_result r;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find("sym4");
  o.dt = 2.5e-3;
  o.v = 0.1;
  test_true(di_body_create(&bp, &b, &err) == 0 && di_impact_run(b, &o, &r, &err) == 0, "direct run of (K 8, a0 1000) at dt 2.5e-3");
  test_true(r.e == e[5] && nm[5] == di_body_size(b), "grid cell (K 8, a0 1000) is bitwise that impact");
  o.dt = 5e-3;
  di_impact_run(b, &o, &r, &err);
  test_true(r.e != e[5], "and not the one at the unscaled dt (the dt rule is applied)");
  di_body_free(b);
}

int main(void)
{
  test_list();
  test_fit();
  test_grid();
  return test_summary();
}
