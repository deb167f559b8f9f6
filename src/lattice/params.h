/* Model A's parameter table and construction hooks (params.c), spliced into
 * the di_model_lattice descriptor by one line. */
#ifndef DI_LATTICE_PARAMS_H
#define DI_LATTICE_PARAMS_H

#include <stddef.h>

#include "diskimpact/body.h"

extern const struct di_param di_lattice_param_table[];
int di_lattice_create_hook(const void *params, struct di_body **out, struct di_error *err);
void di_lattice_estimate_hook(const void *params, struct di_body_estimate *e);
int di_lattice_points_hook(const struct di_body *b);
void di_lattice_point_hook(const struct di_body *b, const double *q, const double *p, int i, struct di_point *pt);
int di_lattice_residual_hook(const struct di_body *b, const double *q, double bond_tol, struct di_lattice_residual *r,
                             struct di_error *err);

#define DI_LATTICE_DESCRIPTOR_PARAMS                                                                       \
  .body = "disk", .params = di_lattice_param_table, .params_size = sizeof(struct di_lattice_params),       \
  .params_offset = offsetof(struct di_body_params, lattice), .create = di_lattice_create_hook,             \
  .estimate = di_lattice_estimate_hook, .defects_key = "plastic_flips", .poisson = 1.0 / 3.0, .points = di_lattice_points_hook,  \
  .point = di_lattice_point_hook, .residual = di_lattice_residual_hook

#endif
