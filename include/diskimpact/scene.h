/* diskimpact/scene.h — a scene: one or more bodies, each a model instance with
 * a centre-of-mass position, velocity and spin, and the contact laws between
 * them and the wall (contact.h).
 *
 * Today a scene holds one body and the wall y = 0; the body meets the wall
 * through its own law (body->wall, set by the owner with di_body_set_wall
 * before any run; NULL = its model's exponential wall).  The normal impact of
 * di_impact_run is the scene {one body, vx = omega = 0}.  Two bodies and a
 * body-body law (issue 14) use the same structs: `pair` names the law and a
 * second entry of `body`; di_scene_impact_run refuses them until then.
 *
 * Units: the bodies' internal units (impact.h). */
#ifndef DISKIMPACT_SCENE_H
#define DISKIMPACT_SCENE_H

#include "diskimpact/contact.h"
#include "diskimpact/impact.h"
#include "diskimpact/model.h"

#define DI_SCENE_MAXBODIES 2

/* One body of a scene and its rigid initial motion besides the normal approach
 * (the speed -v_y = o->v and the start height come from the impact protocol). */
struct di_scene_body {
  const struct di_body *body; /* a model instance (shared read-only; its wall law is body->wall) */
  double x;                   /* COM x at t = 0, internal length (0 = as created) */
  double vx;                  /* COM velocity along the wall (+x), internal units */
  double omega;               /* rigid spin about the COM, counter-clockwise +, internal 1/time */
};

struct di_scene {
  int nbody;                  /* number of bodies: 1 today (with the wall); 2 is issue 14 */
  struct di_scene_body body[DI_SCENE_MAXBODIES];
  const struct di_contact *pair; /* body-body law (issue 14); NULL for a wall impact */
};

/* A scene of one body b at rest along the wall (the normal impact). */
struct di_scene di_scene_one(const struct di_body *b);
/* Run the impact protocol of impact.h on the scene: body 0 approaches the wall
 * at o->v with its (x, vx, omega); res also gets the tangential and spin
 * observables (vx_in/out, omega_in/out, L_in/out). DI_EINVAL for nbody != 1. */
int di_scene_impact_run(const struct di_scene *sc, const struct di_impact_opts *o, struct di_impact_result *res,
                        struct di_error *err);

#endif
