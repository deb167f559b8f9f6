/* e(v) tables in SI units for DEM codes (diskimpact/dem.h, docs/dem.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/units.h"
#include "diskimpact/sweep.h"
#include "diskimpact/dem.h"
#include "diskimpact/theory.h"

int di_material_units(const struct di_material *m, struct di_material_units *u, struct di_error *err)
{
  if (!(m->youngs > 0) || !isfinite(m->youngs))
    return DI_FAIL(err, DI_EINVAL, "youngs: %g is not accepted; expected Young's modulus E > 0 in Pa", m->youngs);
  if (!(m->density > 0) || !isfinite(m->density))
    return DI_FAIL(err, DI_EINVAL, "density: %g is not accepted; expected a density > 0 in kg/m^3", m->density);
  if (!(m->poisson > -1.0 && m->poisson <= 0.5))
    return DI_FAIL(err, DI_EINVAL, "poisson: %g is not accepted; expected Poisson's ratio in (-1, 0.5]", m->poisson);
  if (!(m->radius > 0) || !isfinite(m->radius))
    return DI_FAIL(err, DI_EINVAL, "radius: %g is not accepted; expected a radius > 0 in m", m->radius);
  if (!(m->thickness >= 0) || !isfinite(m->thickness))
    return DI_FAIL(err, DI_EINVAL, "thickness: %g is not accepted; expected a thickness > 0 in m (or none: forces per unit thickness)", m->thickness);
  /* plane stress: Y = E t, rho_2D = rho t, so c = sqrt(E/rho) and M c^2/R = pi rho t R c^2 */
  u->c = sqrt(m->youngs / m->density);
  u->time = m->radius / u->c;
  u->length = m->radius;
  const double t = m->thickness > 0 ? m->thickness : 1.0;
  u->force = M_PI * m->density * t * m->radius * u->c * u->c;
  return DI_OK;
}

void di_table_fit_rows(const struct di_table_row *rows, int nv, double c, struct di_table_fit *fit)
{
  memset(fit, 0, sizeof *fit);
  fit->A = fit->p = fit->A_c = fit->p_err = fit->rms_log = fit->max_rel = NAN;
  fit->v_min = fit->v_max = NAN;
  double *v = malloc(2 * (size_t)(nv > 0 ? nv : 1) * sizeof *v);
  if (!v) return;
  double *loss = v + nv;
  int n = 0;
  for (int i = 0; i < nv; i++)
    if (rows[i].status == DI_OK && rows[i].resolved && 1.0 - rows[i].e > 0) {
      v[n] = rows[i].v;
      loss[n] = 1.0 - rows[i].e;
      n++;
    }
  fit->n = n;
  double alpha, alpha_err, A;
  struct di_error e = { 0 };
  /* ln(1 - e) = ln A + p ln v; di_fit_power fits ln y = ln C - alpha ln x (gsl_fit_linear) */
  if (n >= 3 && di_fit_power(v, loss, (size_t)n, &alpha, &alpha_err, &A, &e) == DI_OK) {
    fit->ok = 1;
    fit->A = A;
    fit->p = -alpha;
    fit->p_err = alpha_err;
    fit->A_c = A * pow(c, fit->p);
    double ss = 0, mx = 0;
    fit->v_min = v[0];
    fit->v_max = v[0];
    for (int i = 0; i < n; i++) {
      double model = A * pow(v[i], fit->p);
      double r = log(loss[i]) - log(model);
      ss += r * r;
      double rel = fabs(model / loss[i] - 1.0);
      if (rel > mx) mx = rel;
      if (v[i] < fit->v_min) fit->v_min = v[i];
      if (v[i] > fit->v_max) fit->v_max = v[i];
    }
    fit->rms_log = sqrt(ss / n);
    fit->max_rel = mx;
  }
  free(v);
}

/* One speed's row from its orientations' tasks x[0..nor-1]: orientation means
 * in README units (iu: the body's, units.h), then SI (u). */
