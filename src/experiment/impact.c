/* One impact of a scene's body on the wall (protocol in diskimpact/impact.h;
 * scenes in diskimpact/scene.h). */
#include "diskimpact/clock.h"
#include "diskimpact/contact_time.h"
#include "diskimpact/impact.h"
#include "diskimpact/scene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/rng.h"
#include "experiment/impact_plan.h"

void di_impact_opts_default(struct di_impact_opts *o)
{
  memset(o, 0, sizeof *o);
  o->gap_eps = 1e-12;
  o->end_eps = 1e-12;
  o->contact_frac = 0.01;
  o->energy_tol = 1e-2;
  o->energy_every = 64;
  o->observe_stride = 1;
}

struct di_scene di_scene_one(const struct di_body *b)
{
  struct di_scene sc = { .nbody = 1 };
  sc.body[0].body = b;
  return sc;
}

/* Wall observables and the COM height after a step: from the force pass when
 * the model keeps them (model A after verlet/sym4: no second sweep over the
 * points), else recomputed. */
static void observe_step(const struct di_body *b, const struct di_state *s, struct di_wall *w, double *ycom)
{
  const struct di_model *m = b->model;
  if (m->observed && m->observed(b, s, w, ycom)) return;
  double vy;
  m->wall(b, s->q, w);
  m->com(b, s->q, s->p, ycom, &vy);
}

static double com_vy(const struct di_body *b, const struct di_state *s)
{
  double y, vy;
  b->model->com(b, s->q, s->p, &y, &vy);
  return vy;
}

/* Tangential velocity, spin and angular momentum into (vx, omega, L); NaN without them. */
static void rigid_motion(const struct di_body *b, const struct di_state *s, double *vx, double *omega, double *L)
{
  struct di_motion mo = { 0 };
  if (b->model->motion) b->model->motion(b, s->q, s->p, &mo);
  *vx = mo.has_spin ? mo.vx : NAN;
  *omega = mo.has_spin ? mo.omega : NAN;
  *L = mo.has_spin ? mo.L : NAN;
}

static int check_opts(const struct di_body *b, const struct di_impact_opts *o, struct di_error *err)
{
  if (!(o->v > 0.0) || !isfinite(o->v))
    return DI_FAIL(err, DI_EINVAL, "impact speed must be a positive number, got %g", o->v);
  if (!(o->dt > 0.0) || !isfinite(o->dt))
    return DI_FAIL(err, DI_EINVAL, "time step must be a positive number, got %g", o->dt);
  if (!(o->temperature >= 0.0) || !isfinite(o->temperature))
    return DI_FAIL(err, DI_EINVAL, "temperature must be >= 0, got %g", o->temperature);
  if (!(0.5 * b->mass * o->v * o->v * o->gap_eps > 0.0))
    return DI_FAIL(err, DI_EINVAL, "--v %g c is too small: its kinetic energy underflows; use a larger --v", o->v / b->c);
  return DI_OK;
}

/* The start state: the body placed at y = 0, its wall energy measured, then
 * lifted (the contact law's lift) so that it is gap_eps * KE, the same thermal
 * sample drawn again.  Sets res->y_gap, v_in, e0 and *dist0 (rest distance
 * COM - lowest rim point); *w is the wall at the start. */
static int start_state(const struct di_scene_body *sb, const struct di_impact_opts *o, struct di_state *s,
                       struct di_wall *w, double *dist0, struct di_impact_result *res, struct di_error *err)
{
  const struct di_body *b = sb->body;
  const struct di_model *m = b->model;
  struct di_rng rng;
  di_rng_init(&rng, o->seed, o->task);
  struct di_init ini = { .v = o->v, .y_gap = 0.0, .temperature = o->temperature, .keep_drift = o->keep_drift,
                         .vx = sb->vx, .omega = sb->omega, .x = sb->x };
  const double ke_ref = 0.5 * b->mass * o->v * o->v;
  struct di_rng rng0 = rng;
  int rc = m->init_state(b, &ini, s, o->temperature > 0 ? &rng : NULL, err);
  if (rc) return rc;
  m->wall(b, s->q, w);
  struct di_contact own;
  const struct di_contact *c = di_body_contact(b, &own);
  ini.y_gap = w->energy > 0 ? fmax(0.0, c->law->lift(c, w->energy, o->gap_eps * ke_ref)) : 0.0;
  rng = rng0;
  rc = m->init_state(b, &ini, s, o->temperature > 0 ? &rng : NULL, err);
  if (rc) return rc;
  res->y_gap = ini.y_gap;
  double ycom, vycom;
  m->com(b, s->q, s->p, &ycom, &vycom);
  m->wall(b, s->q, w);
  *dist0 = ycom - w->ymin;
  res->v_in = -vycom;
  res->e0 = m->energy(b, s->q, s->p, s->work);
  rigid_motion(b, s, &res->vx_in, &res->omega_in, &res->L_in);
  if (!(res->v_in > 0.0))
    return DI_FAIL(err, DI_EINVAL, "the thermal sample moves away from the wall (COM velocity %g); use a lower temperature or remove the drift", vycom);
  return DI_OK;
}

/* Every energy_every steps (and at the end): the energy error bound and the defect count. */
static int check_energy(const struct di_body *b, const struct di_impact_opts *o, struct di_state *s, double E0,
                        double *maxerr, int *dmax, struct di_error *err)
{
  const struct di_model *m = b->model;
  double E = m->energy(b, s->q, s->p, s->work);
  double rel = fabs(E - E0) / fabs(E0);
  if (!(rel <= o->energy_tol))
    return DI_FAIL(err, DI_ENUMERIC, "numerical failure at t = %g: relative energy error %.3g exceeds %g (time step %g too large?)",
                   s->t, rel, o->energy_tol, o->dt);
  if (rel > *maxerr) *maxerr = rel;
  if (m->defects) {
    int d = m->defects(b, s->q);
    if (d > *dmax) *dmax = d;
  }
  return DI_OK;
}

