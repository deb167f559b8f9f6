/* One normal impact (protocol in diskimpact/impact.h). */
#include "diskimpact/clock.h"
#include "diskimpact/contact_time.h"
#include "diskimpact/impact.h"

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

int di_impact_run(const struct di_body *b, const struct di_impact_opts *o,
                  struct di_impact_result *res, struct di_error *err)
{
  const struct di_model *m = b->model;
  memset(res, 0, sizeof *res);
  if (!(o->v > 0.0) || !isfinite(o->v))
    return DI_FAIL(err, DI_EINVAL, "impact speed must be a positive number, got %g", o->v);
  if (!(o->dt > 0.0) || !isfinite(o->dt))
    return DI_FAIL(err, DI_EINVAL, "time step must be a positive number, got %g", o->dt);
  if (!(o->temperature >= 0.0) || !isfinite(o->temperature))
    return DI_FAIL(err, DI_EINVAL, "temperature must be >= 0, got %g", o->temperature);
  if (!(0.5 * b->mass * o->v * o->v * o->gap_eps > 0.0))
    return DI_FAIL(err, DI_EINVAL, "--v %g c is too small: its kinetic energy underflows; use a larger --v", o->v / b->c);

  double t0 = di_clock_seconds();
  struct di_state s;
  struct di_stepper st = { 0 };
  struct di_ctime h;
  if (di_ctime_init(&h, o->contact_frac, 0)) return DI_FAIL(err, DI_ENOMEM, "out of memory for the force history");
  int rc = di_state_alloc(&s, b, err);
  if (rc) { di_ctime_free(&h); return rc; }
  rc = di_stepper_init(&st, o->scheme, b, err);
  if (rc) goto out;

  struct di_rng rng;
  di_rng_init(&rng, o->seed, o->task);
  struct di_init ini = { .v = o->v, .y_gap = 0.0, .temperature = o->temperature,
                         .keep_drift = o->keep_drift };
  const double ke_ref = 0.5 * b->mass * o->v * o->v;

  /* Start height: wall energy at y_gap = 0, then shift so it is gap_eps * KE. */
  struct di_rng rng0 = rng;
  rc = m->init_state(b, &ini, &s, o->temperature > 0 ? &rng : NULL, err);
  if (rc) goto out;
  struct di_wall w;
  m->wall(b, s.q, &w);
  double lowest0 = w.ymin;  /* = 0 by construction */
  ini.y_gap = w.energy > 0 ? fmax(0.0, log(w.energy / (o->gap_eps * ke_ref)) / b->a0) : 0.0;
  rng = rng0;
  rc = m->init_state(b, &ini, &s, o->temperature > 0 ? &rng : NULL, err);
  if (rc) goto out;
  (void)lowest0;
  res->y_gap = ini.y_gap;

  double ycom, vycom;
  m->com(b, s.q, s.p, &ycom, &vycom);
  m->wall(b, s.q, &w);
  const double dist0 = ycom - w.ymin;  /* rest distance COM - lowest rim point */
  res->v_in = -vycom;
  const double E0 = m->energy(b, s.q, s.p, s.work);
  res->e0 = E0;
  if (!(res->v_in > 0.0)) {
    rc = DI_FAIL(err, DI_EINVAL, "the thermal sample moves away from the wall (COM velocity %g); use a lower temperature or remove the drift", vycom);
    goto out;
  }
  struct di_impact_plan plan;   /* step cap and limits, decided before the first step */
  if ((rc = di_impact_bounds(b, o, ini.y_gap, &plan, err))) goto out;
  const double tmax = plan.tmax;
  const double end_e = o->end_eps * ke_ref;
  const int every = o->energy_every > 0 ? o->energy_every : 64;
  const int stride = o->observe_stride > 0 ? o->observe_stride : 1;
  double maxerr = 0.0, peak = 0.0, maxh = 0.0;
  int dmax = m->defects ? 0 : -1;
  size_t steps = 0;
  di_ctime_push(&h, 0.0, w.force);
  if (o->observe) o->observe(o->observe_ctx, b, &s, &w, ycom, vycom, 0.0);

  for (;;) {
    di_step(&st, b, &s, o->dt);
    steps++;
    observe_step(b, &s, &w, &ycom);
    /* the COM velocity only when it is read: the end test (after the wall
     * energy has fallen below end_e) and the observer; a non-finite momentum
     * shows in ycom one step later, or in the energy check */
    const int observe_now = o->observe && steps % (size_t)stride == 0;
    if (observe_now || w.energy <= end_e) vycom = com_vy(b, &s);
    if (!isfinite(ycom) || !isfinite(vycom) || !isfinite(w.energy)) {
      rc = DI_FAIL(err, DI_ENUMERIC, "numerical failure at t = %g: non-finite state (time step %g too large?)", s.t, o->dt);
      goto out;
    }
    double hh = dist0 - (ycom - w.ymin);
    if (hh > maxh) maxh = hh;
    if (w.force > peak) peak = w.force;
    di_ctime_push(&h, s.t, w.force);
    if (observe_now) o->observe(o->observe_ctx, b, &s, &w, ycom, vycom, hh);
    int done = w.energy <= end_e && vycom > 0.0;
    if (steps % (size_t)every == 0 || done) {
      double E = m->energy(b, s.q, s.p, s.work);
      double rel = fabs(E - E0) / fabs(E0);
      if (!(rel <= o->energy_tol)) {
        rc = DI_FAIL(err, DI_ENUMERIC, "numerical failure at t = %g: relative energy error %.3g exceeds %g (time step %g too large?)",
                     s.t, rel, o->energy_tol, o->dt);
        goto out;
      }
      if (rel > maxerr) maxerr = rel;
      if (m->defects) {
        int d = m->defects(b, s.q);
        if (d > dmax) dmax = d;
      }
    }
    if (done) break;
    if (s.t > tmax) {
      rc = DI_FAIL(err, DI_ENUMERIC, "no separation from the wall by t = %g (internal units); the run was stopped", tmax);
      goto out;
    }
    if ((double)steps >= plan.max_steps) {   /* t + dt == t cannot stall the loop */
      rc = DI_FAIL(err, DI_ENUMERIC, "no separation from the wall within the step cap of %.0f steps", plan.max_steps);
      goto out;
    }
    if (o->cancel && o->cancel(o->cancel_ctx)) {
      rc = DI_FAIL(err, DI_EINTR, "interrupted at t = %g", s.t);
      goto out;
    }
  }
  res->v_out = vycom;
  res->e = vycom / res->v_in;
  res->t_end = s.t;
  res->peak_force = peak;
  res->max_h = maxh;
  res->contact_time = di_ctime_span(&h);
  res->energy_error = maxerr;
  res->steps = steps;
  res->force_evals = s.force_evals;
  res->defects = m->defects ? m->defects(b, s.q) : -1;
  res->defects_max = dmax;
  if (o->finish) o->finish(o->finish_ctx, b, &s);
  res->elapsed_s = di_clock_seconds() - t0;
out:
  di_ctime_free(&h);
  di_stepper_free(&st);
  di_state_free(&s);
  return rc;
}
