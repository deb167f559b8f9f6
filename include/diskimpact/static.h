/* diskimpact/static.h — static compression of a free disk held against the wall by a
 * uniform field g (issue 12: the 2D contact law of an impact, docs/theory.md §1.1).
 * The field V += M g y_com (model.h) and the wall are relaxed to equilibrium by damped
 * Strang splitting (kick dt/2, exact H0 flow dt, kick dt/2, p *= exp(-gamma dt)), from the
 * undeformed disk at the rigid-disk equilibrium.  At rest the wall force equals M g and
 *   h = (rest distance COM - lowest rim point) - (y_com - y_min),
 * the approach of the centre of mass to the contact with the wall's give removed (the
 * definition of hysteresis.h's h_own).  Internal units of the model. 
 * README units through di_body_units (units.h). */
#ifndef DISKIMPACT_STATIC_H
#define DISKIMPACT_STATIC_H

#include "diskimpact/model.h"

struct di_static_opts {
  double g;        /* field (> 0), internal units */
  double dt;       /* time step of the relaxation */
  double gamma;    /* damping rate (1/time) */
  double tmax;     /* give up after this time */
  double tol;      /* stop when |F_wall/(M g) - 1| < tol and the relative change of h over 1/gamma < tol */
  double *q_final; /* optional (n doubles): the final coordinates, relative to the start (internal) */
};

struct di_static_result {
  double h;        /* approach, internal length */
  double force;    /* wall force at the end (= M g at equilibrium) */
  double t;        /* relaxation time used */
  double y_com, y_min;
};

/* b->g is set during the run and restored: do not share b with a concurrent run. */
int di_static_compress(struct di_body *b, const struct di_static_opts *o, struct di_static_result *r,
                       struct di_error *err);

#endif
