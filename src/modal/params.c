/* Model B's parameters as a field table (diskimpact/param.h) and its
 * construction, size-estimate and parity hooks. */
#include "params.h"

#include <math.h>

#define MP(field) offsetof(struct di_modal_params, field)

static const char *const mode_presets[] = { "437", "1189", NULL };
static const char *const mode_preset_values[] = { "nmax=30 kmax=30", "nmax=50 kmax=50" };
static const char *const parity_names[] = { "cos", "all", "auto", NULL };   /* enum di_modal_parity_set order */

const struct di_param di_modal_param_table[] = {
  { .name = "modes", .type = DI_PARAM_PRESET, .metavar = "437|1189", .form = "437 or 1189 (or set nmax and kmax)",
    .doc = "preset: 437 = (nmax 30, kmax 30), 1189 = (50, 50)", .choices = mode_presets, .preset = mode_preset_values },
  { .name = "nmax", .type = DI_PARAM_INT, .offset = MP(nmax), .def = "30", .lo = 1, .hi = 400, .flags = DI_PARAM_SIZE, .metavar = "N",
    .doc = "highest angular order n", .json = "nmax" },
  { .name = "kmax", .type = DI_PARAM_DOUBLE, .offset = MP(kmax), .def = "30", .lo = 0.0, .hi = 400.0, .flags = DI_PARAM_SIZE, .metavar = "K",
    .form = "a positive cutoff on k_l R, at most 400", .doc = "cutoff on k_l R", .json = "kmax" },
  { .name = "sigma", .type = DI_PARAM_DOUBLE, .offset = MP(sigma), .def = "0.33333333333333331", .lo = -1.0,
    .hi = 0.999999, .metavar = "S", .form = "a Poisson's ratio strictly between -1 and 1",
    .doc = "Poisson's ratio in (-1, 1) (1/3)", .json = "sigma" },
  { .name = "a0", .type = DI_PARAM_DOUBLE, .offset = MP(a0), .def = "500", .lo = 0.0, .hi = 1e6, .unit = "1/R",
    .metavar = "A", .form = "a positive number (1/R)", .doc = "wall stiffness", .json = "a0" },
  { .name = "nquad", .type = DI_PARAM_INT, .offset = MP(nquad), .def = "0", .lo = 0, .hi = 1000000, .metavar = "Q",
    .doc = "rim quadrature points on the contact arc (0 = automatic)" },
  { .name = "parity", .type = DI_PARAM_CHOICE, .offset = MP(parity), .def = "auto", .metavar = "auto|cos|all",
    .form = "auto, cos or all", .choices = parity_names,
    .doc = "modes: cos = the paper's parity only, all = + sin partners and torsion; auto: all iff --temperature > 0" },
  { .name = "blas", .type = DI_PARAM_INT, .offset = MP(blas), .def = "0", .lo = 0, .hi = 1, .flags = DI_PARAM_HIDDEN,
    .doc = "node-harmonic products: 0 = plain loops, 1 = cblas_dgemv" },
  { .name = NULL },
};

/* Thermal samples excite both parities (docs/thermal.md); T = 0 needs only the cos parity. */
void di_modal_resolve_hook(void *params, double temperature)
{
  struct di_modal_params *M = params;
  if (M->parity == DI_MODAL_AUTO) M->parity = temperature > 0.0 ? DI_MODAL_ALL : DI_MODAL_COS;
}

int di_modal_create_hook(const void *params, struct di_body **out, struct di_error *err)
{
  struct di_modal_params P = *(const struct di_modal_params *)params;
  di_modal_resolve_hook(&P, 0.0);   /* unresolved auto: the T = 0 set */
  struct di_modal *M;
  int rc = di_modal_create(&P, &M, err);
  if (rc) return rc;
  *out = (struct di_body *)M;
  return DI_OK;
}

void di_modal_estimate_hook(const void *params, struct di_body_estimate *e)
{
  const struct di_modal_params *M = params;
  /* at most ~ 3 kmax/pi + 2 radial orders per n (both wave families), two parities */
  const double modes = (M->nmax + 1.0) * (3.0 * M->kmax / M_PI + 2.0) * (M->parity == DI_MODAL_ALL ? 2.0 : 1.0);
  const double nq = M->nquad > 0 ? M->nquad : 64.0 * (M->nmax + 2.0) + 8.0 * sqrt(M->a0 > 0 ? M->a0 : 1.0);
  e->coords = 2.0 * modes + 4.0;
  e->bytes = 200.0 * modes + 16.0 * nq * (M->nmax + 2.0);
  e->radius = 1.0;        /* internal units R = c = 1 */
  e->c = 1.0;
}
