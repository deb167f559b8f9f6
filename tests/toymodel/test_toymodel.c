/* The toy third model through the generic path: registered by one line,
 * built by di_body_create from its own field table, run by di_impact_run.
 * Checked against independent routes:
 *  - the same Hamiltonian integrated by GSL's rk8pd (odeiv2, written here from
 *    the physics, not from the model's hooks): the same e;
 *  - energy conservation: e^2 + (final mode energy)/(M v^2/2) = 1;
 *  - a very stiff breathing mode (adiabatic, omega tau >> 1): e -> 1, while a
 *    soft one (omega tau ~ 1) takes a measurable share (e < 0.99). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../test_util.h"
#include "diskimpact/diskimpact.h"
#include "toy.h"

struct ode { double omega, mb, a0, V1; };

/* y' = p/M, Q' = P/m_b, p' = a0 V1 e^{-a0 (y - 1 - Q)}, P' = -that - m_b w^2 Q (M = R = 1). */
static int rhs(double t, const double x[], double dx[], void *vp)
{
  (void)t;
  const struct ode *o = vp;
  const double F = o->a0 * o->V1 * exp(-o->a0 * (x[0] - 1.0 - x[1]));
  dx[0] = x[2];
  dx[1] = x[3] / o->mb;
  dx[2] = F;
  dx[3] = -F - o->mb * o->omega * o->omega * x[1];
  return GSL_SUCCESS;
}

/* e by rk8pd from the generic run's start height to its end time. */
static double gsl_e(const struct ode *o, double v, double y_gap, double t_end, double *mode_energy)
{
  gsl_odeiv2_system sys = { rhs, NULL, 4, (void *)o };
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 0.0);
  double x[4] = { 1.0 + y_gap, 0.0, -v, 0.0 }, t = 0;
  int rc = gsl_odeiv2_driver_apply(d, &t, t_end, x);
  gsl_odeiv2_driver_free(d);
  *mode_energy = 0.5 * x[3] * x[3] / o->mb + 0.5 * o->mb * o->omega * o->omega * x[1] * x[1];
  return rc == GSL_SUCCESS ? x[2] / v : NAN;
}

struct fin { double mode_energy; };

static void finish(void *ctx, const struct di_body *b, const struct di_state *s)
{
  struct fin *f = ctx;
  double E = b->model->energy(b, s->q, s->p, s->work), kin = 0.5 * s->p[0] * s->p[0] / b->mass;
  f->mode_energy = E - kin - b->wall_v * exp(-b->a0 * (s->q[0] - b->radius - s->q[1]));
}

static void run(const char *omega, double v, double dt, struct di_impact_result *r, struct fin *f, struct ode *o)
{
  struct di_error err = { 0 };
  struct di_body_params bp;
  di_body_params_default(&bp, di_model_lookup("toy", "disk", &err));
  test_true(bp.model == &di_model_toy, "di_model_lookup(\"toy\", \"disk\") finds the registered toy");
  test_true(di_body_params_set(&bp, "omega", omega, &err) == DI_OK, "omega set through the toy's field table");
  struct di_body *b = NULL;
  struct di_impact_opts io;
  if (di_body_create(&bp, &b, &err) || di_impact_opts_model_default(&io, bp.model, NULL, &err)) {
    test_true(0, err.msg);
    return;
  }
  io.v = v;
  io.dt = dt;
  io.finish = finish;
  io.finish_ctx = f;
  if (di_impact_run(b, &io, r, &err)) test_true(0, err.msg);
  const struct toy_params *P = di_body_params_cdata(&bp);
  *o = (struct ode){ P->omega, P->mode_mass, P->a0, 0.5 * P->a0 };
  di_body_free(b);
}

int main(void)
{
  struct di_error err = { 0 };
  test_true(di_model_register(&di_model_toy, &err) == DI_OK, "the toy registers (one line)");
  char what[200];
  /* soft mode: omega = 10 c/R, omega tau ~ 1 (contact time tau ~ 0.1 R/c at a0 = 500, v = 0.1): e ~ 0.8 */
  const double v = 0.1;
  struct di_impact_result r;
  struct fin f;
  struct ode o;
  run("10", v, 1e-4, &r, &f, &o);
  double me, e_gsl = gsl_e(&o, v, r.y_gap, r.t_end, &me);
  snprintf(what, sizeof what, "soft mode: e = %.10f (generic sym4) vs %.10f (GSL rk8pd, independent)", r.e, e_gsl);
  test_abs(r.e, e_gsl, 1e-7, what);
  test_true(r.e < 0.99, "soft mode: the breathing mode takes a measurable share of the energy (e < 0.99)");
  const double K = 0.5 * v * v;
  snprintf(what, sizeof what, "soft mode: e^2 + E_mode/K = 1 (e^2 = %.8f, E_mode/K = %.8f)", r.e * r.e, f.mode_energy / K);
  test_abs(r.e * r.e + f.mode_energy / K, 1.0, 1e-6, what);
  test_rel(f.mode_energy, me, 1e-4, "soft mode: final mode energy equals the GSL route's");
  test_true(r.energy_error < 1e-6, "soft mode: relative energy error of the run below 1e-6");
  /* very stiff mode: adiabatic, no energy left in it, e -> 1 */
  run("5000", v, 2e-5, &r, &f, &o);
  snprintf(what, sizeof what, "stiff mode (omega = 5000 c/R): e = %.12f -> 1", r.e);
  test_abs(r.e, 1.0, 1e-5, what);
  test_true(di_model_register(&di_model_toy, &err) == DI_OK && di_model_find("toy") == &di_model_toy,
            "registering twice is harmless");
  return test_summary();
}
