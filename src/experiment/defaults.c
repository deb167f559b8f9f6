/* Defaults for the structs a caller fills (diskimpact/defaults.h): the CLI's
 * values, so library runs reproduce `diskimpact impact` bit for bit. */
#include <string.h>

#include "diskimpact/critical.h"
#include "diskimpact/compress.h"
#include "diskimpact/defaults.h"
#include "diskimpact/hysteresis.h"
#include "diskimpact/record.h"
#include "diskimpact/sweep.h"
#include "diskimpact/dem.h"
#include "diskimpact/theory.h"

void di_body_params_default(struct di_body_params *bp, const struct di_model *model)
{
  memset(bp, 0, sizeof *bp);
  /* every registered model's defaults (callers may fill .lattice and .modal by
   * hand after choosing either), the chosen one last: models sharing `any` */
  for (int i = 0; di_models[i]; i++)
    di_params_default(di_models[i]->params, (char *)bp + di_models[i]->params_offset);
  bp->model = model ? model : di_models[0];
  di_params_default(bp->model->params, di_body_params_data(bp));
}

int di_impact_opts_model_default(struct di_impact_opts *o, const struct di_model *model,
                                 const char *integrator, struct di_error *err)
{
  di_impact_opts_default(o);
  if (!model) model = di_models[0];
  const char *name = integrator ? integrator : model->default_scheme;
  o->scheme = di_scheme_find(name);
  if (!o->scheme)
    return DI_FAIL(err, DI_EINVAL, "integrator '%s' is not accepted; expected %s", name, di_scheme_names());
  int rc = di_model_scheme_check(model, o->scheme, err);
  if (rc) return rc;
  o->dt = di_model_dt_default(model, o->scheme);
  o->seed = 1;
  return DI_OK;
}

void di_lattice_params_default(struct di_lattice_params *p)
{
  memset(p, 0, sizeof *p);
  di_params_default(di_model_lattice.params, p);
}

void di_modal_params_default(struct di_modal_params *p)
{
  memset(p, 0, sizeof *p);
  di_params_default(di_model_modal.params, p);
}

int di_sweep_spec_default(struct di_sweep_spec *s, const struct di_model *model, const char *integrator,
                          struct di_error *err)
{
  memset(s, 0, sizeof *s);
  di_body_params_default(&s->body, model);
  s->samples = 1;
  return di_impact_opts_model_default(&s->impact, s->body.model, integrator, err);
}

void di_material_default(struct di_material *m)
{
  memset(m, 0, sizeof *m);
  m->poisson = 1.0 / 3.0;
}

int di_table_spec_default(struct di_table_spec *s, const struct di_model *model, struct di_error *err)
{
  memset(s, 0, sizeof *s);
  di_material_default(&s->mat);
  if (!model) model = di_model_find("modal");
  if (!model) model = di_models[0];
  di_body_params_default(&s->body, model);
  s->orientations = di_param_find(model->params, "theta") ? 12 : 1;
  return di_impact_opts_model_default(&s->impact, model, "sym4", err);
}

size_t di_abi_sizeof(const char *s)
{
#define DI_ABI(name) if (strcmp(s, #name) == 0) return sizeof(struct name);
  DI_ABI(di_error)
  DI_ABI(di_body)
  DI_ABI(di_lattice_params)
  DI_ABI(di_modal_params)
  DI_ABI(di_body_params)
  DI_ABI(di_param)
  DI_ABI(di_impact_opts)
  DI_ABI(di_impact_result)
  DI_ABI(di_sweep_spec)
  DI_ABI(di_sweep_row)
  DI_ABI(di_mode)
  DI_ABI(di_mode_table)
  DI_ABI(di_record)
  DI_ABI(di_hertz)
  DI_ABI(di_qs_opts)
  DI_ABI(di_qs_result)
  DI_ABI(di_material)
  DI_ABI(di_material_units)
  DI_ABI(di_table_spec)
  DI_ABI(di_table_row)
  DI_ABI(di_table_fit)
#undef DI_ABI
  return 0;
}
