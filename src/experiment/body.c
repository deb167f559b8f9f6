/* Model registry and body factory: nothing here names a model. */
#include "diskimpact/body.h"

#include <math.h>
#include <string.h>

#include "diskimpact/lattice3d.h"
#include "diskimpact/sphere.h"

#define DI_MODELS_MAX 16

/* The registry: adding a library model is one line here. */
const struct di_model *di_models[DI_MODELS_MAX + 1] = {
  &di_model_lattice,
  &di_model_modal,
  &di_model_lattice3d,      /* --model lattice --body sphere (after the disks: --model lattice alone is the disk) */
  &di_model_modal_sphere,   /* --model modal --body sphere */
  NULL,
};

int di_model_register(const struct di_model *m, struct di_error *err)
{
  int n = 0;
  for (; di_models[n]; n++)
    if (di_models[n] == m) return DI_OK;
    else if (strcmp(di_models[n]->name, m->name) == 0 && strcmp(di_models[n]->body, m->body ? m->body : "") == 0)
      return DI_FAIL(err, DI_EINVAL, "model: the name '%s' (body %s) is registered already", m->name, m->body);
  if (m->params_size > DI_PARAMS_MAX && m->params_offset == offsetof(struct di_body_params, any))
    return DI_FAIL(err, DI_EINVAL, "model %s: its params take %zu bytes, more than DI_PARAMS_MAX = %d", m->name,
                   m->params_size, DI_PARAMS_MAX);
  if (m->params_offset + m->params_size > sizeof(struct di_body_params))
    return DI_FAIL(err, DI_EINVAL, "model %s: params_offset %zu + size %zu lie outside struct di_body_params", m->name,
                   m->params_offset, m->params_size);
  if (!m->create || !m->body) return DI_FAIL(err, DI_EINVAL, "model %s: no create hook or body shape", m->name);
  if (n >= DI_MODELS_MAX) return DI_FAIL(err, DI_EINVAL, "model: the registry is full (%d models)", DI_MODELS_MAX);
  di_models[n] = m;
  di_models[n + 1] = NULL;
  return DI_OK;
}

const struct di_model *di_model_find(const char *name)
{
  for (int i = 0; di_models[i]; i++)
    if (strcmp(di_models[i]->name, name) == 0) return di_models[i];
  return NULL;
}

static void join(char *buf, size_t n, const char *word)
{
  size_t len = strlen(buf);
  if (len) snprintf(buf + len, n - len, "|%s", word);
  else snprintf(buf, n, "%s", word);
}

const char *di_model_names(const char *body)
{
  static char buf[256];
  buf[0] = '\0';
  for (int i = 0; di_models[i]; i++) {
    if (body && strcmp(di_models[i]->body, body) != 0) continue;
    int seen = 0;   /* a name may stand for one model per body shape: list it once */
    for (int j = 0; j < i; j++) seen |= (!body || strcmp(di_models[j]->body, body) == 0) && strcmp(di_models[j]->name, di_models[i]->name) == 0;
    if (!seen) join(buf, sizeof buf, di_models[i]->name);
  }
  return buf;
}

const char *di_body_names(void)
{
  static char buf[256];
  buf[0] = '\0';
  for (int i = 0; di_models[i]; i++) {
    int seen = 0;
    for (int j = 0; j < i; j++) seen |= strcmp(di_models[j]->body, di_models[i]->body) == 0;
    if (!seen) join(buf, sizeof buf, di_models[i]->body);
  }
  return buf;
}

const struct di_model *di_model_lookup(const char *model, const char *body, struct di_error *err)
{
  if (model) {
    const struct di_model *m = di_model_find(model);
    if (!m) return DI_FAIL(err, DI_EINVAL, "model: '%s' is not accepted; expected %s", model, di_model_names(NULL)), NULL;
    /* one name may stand for one model per body shape (lattice: the disk and the sphere) */
    for (int i = 0; body && di_models[i]; i++)
      if (strcmp(di_models[i]->name, model) == 0 && strcmp(di_models[i]->body, body) == 0) return di_models[i];
    if (body && strcmp(m->body, body) != 0)
      return DI_FAIL(err, DI_EINVAL, "body: model %s is a %s, not a %s; for body %s use model %s", model, m->body, body, body,
                     *di_model_names(body) ? di_model_names(body) : "(none registered yet)"), NULL;
    return m;
  }
  const char *want = body ? body : "disk";
  for (int i = 0; di_models[i]; i++)
    if (strcmp(di_models[i]->body, want) == 0) return di_models[i];
  DI_FAIL(err, DI_EINVAL, "body: '%s' is not accepted: no model of that body shape is registered (bodies: %s)", want,
          di_body_names());
  return NULL;
}

void *di_body_params_data(struct di_body_params *bp) { return (char *)bp + bp->model->params_offset; }

const void *di_body_params_cdata(const struct di_body_params *bp) { return (const char *)bp + bp->model->params_offset; }

int di_body_params_set(struct di_body_params *bp, const char *name, const char *value, struct di_error *err)
{
  return di_param_set(bp->model->params, di_body_params_data(bp), name, value, err);
}

void di_body_params_resolve(struct di_body_params *bp, double temperature)
{
  if (bp->model->params_resolve) bp->model->params_resolve(di_body_params_data(bp), temperature);
}

void di_body_params_json(FILE *fp, const struct di_body_params *bp)
{
  di_params_json(fp, bp->model->params, di_body_params_cdata(bp));
}

void di_body_params_text(FILE *fp, const struct di_body_params *bp)
{
  di_params_text(fp, bp->model->params, di_body_params_cdata(bp));
}

uint64_t di_body_params_hash(const struct di_body_params *bp, uint64_t h)
{
  for (const char *s = bp->model->name; *s; s++) {
    h ^= (unsigned char)*s;
    h *= 1099511628211ull;
  }
  return di_params_hash(bp->model->params, di_body_params_cdata(bp), h);
}

int di_body_create(const struct di_body_params *par, struct di_body **out, struct di_error *err)
{
  *out = NULL;
  if (!par->model || !par->model->create) return DI_FAIL(err, DI_EINVAL, "model: none given");
  return par->model->create(di_body_params_cdata(par), out, err);
}

int di_body_size(const struct di_body *b) { return b->model->size(b); }

double di_model_dt_default(const struct di_model *m, const struct di_scheme *sc)
{
  return m && m->dt_default ? m->dt_default(sc) : sc->dt_default;
}

int di_model_scheme_check(const struct di_model *m, const struct di_scheme *sc, struct di_error *err)
{
  return m && m->scheme_check ? m->scheme_check(sc, err) : DI_OK;
}

const struct di_scheme *di_model_default_scheme(const struct di_model *m) { return di_scheme_find(m->default_scheme); }

void di_body_params_estimate(const struct di_body_params *par, struct di_body_estimate *e)
{
  memset(e, 0, sizeof *e);
  e->radius = e->c = 1.0;
  if (par->model->estimate) par->model->estimate(di_body_params_cdata(par), e);
}