static void table_row(const struct di_table_spec *ts, const struct di_material_units *u, const struct di_units *iu,
                      const struct di_sweep_row *xs, int nor, int i, struct di_table_row *r)
{
  memset(r, 0, sizeof *r);
  r->v = ts->v[i];
  r->v_c = ts->v[i] / u->c;
  double se = 0, se2 = 0, st = 0, sf = 0, sh = 0, emax = 0;
  for (int k = 0; k < nor; k++) {
    const struct di_sweep_row *x = &xs[k];
    if (x->status) { if (!r->status) r->status = x->status; continue; }
    se += x->res.e;
    se2 += x->res.e * x->res.e;
    st += x->res.contact_time / iu->time;
    sf += x->res.peak_force / iu->force;
    sh += x->res.max_h / iu->length;
    if (x->res.energy_error > emax) emax = x->res.energy_error;
  }
  if (r->status) {
    r->e = r->e_std = r->contact_time = r->peak_force = r->max_compression = r->energy_error = NAN;
    return;
  }
  r->e = se / nor;
  r->e_std = nor > 1 ? sqrt(fmax(0.0, (se2 - se * se / nor) / (nor - 1))) : NAN;
  r->contact_time = st / nor * u->time;
  r->peak_force = sf / nor * u->force;
  r->max_compression = sh / nor * u->length;
  r->energy_error = emax;
  r->resolved = 1.0 - r->e > 10.0 * emax;
}

int di_table_run(const struct di_table_spec *ts, struct di_table_row *rows, struct di_table_fit *fit,
                 struct di_error *err)
{
  struct di_material_units u;
  int rc = di_material_units(&ts->mat, &u, err);
  if (rc) return rc;
  if (ts->nv < 1) return DI_FAIL(err, DI_EINVAL, "v: expected at least one speed in m/s");
  const int lattice = ts->body.model == &di_model_lattice;
  struct di_sweep_spec s;
  memset(&s, 0, sizeof s);
  s.body = ts->body;
  s.impact = ts->impact;
  if (lattice) {
    if (fabs(ts->mat.poisson - 1.0 / 3.0) > 1e-3)
      return DI_FAIL(err, DI_EINVAL, "poisson: %g is not accepted for model A (lattice), whose Poisson's ratio is 1/3; use --model modal for other materials",
                     ts->mat.poisson);
  } else {
    s.body.modal.sigma = ts->mat.poisson;
  }
  const int nor = lattice ? (ts->orientations > 0 ? ts->orientations : 1) : 1;
  double *v = malloc(sizeof(double) * (size_t)ts->nv), *theta = malloc(sizeof(double) * (size_t)nor);
  struct di_sweep_row *sr = NULL;
  struct di_body **bodies = NULL;
  if (!v || !theta) { rc = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  for (int i = 0; i < ts->nv; i++) {
    if (!(ts->v[i] > 0) || !isfinite(ts->v[i])) { rc = DI_FAIL(err, DI_EINVAL, "v: %g m/s is not accepted; expected speeds > 0", ts->v[i]); goto out; }
    if (!(ts->v[i] / u.c <= 10.0)) {
      rc = DI_FAIL(err, DI_EINVAL, "v: %g m/s is %g c (c = sqrt(E/rho) = %g m/s); expected at most 10 c", ts->v[i], ts->v[i] / u.c, u.c);
      goto out;
    }
  }
  for (int k = 0; k < nor; k++) theta[k] = lattice ? M_PI * (k + 1) / 72.0 : 0.0;
  if (lattice && nor == 1) theta[0] = ts->body.lattice.theta;
  s.v = v;
  s.nv = ts->nv;
  s.theta = theta;
  s.ntheta = nor;
  s.samples = 1;
  s.threads = ts->threads;
  if ((rc = di_sweep_bodies(&s, &bodies, err))) goto out;
  /* m/s -> c -> the model's internal units, the same two steps as `impact --v` */
  for (int i = 0; i < ts->nv; i++) v[i] = (ts->v[i] / u.c) * di_body_units(bodies[0]).speed;
  const int nt = di_sweep_ntasks(&s);
  sr = calloc((size_t)nt, sizeof *sr);
  if (!sr) { rc = DI_FAIL(err, DI_ENOMEM, "out of memory for %d tasks", nt); goto out; }
  if ((rc = di_sweep_run(&s, bodies, sr, NULL, NULL, NULL, err))) goto out;
  const struct di_units iu = di_body_units(bodies[0]);
  for (int i = 0; i < ts->nv; i++) table_row(ts, &u, &iu, sr + (size_t)i * nor, nor, i, &rows[i]);
  di_table_fit_rows(rows, ts->nv, u.c, fit);
  rc = DI_OK;
out:
  free(sr);
  if (bodies) di_sweep_bodies_free(&s, bodies);
  free(v);
  free(theta);
  return rc;
}
