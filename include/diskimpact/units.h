/* diskimpact/units.h — the one unit boundary.
 *
 * Every model works in its own internal units (model A: d0 = m = kappa = 1;
 * model B: R = M = c = 1, model.h) and every experiment API of the library
 * (impact.h, sweep.h, compress.h, critical.h, extrapolate.h, ensemble.h) takes
 * and returns the model's internal units.  README's units (SPEC §1) are
 *   length R, time R/c, speed c, mass M, energy M c^2, force M c^2/R;
 * struct di_units holds each of them expressed in the body's internal units,
 * so that  x_README = x_internal / u.X  and  x_internal = x_README * u.X.
 * This is the only place where the scale factors are formed: app/ and the
 * figures convert through it (multiplying or dividing by the same factor,
 * formed in the same order, as the code it replaced: bitwise identical).
 * A field g in c^2/R is g * u.speed * u.speed / u.length (that order).
 * The exception, stated in its header, is hysteresis.h, whose records are
 * already converted to README units (it divides by these same factors). */
#ifndef DISKIMPACT_UNITS_H
#define DISKIMPACT_UNITS_H

#include "diskimpact/model.h"

struct di_units {
  double length;   /* R = b->radius */
  double time;     /* R/c = b->radius / b->c */
  double speed;    /* c = b->c */
  double mass;     /* M = b->mass */
  double energy;   /* M c^2 = b->mass * b->c * b->c */
  double force;    /* M c^2 / R = b->mass * b->c * b->c / b->radius */
};

/* README units of body b in its internal units. */
struct di_units di_body_units(const struct di_body *b);

#endif
