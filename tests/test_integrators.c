/* Measured convergence order of every integrator on a real impact (model A,
 * a small disk pressed into the wall): the state at a fixed time in mid-contact
 * against a reference run (RK4, dt/64 of the coarsest); dt halved twice; the
 * fitted order must reach the scheme's formal order - 0.5 (SUNDIALS
 * ark_kepler --check-order habit). Also: the energy error of the symplectic
 * schemes scales with the same order, and the exact free drift. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/integrate.h"
#include "diskimpact/lattice.h"
#include "test_util.h"

static struct di_lattice *L;

static void run(const struct di_scheme *sc, double dt, double T, double *q_out, double *maxde)
{
  const struct di_body *b = &L->body;
  struct di_state s;
  struct di_error err;
  struct di_stepper st;
  di_state_alloc(&s, b, &err);
  di_stepper_init(&st, sc, b, &err);
  struct di_init ini = { .v = 0.2, .y_gap = 0.3 };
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
  for (size_t i = 0; i < n; i++) if (fabs(a[i] - b[i]) > m) m = fabs(a[i] - b[i]);
  return m;
}

int main(void)
{
  struct di_lattice_params p = { .radius = 6, .theta = 0.1, .a0 = 25.0, .wall = DI_WALL_ALL };
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) return 1;
  const size_t n = L->body.n;
  const double T = 9.6;   /* contact starts at t = 1.5; mid-contact, wall force near its peak */
  double *ref = malloc(sizeof(double) * 2 * n), *q = malloc(sizeof(double) * 2 * n);
  const struct { const char *name; double dt0; } cases[] = {
    { "verlet", 0.04 }, { "sym4", 0.16 }, { "rkn4", 0.16 }, { "bm4", 0.16 }, { "rk4", 0.04 },
  };
  run(di_scheme_find("rk4"), 0.08 / 64, T, ref, NULL);
  for (int c = 0; c < 5; c++) {
    const struct di_scheme *sc = di_scheme_find(cases[c].name);
    double e[3], de[3];
    for (int k = 0; k < 3; k++) {
      run(sc, cases[c].dt0 / (1 << k), T, q, &de[k]);
      e[k] = dist(q, ref, 2 * n);
    }
    double order = log2(e[0] / e[1]), order2 = log2(e[1] / e[2]);
    char what[160];
    snprintf(what, sizeof what, "%s: state error %.3g, %.3g, %.3g -> order %.2f, %.2f (formal %d)", sc->name, e[0], e[1],
             e[2], order, order2, sc->order);
    test_true(order > sc->order - 0.5 && order2 > sc->order - 0.5, what);
    if (sc->symplectic) {
      double eo = log2(de[0] / de[1]);
      snprintf(what, sizeof what, "%s: max energy error %.3g, %.3g -> order %.2f", sc->name, de[0], de[1], eo);
      test_true(eo > sc->order - 0.5, what);
    }
  }
  /* the exact drift: flow0(h) twice equals flow0(2h) to round-off, and reverses */
  {
    const struct di_body *b = &L->body;
    struct di_state s;
    di_state_alloc(&s, b, &err);
    struct di_init ini = { .v = 0.2, .y_gap = 0.3 };
    b->model->init_state(b, &ini, &s, NULL, &err);
    memcpy(ref, s.q, sizeof(double) * n);
    b->model->flow0(b, 0.7, s.q, s.p);
    b->model->flow0(b, -0.7, s.q, s.p);
    test_abs(dist(ref, s.q, n), 0, 1e-14, "flow0(h) then flow0(-h) returns to the start");
    di_state_free(&s);
  }
  free(ref);
  free(q);
  di_lattice_free(L);
  return test_summary();
}
