/* diskimpact/impact.h — one normal impact of a body on the wall y = 0.
 *
 * Protocol (stated in every output header):
 *  - start: the body at rest internally (or thermal), COM velocity -v, lowest
 *    rim point at the height y_gap where the wall energy equals
 *    gap_eps * (M v^2 / 2) (found exactly: a rigid shift scales it by exp(-a0 dy));
 *  - end: COM moving away (vy > 0) and wall energy <= end_eps * (M v^2 / 2);
 *    then e = vy / v_in, with v_in the actual initial COM speed;
 *  - contact time: span between the first and the last time the total wall
 *    force exceeds contact_frac * (its peak), crossings interpolated linearly;
 *  - compression h: (rest distance COM - lowest rim point) - (y_com - y_min),
 *    i.e. the body's own deformation without the wall's give (y_min).
 * All quantities in the model's internal units unless the name says otherwise. */
#ifndef DISKIMPACT_IMPACT_H
#define DISKIMPACT_IMPACT_H

#include <stdint.h>

#include "diskimpact/integrate.h"
#include "diskimpact/model.h"

struct di_impact_opts {
  const struct di_scheme *scheme; /* integrator */
  double dt;              /* time step, internal units (> 0) */
  double v;               /* impact speed, internal units (> 0) */
  double temperature;     /* internal units; 0 = at rest */
  int keep_drift;         /* keep the thermal sample's COM drift */
  uint64_t seed, task;    /* random stream (seed, task) for T > 0 */
  double gap_eps;         /* start criterion, default 1e-12 */
  double end_eps;         /* end criterion, default 1e-12 */
  double contact_frac;    /* contact-time threshold, default 0.01 */
  double energy_tol;      /* |E - E0| / E0 above this is a numerical failure, default 1e-2 */
  int energy_every;       /* check the energy every this many steps, default 64 */
  double tmax;            /* give up (numerical failure) after this time; 0 = automatic */
  /* Optional per-step observer (trace files, hysteresis); stride in steps. */
  void (*observe)(void *ctx, const struct di_body *b, const struct di_state *s,
                  const struct di_wall *w, double ycom, double vycom, double h);
  void *observe_ctx;
  int observe_stride;     /* default 1 */
  /* Optional: called once with the final state of a successful run (residual
   * deformation, final-position dumps); NULL = none. */
  void (*finish)(void *ctx, const struct di_body *b, const struct di_state *s);
  void *finish_ctx;
  /* Optional: called once per step; nonzero return stops the run (DI_EINTR). */
  int (*cancel)(void *ctx);
  void *cancel_ctx;
};

struct di_impact_result {
  double v_in;            /* actual initial COM speed (internal) */
  double v_out;           /* final COM velocity, + = away from the wall */
  double e;               /* v_out / v_in */
  double contact_time;    /* internal time units */
  double t_end;           /* time at which the end criterion was met */
  double y_gap;           /* start height of the lowest rim point */
  double peak_force;      /* peak total wall force */
  double max_h;           /* maximal own compression h */
  double energy_error;    /* max |E - E0| / E0 over the checks */
  double e0;              /* initial total energy */
  size_t steps;           /* time steps taken */
  size_t force_evals;     /* force (or vector-field) evaluations */
  int defects;            /* model defects after the impact (flipped triangles), -1 if n/a */
  int defects_max;        /* maximum during the impact, -1 if n/a */
  double elapsed_s;       /* wall-clock seconds */
  /* rigid motion along the wall and spin (scene.h; NaN when the model has no such coordinates) */
  double vx_in, vx_out;   /* COM velocity along the wall before and after */
  double omega_in, omega_out; /* rigid spin L / I before and after */
  double L_in, L_out;     /* angular momentum about the COM before and after */
};

/* Bounds of a run, decided before its first step. */
struct di_impact_plan {
  double y_gap;           /* start height of the lowest rim point (T = 0) */
  double tmax;            /* physical duration limit (o->tmax, or di_impact_tmax) */
  double max_steps;       /* step cap: ceil(tmax / dt) + 16; the run stops (DI_ENUMERIC) there */
  double bytes;           /* peak memory of one run: state, stepper, force history */
};
#define DI_IMPACT_STEP_LIMIT 2e9    /* a plan with a larger step cap is refused (DI_EINVAL) */
#define DI_IMPACT_WORK_LIMIT 1e14   /* ... or with more step-coordinates (hours of CPU) */
/* Automatic duration limit for body radius R, sound speed c, speed v, start height y_gap. */
double di_impact_tmax(double R, double c, double v, double y_gap);
/* The plan of di_impact_run(b, o) at T = 0; DI_EINVAL naming --v/--dt/the body size when
 * a limit is exceeded (di_impact_run refuses the same runs). */
int di_impact_plan(const struct di_body *b, const struct di_impact_opts *o, struct di_impact_plan *p, struct di_error *err);

/* Defaults for everything but scheme, dt and v. */
void di_impact_opts_default(struct di_impact_opts *o);
/* Run one impact: the scene of b alone (scene.h, di_scene_impact_run with vx = omega = 0).
 * DI_ENUMERIC on NaN, energy error above energy_tol, or no separation. */
int di_impact_run(const struct di_body *b, const struct di_impact_opts *o,
                  struct di_impact_result *res, struct di_error *err);

#endif
