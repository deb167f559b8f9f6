/* The model parameter tables (diskimpact/param.h): defaults equal the values
 * the CLI and library used before they were tables (README "Models and
 * integrators"), set-from-text accepts the documented forms and refuses the
 * rest with a message naming the parameter (never an option), presets and the
 * parity rule, JSON keys of impact --json, the fingerprint hash, lookups. */
#include <stdio.h>
#include <string.h>

#include "diskimpact/diskimpact.h"
#include "diskimpact/lattice3d.h"
#include "diskimpact/sphere.h"
#include "test_util.h"

static void json_of(const struct di_body_params *bp, char *buf, size_t n)
{
  FILE *fp = fmemopen(buf, n, "w");
  di_body_params_json(fp, bp);
  fclose(fp);
}

int main(void)
{
  struct di_error err = { 0 };
  struct di_body_params bp;
  di_body_params_default(&bp, di_model_find("lattice"));
  const struct di_lattice_params *L = &bp.lattice;
  test_true(L->radius == 20.0 && L->theta == 0.0 && L->a0 == 100.0 && L->wall == DI_WALL_ALL && L->kappa_disorder == 0.0 &&
            L->disorder_seed == 1 && L->springs == DI_SPRINGS_NONLINEAR, "model A defaults: R 20, theta 0, a0 100, wall all, seed 1");
  const struct di_modal_params *M = &bp.modal;
  test_true(M->nmax == 30 && M->kmax == 30.0 && M->sigma == 1.0 / 3.0 && M->a0 == 500.0 && M->nquad == 0 && M->blas == 0,
            "model B defaults: nmax = kmax = 30, sigma exactly 1/3, a0 500, nquad 0 (filled for every registered model)");
  char buf[512];
  json_of(&bp, buf, sizeof buf);
  test_true(strcmp(buf, "\"radius_d0\": 20, \"theta_deg\": 0, \"wall\": \"all\", \"a0\": 100, ") == 0, buf);

  test_true(di_body_params_set(&bp, "theta", "30", &err) == DI_OK && fabs(L->theta - M_PI / 6) < 1e-15,
            "theta is given in degrees and stored in radians");
  test_true(di_body_params_set(&bp, "wall", "rim", &err) == DI_OK && L->wall == DI_WALL_RIM, "wall rim");
  int rc = di_body_params_set(&bp, "radius", "1.9", &err);
  test_true(rc == DI_EINVAL && strncmp(err.msg, "radius: '1.9' is not accepted; expected ", 40) == 0 && !strstr(err.msg, "--"), err.msg);
  rc = di_body_params_set(&bp, "springs", "cubic", &err);
  test_true(rc == DI_EINVAL && strstr(err.msg, "nonlinear or linear") != NULL, err.msg);
  test_true(di_body_params_set(&bp, "nmax", "5", &err) == DI_EINVAL, "a model B parameter is not model A's");

  uint64_t h0 = di_body_params_hash(&bp, 1);
  di_body_params_set(&bp, "springs", "linear", &err);
  test_true(di_body_params_hash(&bp, 1) != h0, "the fingerprint hash sees --springs");

  di_body_params_default(&bp, di_model_find("modal"));
  test_true(M->parity == DI_MODAL_AUTO, "model B parity defaults to auto");
  di_body_params_resolve(&bp, 0.0);
  test_true(M->parity == DI_MODAL_COS, "parity auto at T = 0: cos");
  di_body_params_set(&bp, "parity", "auto", &err);
  di_body_params_resolve(&bp, 1e-6);
  test_true(M->parity == DI_MODAL_ALL, "parity auto at T > 0: all");
  test_true(di_body_params_set(&bp, "modes", "1189", &err) == DI_OK && M->nmax == 50 && M->kmax == 50.0, "preset 1189 = (50, 50)");
  test_true(di_body_params_set(&bp, "modes", "500", &err) == DI_EINVAL && strncmp(err.msg, "modes:", 6) == 0, err.msg);
  di_body_params_default(&bp, di_model_find("modal"));
  json_of(&bp, buf, sizeof buf);
  test_true(strcmp(buf, "\"nmax\": 30, \"kmax\": 30, \"sigma\": 0.3333333333333333, \"a0\": 500, ") == 0, buf);

  struct di_sweep_spec ss;
  test_true(di_sweep_spec_default(&ss, di_model_find("lattice"), NULL, &err) == DI_OK && strcmp(ss.impact.scheme->name, "rk4") == 0 &&
            ss.impact.dt == 1.6e-3 && ss.samples == 1, "sweep defaults, model A: rk4, dt 1.6e-3");
  test_true(di_sweep_spec_default(&ss, di_model_find("modal"), NULL, &err) == DI_OK && strcmp(ss.impact.scheme->name, "sym4") == 0 &&
            ss.impact.dt == 5e-3, "sweep defaults, model B: sym4, dt 5e-3");
  test_true(di_sweep_spec_default(&ss, di_model_find("modal"), "rkn4", &err) == DI_EINVAL, "rkn4 refused for model B");

  test_true(di_model_lookup(NULL, NULL, &err) == di_model_find("lattice"), "lookup: default model of body disk");
  test_true(di_model_lookup("modal", "disk", &err) == di_model_find("modal"), "lookup: modal is a disk model");
  /* one name per body shape (issue 15): lattice and modal are a disk alone, a sphere with body "sphere" */
  test_true(di_model_lookup("lattice", NULL, &err) == &di_model_lattice, "lookup: --model lattice alone is the disk");
  test_true(di_model_lookup("lattice", "sphere", &err) == &di_model_lattice3d, "lookup: lattice + sphere = the lattice sphere");
  test_true(di_model_lookup("modal", "sphere", &err) == &di_model_modal_sphere, "lookup: modal + sphere = the modal sphere");
  test_true(di_model_lookup(NULL, "sphere", &err) == &di_model_lattice3d, "lookup: default model of body sphere");
  test_true(di_model_lookup(NULL, "cube", &err) == NULL && strncmp(err.msg, "body:", 5) == 0, err.msg);
  test_true(strcmp(di_model_names(NULL), "lattice|modal") == 0 && strcmp(di_body_names(), "disk|sphere") == 0,
            "names listed once: lattice|modal, disk|sphere");
  test_true(di_model_lookup("sphere", NULL, &err) == NULL && strncmp(err.msg, "model:", 6) == 0, err.msg);
  test_true(strcmp(di_scheme_names(), "verlet|sym4|rkn4|bm4|rk4") == 0, "scheme names from the table, in table order");
  return test_summary();
}
