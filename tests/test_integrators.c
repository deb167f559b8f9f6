/* Measured convergence order of every integrator of di_schemes[] on a real
 * impact, for BOTH models: a small disk pressed into the wall, the state at a
 * fixed time in mid-contact against a reference run (RK4 at a far smaller
 * dt); dt halved twice; the fitted order must reach the scheme's formal order
 * - 0.5 (SUNDIALS ark_kepler --check-order habit). Schemes the model refuses
 * (its scheme_check: rkn4 on model B) are skipped, and the refusal itself is
 * checked. Also: the energy error of the symplectic schemes scales with the
 * same order, and the exact flow of H0 reverses. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/defaults.h"
#include "diskimpact/integrate.h"
#include "test_util.h"

static void run(const struct di_body *b, const struct di_scheme *sc, double dt, double T, double *q_out, double *maxde)
{
  struct di_state s;
  struct di_error err;
  struct di_stepper st;
  di_state_alloc(&s, b, &err);
  di_stepper_init(&st, sc, b, &err);
  struct di_init ini = { .v = 0.2 * b->c, .y_gap = 0.3 };
  b->model->init_state(b, &ini, &s, NULL, &err);
  double E0 = b->model->energy(b, s.q, s.p, s.work), de = 0;
  long n = lround(T / dt);
  for (long i = 0; i < n; i++) {
    di_step(&st, b, &s, dt);
    double E = b->model->energy(b, s.q, s.p, s.work);
    if (fabs(E - E0) / E0 > de) de = fabs(E - E0) / E0;
  }
  memcpy(q_out, s.q, sizeof(double) * b->n);  /* q and p are separate padded arrays */
  memcpy(q_out + b->n, s.p, sizeof(double) * b->n);
  if (maxde) *maxde = de;
  di_stepper_free(&st);
  di_state_free(&s);
}

static double dist(const double *a, const double *b, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++) if (!(fabs(a[i] - b[i]) <= m)) m = fabs(a[i] - b[i]);   /* NaN propagates */
  return m;
}

/* One model: T = a time in mid-contact (wall force near its peak), dt2/dt4 the
 * coarsest steps of the order-2 and order-4 schemes (asymptotic regime). */
struct model_case { const char *model; const char *const *set; double T, dt2, dt4, dt_rk4; };

static void orders(const struct model_case *mc)
{
  struct di_body_params bp;
  struct di_error err = { 0 };
  di_body_params_default(&bp, di_model_find(mc->model));
  for (int i = 0; mc->set[i]; i += 2) di_body_params_set(&bp, mc->set[i], mc->set[i + 1], &err);
  struct di_body *b;
  if (di_body_create(&bp, &b, &err)) {
    test_true(0, err.msg);
    return;
  }
  const size_t n = b->n;
  double *ref = malloc(sizeof(double) * 2 * n), *q = malloc(sizeof(double) * 2 * n);
  run(b, di_scheme_find("rk4"), mc->dt_rk4 / 64, mc->T, ref, NULL);
  int tested = 0;
  for (const struct di_scheme *sc = di_schemes; sc->name; sc++) {
    char what[640];
    if (di_model_scheme_check(b->model, sc, &err)) {
      snprintf(what, sizeof what, "%s: %s refused (%s)", mc->model, sc->name, err.msg);
      test_true(strcmp(sc->name, "rkn4") == 0, what);   /* only rkn4 assumes H0 = p^2/2m */
      continue;
    }
    const double dt0 = sc->order == 2 ? mc->dt2 : !sc->symplectic ? mc->dt_rk4 : mc->dt4;
    double e[3], de[3];
    for (int k = 0; k < 3; k++) {
      run(b, sc, dt0 / (1 << k), mc->T, q, &de[k]);
      e[k] = dist(q, ref, 2 * n);
    }
    double order = log2(e[0] / e[1]), order2 = log2(e[1] / e[2]);
    snprintf(what, sizeof what, "%s %s: state error %.3g, %.3g, %.3g -> order %.2f, %.2f (formal %d)", mc->model, sc->name,
             e[0], e[1], e[2], order, order2, sc->order);
    test_true(order > sc->order - 0.5 && order2 > sc->order - 0.5, what);
    if (sc->symplectic) {
      double eo = log2(de[0] / de[1]);
      snprintf(what, sizeof what, "%s %s: max energy error %.3g, %.3g -> order %.2f", mc->model, sc->name, de[0], de[1], eo);
      test_true(eo > sc->order - 0.5, what);
    }
    tested++;
  }
  /* the exact flow of H0: flow0(h) then flow0(-h) returns to the start */
  struct di_state s;
  di_state_alloc(&s, b, &err);
  struct di_init ini = { .v = 0.2 * b->c, .y_gap = 0.3 };
  b->model->init_state(b, &ini, &s, NULL, &err);
  memcpy(ref, s.q, sizeof(double) * n);
  b->model->flow0(b, 0.7, s.q, s.p);
  b->model->flow0(b, -0.7, s.q, s.p);
  char what[120];
  snprintf(what, sizeof what, "%s: flow0(h) then flow0(-h) returns to the start (%d schemes tested)", mc->model, tested);
  test_abs(dist(ref, s.q, n), 0, 1e-12, what);
  di_state_free(&s);
  free(ref);
  free(q);
  di_body_free(b);
}

int main(void)
{
  static const char *const lat[] = { "radius", "6", "theta", "5.729577951308232", "a0", "25", NULL };
  static const char *const mod[] = { "nmax", "6", "kmax", "8", "a0", "40", NULL };
  /* model A: contact from t = 1.5 sqrt(m/kappa); model B (R = 1, y_gap 0.3 R): in contact at t = 0.8 R/c (peak force near 0.7) */
  const struct model_case cases[] = {
    { "lattice", lat, 9.6, 0.04, 0.16, 0.04 },
    { "modal", mod, 0.8, 0.01, 0.04, 0.01 },
  };
  for (int i = 0; i < 2; i++) orders(&cases[i]);
  return test_summary();
}
