/* diskimpact/body.h — the model registry and the body factory: a body of any
 * registered model from one parameter set, chosen by name. */
#ifndef DISKIMPACT_BODY_H
#define DISKIMPACT_BODY_H

#include <stdio.h>

#include "diskimpact/lattice.h"
#include "diskimpact/modal.h"
#include "diskimpact/model.h"
#include "diskimpact/integrate.h"
#include "diskimpact/param.h"

/* Bytes a model's params struct may take in di_body_params.any. */
#define DI_PARAMS_MAX 256

/* The parameters of one body of any registered model: the model's own params
 * struct lives at model->params_offset (lattice and modal have named members
 * for the callers that fill them by hand; every other model uses `any`). */
struct di_body_params {
  const struct di_model *model;     /* from di_model_find / di_model_lookup */
  struct di_lattice_params lattice; /* model A (theta is overridden per orientation by sweeps) */
  struct di_modal_params modal;     /* model B */
  union { double d; uint64_t u; void *ptr; unsigned char bytes[DI_PARAMS_MAX]; } any;  /* any other model */
};

/* Registered models, NULL-terminated, built-in ones first (src/experiment/body.c). */
extern const struct di_model *di_models[];
/* Register one more model (a plug-in or test model) before any body is built;
 * DI_EINVAL when its name is taken, its params do not fit DI_PARAMS_MAX or
 * the registry is full. Not thread-safe: call it at start-up. */
int di_model_register(const struct di_model *m, struct di_error *err);
const struct di_model *di_model_find(const char *name);
/* The model called `model` (NULL: the first registered one) of body shape
 * `body` (NULL: "disk" unless model is named); DI_EINVAL naming the parameter
 * ("model" or "body") and the registered choices when there is none. */
const struct di_model *di_model_lookup(const char *model, const char *body, struct di_error *err);
/* "lattice|modal": the registered model names (of body shape `body`, NULL = all). */
const char *di_model_names(const char *body);
/* "disk": the registered body shapes. */
const char *di_body_names(void);

/* The model's params struct inside bp. */
void *di_body_params_data(struct di_body_params *bp);
const void *di_body_params_cdata(const struct di_body_params *bp);
/* Set one parameter of bp's model from text (diskimpact/param.h: di_param_set). */
int di_body_params_set(struct di_body_params *bp, const char *name, const char *value, struct di_error *err);
/* Apply the model's cross-field rules for a run at this temperature (internal units). */
void di_body_params_resolve(struct di_body_params *bp, double temperature);
/* "key": value, of the model's JSON keys (impact --json), in table order. */
void di_body_params_json(FILE *fp, const struct di_body_params *bp);
/* "radius 20 d0, theta 0 deg, ...": the model's parameters for output headers. */
void di_body_params_text(FILE *fp, const struct di_body_params *bp);
/* FNV-1a of the model name and every parameter, folded into h (sweep fingerprint). */
uint64_t di_body_params_hash(const struct di_body_params *bp, uint64_t h);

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
