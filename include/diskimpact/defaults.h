/* diskimpact/defaults.h — defaults for every struct a caller fills, so a
 * program (examples/, the Python package) writes no struct by hand:
 *
 *   struct di_body_params bp;  di_body_params_default(&bp, di_model_find("modal"));
 *   struct di_impact_opts o;   di_impact_opts_model_default(&o, bp.model, NULL, &err);
 *   di_body_create(&bp, &b, &err);  o.v = 0.1 * b->c;  di_impact_run(b, &o, &r, &err);
 *
 * The values are the CLI's defaults (README "Models and integrators"), so a
 * library run with them reproduces `diskimpact impact` bit for bit. */
#ifndef DISKIMPACT_DEFAULTS_H
#define DISKIMPACT_DEFAULTS_H

#include "diskimpact/body.h"
#include "diskimpact/impact.h"
#include "diskimpact/dem.h"
#include "diskimpact/sweep.h"

/* Model A: R = 20 d0, theta = 0, a0 = 100/d0, every point feels the wall, no
 * disorder (seed 1). Model B: nmax = kmax = 30 (424 modes), sigma = 1/3,
 * a0 = 500/R, automatic quadrature, cos parity (set DI_MODAL_ALL for T > 0,
 * as the CLI's --parity auto does). model = NULL means model A. */
void di_body_params_default(struct di_body_params *bp, const struct di_model *model);

/* di_impact_opts_default plus the integrator (name, or NULL for the model's
 * default: rk4 for model A, sym4 for model B) and its default dt for the model.
 * v stays 0: set it (internal units, i.e. v_in_c * body->c) before the run.
 * DI_EINVAL for an unknown integrator or rkn4 on model B. */
int di_impact_opts_model_default(struct di_impact_opts *o, const struct di_model *model,
                                 const char *integrator, struct di_error *err);

/* One model's own params struct at its table's defaults (the same values as
 * di_body_params_default gives that model). */
void di_lattice_params_default(struct di_lattice_params *p);
void di_modal_params_default(struct di_modal_params *p);

/* A sweep of `model` (NULL = the first registered) with the CLI's defaults:
 * body defaults, the integrator (NULL = the model's default) at its default
 * dt, 1 sample, default threads; set v/nv (internal units) and theta/ntheta
 * (or leave ntheta 0 for one orientation, theta 0) before di_sweep_run. */
int di_sweep_spec_default(struct di_sweep_spec *s, const struct di_model *model, const char *integrator,
                          struct di_error *err);

/* A material with Poisson's ratio 1/3 and no thickness (forces per unit
 * thickness); youngs, density and radius are 0: set them (SI). */
void di_material_default(struct di_material *m);
/* `diskimpact table`'s defaults for `model` (NULL = modal, the table's
 * default): material as di_material_default, sym4 at its default dt, 12
 * orientations for a model with an orientation parameter, else 1. */
int di_table_spec_default(struct di_table_spec *s, const struct di_model *model, struct di_error *err);

/* sizeof of the public structs by name ("di_impact_opts", ...), 0 if unknown:
 * lets a binding that declares the structs itself (the cffi package) check its
 * layout against the library it loaded. */
size_t di_abi_sizeof(const char *struct_name);

#endif