/* The time loop from the start state until separation (end criterion of impact.h). */
static int time_loop(const struct di_body *b, const struct di_impact_opts *o, const struct di_stepper *st,
                     struct di_state *s, struct di_wall *w, double dist0, const struct di_impact_plan *plan,
                     struct di_ctime *h, struct di_impact_result *res, struct di_error *err)
{
  const struct di_model *m = b->model;
  const double end_e = o->end_eps * (0.5 * b->mass * o->v * o->v);
  const int every = o->energy_every > 0 ? o->energy_every : 64;
  const int stride = o->observe_stride > 0 ? o->observe_stride : 1;
  double maxerr = 0.0, peak = 0.0, maxh = 0.0, ycom, vycom;
  int dmax = m->defects ? 0 : -1, rc;
  size_t steps = 0;
  m->com(b, s->q, s->p, &ycom, &vycom);
  di_ctime_push(h, 0.0, w->force);
  if (o->observe) o->observe(o->observe_ctx, b, s, w, ycom, vycom, 0.0);
  for (;;) {
    di_step(st, b, s, o->dt);
    steps++;
    observe_step(b, s, w, &ycom);
    /* the COM velocity only when it is read: the end test (after the wall
     * energy has fallen below end_e) and the observer; a non-finite momentum
     * shows in ycom one step later, or in the energy check */
    const int observe_now = o->observe && steps % (size_t)stride == 0;
    if (observe_now || w->energy <= end_e) vycom = com_vy(b, s);
    if (!isfinite(ycom) || !isfinite(vycom) || !isfinite(w->energy))
      return DI_FAIL(err, DI_ENUMERIC, "numerical failure at t = %g: non-finite state (time step %g too large?)", s->t, o->dt);
    double hh = dist0 - (ycom - w->ymin);
    if (hh > maxh) maxh = hh;
    if (w->force > peak) peak = w->force;
    di_ctime_push(h, s->t, w->force);
    if (observe_now) o->observe(o->observe_ctx, b, s, w, ycom, vycom, hh);
    int done = w->energy <= end_e && vycom > 0.0;
    if ((steps % (size_t)every == 0 || done) && (rc = check_energy(b, o, s, res->e0, &maxerr, &dmax, err))) return rc;
    if (done) break;
    if (s->t > plan->tmax)
      return DI_FAIL(err, DI_ENUMERIC, "no separation from the wall by t = %g (internal units); the run was stopped", plan->tmax);
    if ((double)steps >= plan->max_steps)   /* t + dt == t cannot stall the loop */
      return DI_FAIL(err, DI_ENUMERIC, "no separation from the wall within the step cap of %.0f steps", plan->max_steps);
    if (o->cancel && o->cancel(o->cancel_ctx)) return DI_FAIL(err, DI_EINTR, "interrupted at t = %g", s->t);
  }
  res->v_out = vycom;
  res->e = vycom / res->v_in;
  res->t_end = s->t;
  res->peak_force = peak;
  res->max_h = maxh;
  res->energy_error = maxerr;
  res->steps = steps;
  res->defects_max = dmax;
  return DI_OK;
}

int di_scene_impact_run(const struct di_scene *sc, const struct di_impact_opts *o, struct di_impact_result *res,
                        struct di_error *err)
{
  memset(res, 0, sizeof *res);
  if (sc->nbody != 1 || sc->pair)
    return DI_FAIL(err, DI_EINVAL, "a scene of %d bodies%s: only one body and the wall are implemented (two bodies: issue 14)",
                   sc->nbody, sc->pair ? " with a body-body law" : "");
  const struct di_body *b = sc->body[0].body;
  const struct di_model *m = b->model;
  int rc = check_opts(b, o, err);
  if (rc) return rc;
  double t0 = di_clock_seconds();
  struct di_state s;
  struct di_stepper st = { 0 };
  struct di_ctime h;
  if (di_ctime_init(&h, o->contact_frac, 0)) return DI_FAIL(err, DI_ENOMEM, "out of memory for the force history");
  rc = di_state_alloc(&s, b, err);
  if (rc) { di_ctime_free(&h); return rc; }
  if ((rc = di_stepper_init(&st, o->scheme, b, err))) goto out;
  struct di_wall w;
  double dist0;
  if ((rc = start_state(&sc->body[0], o, &s, &w, &dist0, res, err))) goto out;
  struct di_impact_plan plan;   /* step cap and limits, decided before the first step */
  if ((rc = di_impact_bounds(b, o, res->y_gap, &plan, err))) goto out;
  if ((rc = time_loop(b, o, &st, &s, &w, dist0, &plan, &h, res, err))) goto out;
  res->contact_time = di_ctime_span(&h);
  res->force_evals = s.force_evals;
  res->defects = m->defects ? m->defects(b, s.q) : -1;
  rigid_motion(b, &s, &res->vx_out, &res->omega_out, &res->L_out);
  if (o->finish) o->finish(o->finish_ctx, b, &s);
  res->elapsed_s = di_clock_seconds() - t0;
out:
  di_ctime_free(&h);
  di_stepper_free(&st);
  di_state_free(&s);
  return rc;
}

int di_impact_run(const struct di_body *b, const struct di_impact_opts *o,
                  struct di_impact_result *res, struct di_error *err)
{
  const struct di_scene sc = di_scene_one(b);
  return di_scene_impact_run(&sc, o, res, err);
}
