/* Model registry and body factory. */
#include "diskimpact/body.h"

#include <math.h>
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
  if (par->model == &di_model_lattice) {
    /* triangular lattice, sites within R: N ~ (2 pi / sqrt 3) R^2 plus the rim */
    const double R = par->lattice.radius, N = 2.0 * M_PI / sqrt(3.0) * R * R + 2.0 * M_PI * R + 1.0;
    e->coords = 2.0 * N;
    e->bytes = 160.0 * N;   /* topology, rest sites, triangles, spring tables (lattice.c) */
    e->radius = R;          /* internal units: d0, c = d0 sqrt(kappa/m) = 1 */
    e->c = 1.0;
  } else {
    const struct di_modal_params *M = &par->modal;
    /* at most ~ 3 kmax/pi + 2 radial orders per n (both wave families), two parities */
    const double modes = (M->nmax + 1.0) * (3.0 * M->kmax / M_PI + 2.0) * (M->parity == DI_MODAL_ALL ? 2.0 : 1.0);
    const double nq = M->nquad > 0 ? M->nquad : 64.0 * (M->nmax + 2.0) + 8.0 * sqrt(M->a0 > 0 ? M->a0 : 1.0);
    e->coords = 2.0 * modes + 4.0;
    e->bytes = 200.0 * modes + 16.0 * nq * (M->nmax + 2.0);
    e->radius = 1.0;        /* internal units R = c = 1 */
    e->c = 1.0;
  }
}
