/* The lattice sphere's parameters as a field table (diskimpact/param.h) and
 * its create/estimate hooks, so the registry (src/experiment/body.c) can
 * build it as `--model lattice --body sphere`. */
#include <assert.h>
#include <math.h>
#include <stddef.h>

#include "diskimpact/body.h"
#include "diskimpact/lattice3d.h"
#include "diskimpact/param.h"

static_assert(sizeof(struct di_lattice3d_params) <= DI_PARAMS_MAX, "lattice sphere params must fit di_body_params.any");

#define L3P(field) offsetof(struct di_lattice3d_params, field)

/* defaults and ranges as di_lattice3d_params_default and the checks of di_lattice3d_build */
const struct di_param di_lattice3d_param_table[] = {
  { .name = "radius", .type = DI_PARAM_DOUBLE, .offset = L3P(radius), .def = "10", .lo = 2.0, .hi = 200.0,
    .flags = DI_PARAM_LO_INCL | DI_PARAM_SIZE, .unit = "d0", .metavar = "R", .form = "a radius in d0 from 2 to 200",
    .doc = "sphere radius in d0 (fcc sites with |r| <= R; 10 -> 5 thousand points)", .json = "radius_d0" },
  { .name = "theta", .type = DI_PARAM_ANGLE, .offset = L3P(theta), .def = "0", .lo = -360.0, .hi = 360.0,
    .flags = DI_PARAM_LO_INCL | DI_PARAM_CMD, .unit = "deg", .metavar = "DEG",
    .form = "an angle in degrees from -360 to 360", .doc = "orientation: cube axes turned by theta about z (after phi)",
    .json = "theta_deg" },
  { .name = "phi", .type = DI_PARAM_ANGLE, .offset = L3P(phi), .def = "0", .lo = -360.0, .hi = 360.0,
    .flags = DI_PARAM_LO_INCL, .unit = "deg", .metavar = "DEG", .form = "an angle in degrees from -360 to 360",
    .doc = "orientation: cube axes turned by phi about x first (0, 0: a cube face toward the wall)", .json = "phi_deg" },
  { .name = "a0", .type = DI_PARAM_DOUBLE, .offset = L3P(a0), .def = "100", .lo = 0.0, .hi = 1e6, .unit = "1/d0",
    .metavar = "A", .form = "a positive number (1/d0)", .doc = "wall stiffness", .json = "a0" },
  { .name = "k2", .type = DI_PARAM_DOUBLE, .offset = L3P(k2), .def = "0.25", .lo = 0.0, .hi = 10.0,
    .flags = DI_PARAM_LO_INCL, .unit = "k1", .metavar = "K", .form = "a number in [0, 10] (units of k1)",
    .doc = "next-nearest-neighbour spring constant (0.25: isotropic, sigma 1/4)", .json = "k2" },
  { .name = NULL },
};

int di_lattice3d_create_hook(const void *params, struct di_body **out, struct di_error *err)
{
  return di_lattice3d_create(params, out, err);
}

void di_lattice3d_estimate_hook(const void *params, struct di_body_estimate *e)
{
  const struct di_lattice3d_params *P = params;
  /* fcc: 4 sites per cubic cell a^3 = 2 sqrt 2 d0^3, i.e. sqrt 2 / d0^3, inside (4/3) pi R^3, plus a skin */
  const double R = P->radius + 1.0, N = sqrt(2.0) * 4.0 / 3.0 * M_PI * R * R * R;
  struct di_lattice3d_elastic el;
  di_lattice3d_elastic(P->k2, &el);
  e->coords = 3.0 * N;
  e->bytes = 200.0 * N;   /* sites, rest positions, bond runs, tetrahedra (lattice3d.c) */
  e->radius = P->radius;  /* internal units d0 = m = k1 = 1 */
  e->c = el.c;
}
