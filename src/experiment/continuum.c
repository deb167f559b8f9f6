/* Continuum limits of model A (radius, both spring laws) and model B (N, a0): continuum.h. */
#include "diskimpact/continuum.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/table.h"
#include "diskimpact/body.h"
#include "diskimpact/impact.h"
#include "diskimpact/integrate.h"
#include "diskimpact/tasks.h"
#include "diskimpact/units.h"

int di_cont_default_thetas(double R, double *th)
{
  static const double all[6] = { 2.5, 7.5, 12.5, 17.5, 22.5, 27.5 };
  static const double three[3] = { 2.5, 12.5, 22.5 }, two[2] = { 2.5, 17.5 };
  if (R <= 20.0 + 1e-9) { memcpy(th, all, sizeof all); return 6; }
  if (R <= 40.0 + 1e-9) { memcpy(th, three, sizeof three); return 3; }
  if (R <= 60.0 + 1e-9) { memcpy(th, two, sizeof two); return 2; }
  th[0] = 2.5;
  return 1;
}

static int cmp_cost(const void *a, const void *b)
{
  const struct di_cont_task *x = *(const struct di_cont_task *const *)a, *y = *(const struct di_cont_task *const *)b;
  return (x->R < y->R) - (x->R > y->R);
}

struct run_ctx {
  int n, done;
  void (*progress)(void *ctx, int done, int total);
  void *ctx;
};

static void on_done(void *vp, int k, const struct di_sweep_row *row)
{
  struct run_ctx *r = vp;
  r->done++;
  if (r->progress) r->progress(r->ctx, r->done, r->n);
}

/* A finished task into its table row (contact time in R/c). */
static void store(struct di_cont_task *x, const struct di_sweep_row *row, int npoints, const struct di_units *u, const struct di_scheme *sc)
{
  x->status = row->status;
  if (!npoints) return;   /* the body was not built */
  snprintf(x->integ, sizeof x->integ, "%s", sc->name);
  x->npoints = npoints;
  if (x->status) return;
  x->e = row->res.e;
  x->contact_time = row->res.contact_time / u->time;
  x->energy_error = row->res.energy_error;
  x->flips = row->res.defects;
  x->flips_max = row->res.defects_max;
  x->seconds = row->res.elapsed_s;
}

int di_cont_run(struct di_cont_task *t, int n, const char *scheme, double dt, double a0R, int threads,
             void (*progress)(void *ctx, int done, int total), void *ctx, struct di_error *err)
{
  const struct di_scheme *sc = di_scheme_find(scheme);
  if (!sc) return DI_FAIL(err, DI_EINVAL, "unknown integrator %s", scheme);
  const size_t m = (size_t)(n > 0 ? n : 1);
  struct di_cont_task **ord = malloc(sizeof *ord * m);
  int *order = malloc(sizeof(int) * m), *sizes = calloc(m, sizeof(int));
  struct di_units *units = calloc(m, sizeof *units);
  struct di_body_params *bp = calloc(m, sizeof *bp);
  struct di_impact_opts *o = calloc(m, sizeof *o);
  double *v = malloc(sizeof(double) * m);
  struct di_sweep_row *rows = calloc(m, sizeof *rows);
  int rc = DI_OK;
  if (!ord || !order || !sizes || !units || !bp || !o || !v || !rows) { rc = DI_FAIL(err, DI_ENOMEM, "out of memory"); goto out; }
  for (int k = 0; k < n; k++) {
    ord[k] = &t[k];
    bp[k].model = di_model_find("lattice");
    bp[k].lattice = (struct di_lattice_params){ .radius = t[k].R, .theta = t[k].theta_deg * M_PI / 180.0, .a0 = a0R / t[k].R,
                                                .wall = DI_WALL_ALL, .springs = t[k].springs };
    di_impact_opts_default(&o[k]);
    o[k].scheme = sc;
    o[k].dt = dt;
    v[k] = t[k].v;
  }
  qsort(ord, (size_t)n, sizeof *ord, cmp_cost);   /* largest first: the dynamic schedule balances */
  for (int k = 0; k < n; k++) order[k] = (int)(ord[k] - t);
  struct run_ctx rctx = { .n = n, .progress = progress, .ctx = ctx };
  struct di_task_list tl = { .n = n, .body = bp, .impact = o, .v = v, .order = order, .threads = threads };
  if ((rc = di_task_list_run(&tl, rows, sizes, units, on_done, &rctx, err))) goto out;
  for (int k = 0; k < n; k++) store(&t[k], &rows[k], sizes[k], &units[k], sc);
  for (int j = 0; j < n && !rc; j++) {   /* the first failure in the order run */
    const struct di_cont_task *x = &t[order[j]];
    if (x->status) rc = DI_FAIL(err, x->status, "R = %g, theta = %g, v = %g: %s", x->R, x->theta_deg, x->v, rows[order[j]].msg);
  }
out:
  free(ord); free(order); free(sizes); free(units); free(bp); free(o); free(v); free(rows);
  return rc;
}

