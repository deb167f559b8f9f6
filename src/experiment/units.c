/* The unit boundary (diskimpact/units.h): README units in a body's internal units. */
#include "diskimpact/units.h"

struct di_units di_body_units(const struct di_body *b)
{
  struct di_units u;
  u.length = b->radius;
  u.time = b->radius / b->c;
  u.speed = b->c;
  u.mass = b->mass;
  u.energy = b->mass * b->c * b->c;
  u.force = b->mass * b->c * b->c / b->radius;
  return u;
}
