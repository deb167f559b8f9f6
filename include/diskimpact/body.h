/* diskimpact/body.h — create a body of either model from one parameter set,
 * the single place where a model is chosen by name. */
#ifndef DISKIMPACT_BODY_H
#define DISKIMPACT_BODY_H

#include "diskimpact/lattice.h"
#include "diskimpact/modal.h"
#include "diskimpact/model.h"
#include "diskimpact/integrate.h"

struct di_body_params {
  const struct di_model *model;   /* &di_model_lattice or &di_model_modal */
  struct di_lattice_params lattice; /* model A (theta is overridden per orientation by sweeps) */
  struct di_modal_params modal;   /* model B */
};

/* Registered models, NULL-terminated; lookup by --model name. */
extern const struct di_model *const di_models[];
const struct di_model *di_model_find(const char *name);
int di_body_create(const struct di_body_params *par, struct di_body **out, struct di_error *err);
/* Size of a body before it is built (for resource limits): upper estimates. */
struct di_body_estimate {
  double coords;        /* generalised coordinates (struct di_body.n) */
  double bytes;         /* memory of the body itself (shared by its runs) */
  double radius, c;     /* R and the sound speed in the model's internal units */
};
void di_body_params_estimate(const struct di_body_params *par, struct di_body_estimate *e);
/* Number of points (model A) or modes (model B): b->model->size(b). */
int di_body_size(const struct di_body *b);
/* The model's default time step for a scheme, in its internal time unit. */
double di_model_dt_default(const struct di_model *m, const struct di_scheme *sc);
/* DI_EINVAL naming the scheme and why when it cannot integrate model m. */
int di_model_scheme_check(const struct di_model *m, const struct di_scheme *sc, struct di_error *err);
/* The scheme used when none is named (m->default_scheme). */
const struct di_scheme *di_model_default_scheme(const struct di_model *m);

#endif