int di_cont_fit(const struct di_cont_task *t, int n, int springs, double v, struct di_cont_fit *f, struct di_error *err)
{
  memset(f, 0, sizeof *f);
  f->springs = springs;
  f->v = v;
  for (int k = 0; k < n; k++) {
    if (t[k].springs != springs || fabs(t[k].v - v) > 1e-12 || t[k].status) continue;
    int i = 0;
    while (i < f->nR && fabs(f->R[i] - t[k].R) > 1e-9) i++;
    if (i == f->nR) {
      if (f->nR == DI_CONT_MAXR) return DI_FAIL(err, DI_EINVAL, "more than %d radii", DI_CONT_MAXR);
      f->R[f->nR++] = t[k].R;
    }
    f->n[i]++;
    f->mean[i] += t[k].e;
    f->sd[i] += t[k].e * t[k].e;
    f->flips[i] += t[k].flips > 0;
  }
  if (f->nR < 2) return DI_FAIL(err, DI_EINVAL, "springs %s, v = %g: %d radius(es), need at least 2",
                                springs ? "linear" : "nonlinear", v, f->nR);
  /* sort by R */
  for (int i = 0; i < f->nR; i++)
    for (int j = i + 1; j < f->nR; j++)
      if (f->R[j] < f->R[i]) {
        double a;
        int m;
        a = f->R[i]; f->R[i] = f->R[j]; f->R[j] = a;
        a = f->mean[i]; f->mean[i] = f->mean[j]; f->mean[j] = a;
        a = f->sd[i]; f->sd[i] = f->sd[j]; f->sd[j] = a;
        m = f->n[i]; f->n[i] = f->n[j]; f->n[j] = m;
        m = f->flips[i]; f->flips[i] = f->flips[j]; f->flips[j] = m;
      }
  int ref = -1;
  for (int i = 0; i < f->nR; i++) {
    double s1 = f->mean[i], s2 = f->sd[i];
    int m = f->n[i];
    f->mean[i] = s1 / m;
    f->sd[i] = m > 1 ? sqrt(fmax(0.0, (s2 - s1 * s1 / m) / (m - 1))) : NAN;
    f->sem[i] = m > 1 ? f->sd[i] / sqrt((double)m) : NAN;
    if (m > 1 && f->sd[i] > 0) ref = i;   /* largest radius with a scatter estimate */
  }
  /* one orientation: the orientation scatter of the nearest smaller radius, scaled by R'/R
   * (discreteness effects fall like d0/R); no scatter anywhere: unweighted fit */
  int weighted = ref >= 0;
  for (int i = 0; i < f->nR; i++)
    if (!(f->sem[i] > 0)) {
      if (ref < 0) break;
      f->sem[i] = f->sd[ref] * f->R[ref] / f->R[i] / sqrt((double)f->n[i]);
      f->sem_scaled[i] = 1;
    }
  double x[DI_CONT_MAXR], w[DI_CONT_MAXR];
  for (int i = 0; i < f->nR; i++) {
    x[i] = 1.0 / f->R[i];
    w[i] = weighted ? 1.0 / (f->sem[i] * f->sem[i]) : 1.0;
  }
  int rc = di_linfit(x, f->mean, weighted ? w : NULL, (size_t)f->nR, &f->lin, err);
  if (rc) return rc;
  f->e_inf = f->lin.c0;
  /* exponent check */
  double best = INFINITY;
  f->p_best = NAN;
  f->e_pbest = NAN;
  if (f->nR >= 3)
    for (double p = 0.25; p <= 3.0 + 1e-9; p += 0.01) {
      struct di_linfit g;
      struct di_error e3;
      for (int i = 0; i < f->nR; i++) x[i] = pow(f->R[i], -p);
      if (di_linfit(x, f->mean, weighted ? w : NULL, (size_t)f->nR, &g, &e3)) continue;
      if (g.chisq < best) {
        best = g.chisq;
        f->p_best = p;
        f->e_pbest = g.c0;
      }
    }
  double se = isfinite(f->lin.c0_err) ? f->lin.c0_err : 0.0, sp = isfinite(f->e_pbest) ? f->e_pbest - f->e_inf : 0.0;
  f->e_err = f->nR >= 3 ? sqrt(se * se + sp * sp) : NAN;
  return DI_OK;
}

void di_cont_write_tasks_header(FILE *fp, int argc, char **argv)
{
  di_table_begin(fp, "R,theta_deg,v,springs,integrator,e,contact_time,flips,flips_max,energy_error,n_points,seconds", argc, argv);
}

