/* Model registry and body factory. */
#include "diskimpact/body.h"

#include <string.h>

const struct di_model *const di_models[] = { &di_model_lattice, &di_model_modal, NULL };

const struct di_model *di_model_find(const char *name)
{
  for (int i = 0; di_models[i]; i++)
    if (strcmp(di_models[i]->name, name) == 0) return di_models[i];
  return NULL;
}

int di_body_create(const struct di_body_params *par, struct di_body **out, struct di_error *err)
{
  *out = NULL;
  if (par->model == &di_model_lattice) {
    struct di_lattice *L;
    int rc = di_lattice_create(&par->lattice, &L, err);
    if (rc) return rc;
    *out = (struct di_body *)L;
    return DI_OK;
  }
  if (par->model == &di_model_modal) {
    struct di_modal *M;
    int rc = di_modal_create(&par->modal, &M, err);
    if (rc) return rc;
    *out = (struct di_body *)M;
    return DI_OK;
  }
  return DI_FAIL(err, DI_EINVAL, "unknown model");
}

int di_body_size(const struct di_body *b)
{
  if (b->model == &di_model_lattice) return ((const struct di_lattice *)b)->npoints;
  return (int)b->n - 1;
}
