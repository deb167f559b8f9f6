/* A rigid disk of mass M and radius R with one breathing mode Q (the rim at
 * radius R + Q) against the exponential wall V = V1 exp(-a0 h), h = y - R - Q
 * the lowest rim height.  H0 = p_y^2/2M + P^2/2m_b + m_b omega^2 Q^2/2 is
 * integrated exactly (free flight, harmonic rotation); V is the kick. */
#include "toy.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/body.h"
#include "diskimpact/integrate.h"

struct toy {
  struct di_body body;  /* n = 2, mass = 1, radius = 1, c = 1, a0, wall_v = V1 */
  struct toy_params par;
};

#define TP(f) offsetof(struct toy_params, f)
static const struct di_param toy_params_table[] = {
  { .name = "omega", .type = DI_PARAM_DOUBLE, .offset = TP(omega), .def = "20", .lo = 0.0, .hi = 1e6, .unit = "c/R",
    .metavar = "W", .form = "a positive frequency in c/R", .doc = "breathing-mode frequency", .json = "omega" },
  { .name = "mode-mass", .type = DI_PARAM_DOUBLE, .offset = TP(mode_mass), .def = "0.5", .lo = 0.0, .hi = 1e3,
    .metavar = "F", .form = "a positive fraction of M", .doc = "breathing-mode mass m_b / M", .json = "mode_mass" },
  { .name = "a0", .type = DI_PARAM_DOUBLE, .offset = TP(a0), .def = "500", .lo = 0.0, .hi = 1e6, .unit = "1/R",
    .metavar = "A", .form = "a positive number (1/R)", .doc = "wall stiffness", .json = "a0" },
  { .name = NULL },
};

static const struct toy *T(const struct di_body *b) { return (const struct toy *)b; }

static int toy_create(const void *params, struct di_body **out, struct di_error *err)
{
  const struct toy_params *P = params;
  if (!(P->omega > 0) || !(P->mode_mass > 0) || !(P->a0 > 0))
    return DI_FAIL(err, DI_EINVAL, "omega, mode-mass and a0 must be positive");
  struct toy *t = calloc(1, sizeof *t);
  if (!t) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  t->par = *P;
  t->body = (struct di_body){ .model = &di_model_toy, .n = 2, .mass = 1.0, .radius = 1.0, .c = 1.0, .a0 = P->a0,
                              .wall_v = 0.5 * P->a0 };
  *out = &t->body;
  return DI_OK;
}

static void toy_estimate(const void *params, struct di_body_estimate *e)
{
  (void)params;
  e->coords = 2;
  e->bytes = sizeof(struct toy);
}

static int toy_size(const struct di_body *b) { (void)b; return 1; }
static size_t toy_work_size(const struct di_body *b) { (void)b; return 0; }
static void toy_free(struct di_body *b) { free(b); }

static int toy_init_state(const struct di_body *b, const struct di_init *ini, struct di_state *s, struct di_rng *rng,
                          struct di_error *err)
{
  (void)rng;
  if (ini->temperature > 0) return DI_FAIL(err, DI_EINVAL, "temperature: the toy model has no thermal state");
  s->t = 0;
  s->q[0] = b->radius + ini->y_gap;
  s->q[1] = 0;
  s->p[0] = -b->mass * ini->v;
  s->p[1] = 0;
  s->f_valid = 0;
  return DI_OK;
}

static void toy_flow0(const struct di_body *b, double h, double *q, double *p)
{
  const double w = T(b)->par.omega, mb = T(b)->par.mode_mass * b->mass, c = cos(w * h), s = sin(w * h);
  q[0] += h * p[0] / b->mass;
  const double Q = q[1], P = p[1];
  q[1] = c * Q + s * P / (mb * w);
  p[1] = c * P - s * mb * w * Q;
}

static double wall_energy(const struct di_body *b, const double *q) { return b->wall_v * exp(-b->a0 * (q[0] - b->radius - q[1])); }

static void toy_force(const struct di_body *b, const double *q, double *f, double *work)
{
  (void)work;
  const double F = b->a0 * wall_energy(b, q);   /* -dV/dy; -dV/dQ = -F */
  f[0] = F;
  f[1] = -F;
}

static void toy_deriv(const struct di_body *b, const double *q, const double *p, double *dq, double *dp, double *work)
{
  const double w = T(b)->par.omega, mb = T(b)->par.mode_mass * b->mass;
  toy_force(b, q, dp, work);
  dq[0] = p[0] / b->mass;
  dq[1] = p[1] / mb;
  dp[1] -= mb * w * w * q[1];
}

static double toy_energy(const struct di_body *b, const double *q, const double *p, double *work)
{
  (void)work;
  const double w = T(b)->par.omega, mb = T(b)->par.mode_mass * b->mass;
  return 0.5 * p[0] * p[0] / b->mass + 0.5 * p[1] * p[1] / mb + 0.5 * mb * w * w * q[1] * q[1] + wall_energy(b, q);
}

static void toy_wall(const struct di_body *b, const double *q, struct di_wall *w)
{
  w->energy = wall_energy(b, q);
  w->force = b->a0 * w->energy;
  w->ymin = q[0] - b->radius - q[1];
}

static void toy_com(const struct di_body *b, const double *q, const double *p, double *y, double *vy)
{
  *y = q[0];
  *vy = p[0] / b->mass;
}

/* rkn4 assumes H0 = p^2/2m; the breathing spring is part of H0 here. */
static int toy_scheme_check(const struct di_scheme *sc, struct di_error *err)
{
  if (strcmp(sc->name, "rkn4") == 0) return DI_FAIL(err, DI_EINVAL, "integrator rkn4 assumes H0 = p^2/2m; the toy's H0 holds the mode spring");
  return DI_OK;
}

const struct di_model di_model_toy = {
  .name = "toy", .doc = "test model: rigid disk with one breathing mode", .size_name = "modes", .size_key = "n_modes",
  .length_unit = "R", .time_unit = "R/c", .energy_unit = "M c^2", .default_scheme = "sym4", .scheme_check = toy_scheme_check, .size = toy_size,
  .body = "disk", .params = toy_params_table, .params_size = sizeof(struct toy_params),
  .params_offset = offsetof(struct di_body_params, any), .create = toy_create, .estimate = toy_estimate,
  .work_size = toy_work_size, .free = toy_free, .init_state = toy_init_state, .flow0 = toy_flow0, .force = toy_force,
  .deriv = toy_deriv, .energy = toy_energy, .wall = toy_wall, .com = toy_com,
};
