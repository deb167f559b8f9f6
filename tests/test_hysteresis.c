/* Hysteresis loop areas against an independent route, the energy balance.
 *
 * Work-energy theorem for the COM (M dv_y/dt = F_tot, no other external force):
 * the loop area over the COM approach d = R - y0, ∮ F dd, equals the energy left in
 * vibration (1 - e^2) M v^2/2, with e measured independently by the impact protocol
 * (COM velocity after separation). It does NOT hold for the own compression h_own:
 * d = h_own - y_min + const, and ∮ F dy_min (work through the wall's give) is not zero;
 * we check that this term is resolved (larger than the quadrature error) so the test
 * would notice if the two deformations were mixed up.
 * Tolerances: trapezoidal quadrature over every step has O(dt^2) error; at the default
 * dt it is 1e-5 of the loss for model B (dt = 5e-3 R/c) and 1e-11 for model A
 * (dt = 5e-3 sqrt(m/kappa) = 2.5e-4 R/c at R = 20); we allow 1e-4 and 1e-8.
 * The quasi-static curve: its A reproduces the target e, and its own loop area equals
 * (1 - e^2) v^2/2 (same theorem for h'' = -F), to 1e-3 of the loss (400..4000 samples). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/body.h"
#include "diskimpact/hysteresis.h"
#include "test_util.h"

static void run(const struct di_body_params *bp, double v, double tol, const char *name)
{
  struct di_error err = { 0 };
  struct di_body *b;
  if (di_body_create(bp, &b, &err)) {
    test_true(0, err.msg);
    return;
  }
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find("sym4");
  o.dt = di_model_dt_default(bp->model, o.scheme);
  o.v = v * b->c;
  struct di_hertz hz;
  di_hertz_default(&hz);
  struct di_hysteresis hy;
  char what[256];
  int rc = di_hysteresis_run(b, &o, &hz, &hy, &err);
  snprintf(what, sizeof what, "%s: hysteresis run succeeds", name);
  test_true(rc == DI_OK, what);
  if (rc) { di_body_free(b); return; }
  snprintf(what, sizeof what, "%s: loop area over R - y0 = (1 - e^2) M v^2/2", name);
  test_rel(hy.area_approach, hy.loss, tol, what);
  snprintf(what, sizeof what, "%s: wall-give term resolved (|area_own - loss| > 10 tol loss)", name);
  test_true(fabs(hy.area_own - hy.loss) > 10 * tol * hy.loss, what);
  snprintf(what, sizeof what, "%s: energy lost > 0 (e < 1)", name);
  test_true(hy.loss > 0 && hy.e < 1, what);
  snprintf(what, sizeof what, "%s: turning point recorded (h_max > 0, F there > 0)", name);
  test_true(hy.h_max > 0 && hy.force_turn > 0, what);

  /* quasi-static curve with A fitted to this e */
  int n = 4000;
  double *h = malloc(sizeof(double) * n), *F = malloc(sizeof(double) * n), A;
  rc = di_qs2d_curve(hy.v, hy.e, n, &A, h, F, &err);
  snprintf(what, sizeof what, "%s: quasi-static curve computed", name);
  test_true(rc == DI_OK && A > 0, what);
  struct di_qs_opts qo;
  di_qs_default(&qo);
  qo.A = A;
  struct di_qs_result qr;
  di_qs2d_run(hy.v, &qo, &qr, &err);
  snprintf(what, sizeof what, "%s: fitted A reproduces e", name);
  test_abs(qr.e, hy.e, 1e-9, what);
  double area = 0;
  for (int i = 0; i + 1 < n; i++) area += 0.5 * (F[i] + F[i + 1]) * (h[i + 1] - h[i]);
  snprintf(what, sizeof what, "%s: quasi-static loop area = (1 - e^2) v^2/2", name);
  test_rel(area, 0.5 * (1 - qr.e * qr.e) * hy.v * hy.v, 1e-3, what);
  free(h);
  free(F);
  di_hysteresis_free(&hy);
  di_body_free(b);
}

int main(void)
{
  di_gsl_quiet();
  struct di_body_params bp;
  memset(&bp, 0, sizeof bp);
  bp.model = &di_model_modal;
  bp.modal = (struct di_modal_params){ .nmax = 30, .kmax = 30, .sigma = 1.0 / 3.0, .a0 = 500.0 };
  run(&bp, 0.01, 1e-4, "model B (437 preset), v = 0.01c");
  run(&bp, 0.05, 1e-4, "model B (437 preset), v = 0.05c");
  memset(&bp, 0, sizeof bp);
  bp.model = &di_model_lattice;
  bp.lattice = (struct di_lattice_params){ .radius = 10.0, .theta = M_PI / 72.0, .a0 = 50.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
  run(&bp, 0.05, 1e-8, "model A (R = 10 d0), v = 0.05c");

  /* the curve with e = 1 is elastic: A = 0 and zero loop area */
  struct di_error err;
  double h[500], F[500], A = -1;
  test_true(di_qs2d_curve(0.01, 1.0, 500, &A, h, F, &err) == DI_OK && A == 0.0, "e = 1 gives A = 0");
  double area = 0;
  for (int i = 0; i + 1 < 500; i++) area += 0.5 * (F[i] + F[i + 1]) * (h[i + 1] - h[i]);
  test_abs(area, 0.0, 1e-4 * 0.5 * 0.01 * 0.01, "elastic quasi-static loop area vanishes");
  test_true(di_qs2d_curve(0.01, 0.5, 1, &A, h, F, &err) == DI_EINVAL, "n < 2 rejected");
  return test_summary();
}