void di_cont_write_task(FILE *fp, const struct di_cont_task *t)
{
  di_tprintf(fp, "%.17g,%.17g,%.17g,%s,%s,%.17g,%.17g,%d,%d,%.17g,%d,%.3f\n", t->R, t->theta_deg, t->v,
          t->springs ? "linear" : "nonlinear", t->integ[0] ? t->integ : "sym4", t->e, t->contact_time, t->flips, t->flips_max, t->energy_error, t->npoints,
          t->seconds);
}

int di_cont_read_tasks(const char *path, struct di_cont_task **out, int *nout, struct di_error *err)
{
  *out = NULL;
  *nout = 0;
  FILE *fp = fopen(path, "r");
  if (!fp) return DI_FAIL(err, DI_EIO, "--tasks: cannot open %s", path);
  int cap = 64, n = 0, line = 0;
  struct di_cont_task *t = malloc(sizeof *t * (size_t)cap);
  char buf[1024];
  while (t && fgets(buf, sizeof buf, fp)) {
    line++;
    if (buf[0] == '#' || buf[0] == 'R' || buf[0] == '\n') continue;
    struct di_cont_task x;
    memset(&x, 0, sizeof x);
    char spr[32], integ[32];
    if (sscanf(buf, "%lf,%lf,%lf,%31[^,],%31[^,],%lf,%lf,%d,%d,%lf,%d,%lf", &x.R, &x.theta_deg, &x.v, spr, integ, &x.e,
               &x.contact_time, &x.flips, &x.flips_max, &x.energy_error, &x.npoints, &x.seconds) != 12) {
      fclose(fp);
      free(t);
      return DI_FAIL(err, DI_EINVAL, "--tasks: %s line %d: expected R,theta_deg,v,springs,integrator,e,contact_time,"
                     "flips,flips_max,energy_error,n_points,seconds", path, line);
    }
    if (strcmp(integ, "sym4") != 0) continue;   /* integrator checks are not part of the fit */
    snprintf(x.integ, sizeof x.integ, "%s", integ);
    if (strcmp(spr, "linear") == 0) x.springs = 1;
    else if (strcmp(spr, "nonlinear") == 0) x.springs = 0;
    else {
      fclose(fp);
      free(t);
      return DI_FAIL(err, DI_EINVAL, "--tasks: %s line %d: springs '%s' is not linear or nonlinear", path, line, spr);
    }
    x.status = isfinite(x.e) ? 0 : DI_ENUMERIC;
    if (n == cap) {
      struct di_cont_task *nt = realloc(t, sizeof *t * (size_t)(cap *= 2));
      if (!nt) { free(t); t = NULL; break; }
      t = nt;
    }
    t[n++] = x;
  }
  fclose(fp);
  if (!t) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  *out = t;
  *nout = n;
  return DI_OK;
}

int di_cont_modal(double v, const double *a0, int na, const int *K, int nk, double sigma, double dt0, int K_ref,
               double a0_ref, int threads, struct di_cont_modal *out, struct di_error *err)
{
  memset(out, 0, sizeof *out);
  out->v = v;
  out->e_ref = NAN;
  out->e_N = out->e_N_err = NAN;
  if (na > DI_EXTRAP_MAX || nk > DI_EXTRAP_MAX) return DI_FAIL(err, DI_EINVAL, "grid too large");
  const int nc = na * nk;
  double *e = calloc((size_t)nc, sizeof *e);
  int *nm = calloc((size_t)nc, sizeof *nm);
  struct di_extrap_fit *f = calloc(1, sizeof *f);
  struct di_extrap_grid g = { .v = v, .sigma = sigma, .dt0 = dt0, .a0 = a0, .na = na, .K = K, .nk = nk, .threads = threads };
  int rc = !e || !nm || !f ? DI_FAIL(err, DI_ENOMEM, "out of memory") : di_extrap_grid_run(&g, e, NULL, nm, err);
  if (rc && rc != DI_ENOMEM) {
    char why[sizeof err->msg];
    snprintf(why, sizeof why, "%s", err->msg);
    rc = DI_FAIL(err, rc, "model B, %s", why);
  }
  if (!rc) rc = di_extrap_grid_fit(&g, e, nm, f, err);
  for (int k = 0; !rc && k < nc; k++)
    if (K[k / na] == K_ref && fabs(a0[k % na] - a0_ref) < 1e-9) { out->e_ref = e[k]; out->n_ref = nm[k]; }
  for (int i = 0; !rc && i < na; i++)
    if (fabs(a0[i] - a0_ref) < 1e-9) {   /* N -> inf at a0 = a0_ref */
      out->e_N = f->per_a0[i].c0;
      out->e_N_err = f->per_a0[i].c0_err;
    }
  if (!rc) {
    out->e_inf = f->limit.c0;
    out->e_err = f->limit.c0_err;
  }
  free(e);
  free(nm);
  free(f);
  return rc;
}
