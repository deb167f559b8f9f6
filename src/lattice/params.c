/* Model A's parameters as a field table (diskimpact/param.h) and its
 * construction, size-estimate, point and residual hooks. */
#include "params.h"

#include <math.h>
#include <stdlib.h>

#define LP(field) offsetof(struct di_lattice_params, field)

static const char *const wall_names[] = { "all", "rim", NULL };      /* enum di_wall_mode order */
static const char *const spring_names[] = { "nonlinear", "linear", NULL };  /* enum di_spring_law order */

const struct di_param di_lattice_param_table[] = {
  { .name = "radius", .type = DI_PARAM_DOUBLE, .offset = LP(radius), .def = "20", .lo = 2.0, .hi = 2000.0,
    .flags = DI_PARAM_LO_INCL | DI_PARAM_SIZE, .unit = "d0", .metavar = "R", .form = "a radius in d0 from 2 to 2000",
    .doc = "disk radius in d0 (20 -> 1459 points; >= 2)", .json = "radius_d0" },
  { .name = "theta", .type = DI_PARAM_ANGLE, .offset = LP(theta), .def = "0", .lo = -360.0, .hi = 360.0,
    .flags = DI_PARAM_LO_INCL | DI_PARAM_CMD, .unit = "deg", .metavar = "DEG",
    .form = "an angle in degrees from -360 to 360", .doc = "orientation in degrees (0: a bond along the wall)",
    .json = "theta_deg" },
  { .name = "wall", .type = DI_PARAM_CHOICE, .offset = LP(wall), .def = "all", .metavar = "all|rim",
    .form = "all or rim", .doc = "every point or only rim points feel the wall", .choices = wall_names, .json = "wall" },
  { .name = "a0", .type = DI_PARAM_DOUBLE, .offset = LP(a0), .def = "100", .lo = 0.0, .hi = 1e6, .unit = "1/d0",
    .metavar = "A", .form = "a positive number (1/d0)", .doc = "wall stiffness", .json = "a0" },
  { .name = "kappa-disorder", .type = DI_PARAM_DOUBLE, .offset = LP(kappa_disorder), .def = "0", .lo = 0.0,
    .hi = 0.999, .flags = DI_PARAM_LO_INCL, .metavar = "S", .form = "a number in [0, 0.999]",
    .doc = "spring constants uniform in [1-S, 1+S]" },
  { .name = "springs", .type = DI_PARAM_CHOICE, .offset = LP(springs), .def = "nonlinear",
    .metavar = "nonlinear|linear", .form = "nonlinear or linear",
    .doc = "(|r_ij| - d0)^2 springs (the paper's) or linearised about the rest lattice", .choices = spring_names },
  { .name = "seed", .type = DI_PARAM_U64, .offset = LP(disorder_seed), .def = "1", .flags = DI_PARAM_SHARED,
    .metavar = "S", .doc = "seed of the spring-constant disorder (the run's --seed)" },
  { .name = NULL },
};

int di_lattice_create_hook(const void *params, struct di_body **out, struct di_error *err)
{
  struct di_lattice *L;
  int rc = di_lattice_create(params, &L, err);
  if (rc) return rc;
  *out = (struct di_body *)L;
  return DI_OK;
}

void di_lattice_estimate_hook(const void *params, struct di_body_estimate *e)
{
  const struct di_lattice_params *P = params;
  /* triangular lattice, sites within R: N ~ (2 pi / sqrt 3) R^2 plus the rim */
  const double R = P->radius, N = 2.0 * M_PI / sqrt(3.0) * R * R + 2.0 * M_PI * R + 1.0;
  e->coords = 2.0 * N;
  e->bytes = 160.0 * N;   /* topology, rest sites, triangles, spring tables (lattice.c) */
  e->radius = R;          /* internal units: d0, c = d0 sqrt(kappa/m) = 1 */
  e->c = 1.0;
}

int di_lattice_points_hook(const struct di_body *b) { return ((const struct di_lattice *)b)->npoints; }

static int cmp_int(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

/* q = (x of every point, y of every point); p likewise, m = 1 per point. */
void di_lattice_point_hook(const struct di_body *b, const double *q, const double *p, int i, struct di_point *pt)
{
  const struct di_lattice *L = (const struct di_lattice *)b;
  const int N = L->npoints;
  pt->x = q[i];
  pt->y = q[N + i];
  pt->vx = p ? p[i] : 0.0;
  pt->vy = p ? p[N + i] : 0.0;
  pt->x0 = L->x0[i];
  pt->y0 = L->y0[i];
  pt->rim = bsearch(&i, L->rim, (size_t)L->nrim, sizeof *L->rim, cmp_int) != NULL;   /* rim[] ascends */
}

int di_lattice_residual_hook(const struct di_body *b, const double *q, double bond_tol, struct di_lattice_residual *r,
                             struct di_error *err)
{
  return di_lattice_residual((const struct di_lattice *)b, q, bond_tol, r, err);
}
