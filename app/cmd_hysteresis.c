/* diskimpact hysteresis: F_tot(t) and the deformation during one impact (Fig. 3),
 * with the 2D Hertz curve, the quasi-static curve, loop areas and the turning point.
 * Library: diskimpact/hysteresis.h (which h is which is documented there). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "commands.h"
#include "diskimpact/hysteresis.h"
#include "diskimpact/io.h"

static const struct cli_opt hyst_opts[] = {
  { "v", "V", "impact speed in units of c (required; 0 < V < 1)" },
  { "theta", "DEG", "model A orientation in degrees (default 0)" },
  CLI_MODEL_OPTS,
  CLI_RUN_OPTS,
  { "constant", "gz|printed-c1|impact", "contact law for the turning point: gz = as printed, C = 1 + sigma (default); printed-c1 = C = 1; impact = derived (docs/theory.md 1.1)" },
  { "every", "K", "write every K-th step to the CSV (default 1; areas always use every step)" },
  { "qs-points", "N", "points of the quasi-static curve (default 400)" },
  { "out", "F.csv", "trace t, F, h_own, approach, ymin, vy, Hertz force; F.qs.csv: quasi-static curve" },
  { NULL, NULL, NULL },
};

/* Hertz force at h, or NaN beyond the monotone branch (h > h_max). */
static double hertz_at(const struct di_hertz *hz, double h)
{
  double F;
  struct di_error e;
  if (h <= 0.0) return 0.0;
  return di_hertz_force(hz, h, &F, &e) == DI_OK ? F : NAN;
}

static void summary(FILE *fp, const char *pre, const struct di_hysteresis *hy, const struct di_hertz *hz, double A)
{
  di_tprintf(fp, "%sv_in %.17g c, e %.17g, loss (1-e^2) M v^2/2 = %.17g M c^2\n", pre, hy->v, hy->e, hy->loss);
  di_tprintf(fp, "%sloop area over the approach d = R - y0 (incl. wall give): %.17g M c^2 (area/loss - 1 = %.3g)\n", pre,
          hy->area_approach, hy->area_approach / hy->loss - 1.0);
  di_tprintf(fp, "%sloop area over the own compression h_own: %.17g M c^2 (= approach area + wall-give term %.17g)\n", pre,
          hy->area_own, hy->area_give);
  di_tprintf(fp, "%speak force %.17g M c^2/R; max own compression %.17g R at t = %.17g R/c\n", pre, hy->peak_force,
          hy->h_max, hy->t_turn);
  di_tprintf(fp, "%sturning point (h_own' = 0): F = %.17g, Hertz F(h_own) = %.17g (%s), deviation F/F_H - 1 = %.6g\n", pre,
          hy->force_turn, hy->hertz_turn, di_hertz_name(hz), hy->turn_dev);
  di_tprintf(fp, "%sCOM turning point (vy = 0): F = %.17g, h_own = %.17g, Hertz F = %.17g, deviation %.6g\n", pre,
          hy->force_vturn, hy->h_vturn, hy->hertz_vturn, hy->force_vturn / hy->hertz_vturn - 1.0);
  di_tprintf(fp, "%squasi-static eq. (2d-quasi) with A = %.17g R/c reproduces e (its dissipative force is 0 at h' = 0)\n", pre, A);
}

int cmd_hysteresis(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "hysteresis", hyst_opts, "--v V [--model modal] [options]", argc, argv, 2);
  if (rc) return rc < 0 ? 0 : rc;
  if (!cli_has(&c, "v")) cli_bad(&c, "--v is required: --v V with V the impact speed in units of c (e.g. --v 0.01)");
  double v = cli_num(&c, "v", 0.01, 0.0, 0, 0.999, "a speed in units of c with 0 < V < 1, e.g. 0.01");
  struct di_body_params bp;
  cli_body_params(&c, &bp);
  struct di_impact_opts o;
  cli_impact_opts(&c, &bp, &o);
  struct di_hertz hz;
  di_hertz_default(&hz);
  const char *cs = cli_str(&c, "constant", "gz");
  if (strcmp(cs, "printed-c1") == 0) hz.constant = DI_HERTZ_PRINTED_C1;
  else if (strcmp(cs, "impact") == 0) hz.constant = DI_HERTZ_IMPACT;
  else if (strcmp(cs, "gz") != 0) cli_bad(&c, "--constant: '%s' is not accepted; expected gz, printed-c1 or impact", cs);
  /* a model with a Poisson's ratio parameter sets the Hertz constant's; else the default 1/3 (model A's) */
  const struct di_param *sg = di_param_find(bp.model->params, "sigma");
  if (sg && sg->type == DI_PARAM_DOUBLE) memcpy(&hz.sigma, (const char *)di_body_params_cdata(&bp) + sg->offset, sizeof hz.sigma);
  long every = cli_int(&c, "every", 1, 1, 100000000);
  long nqs = cli_int(&c, "qs-points", 400, 2, 10000000);
  const char *out = cli_str(&c, "out", NULL);
  if (cli_has(&c, "every") && !out) cli_bad(&c, "--every applies only with --out F.csv (the stride of the written trace)");
  double max_mem = cli_max_memory(&c);
  struct di_error err = { 0 };
  char *qpath = NULL;
  if (!c.rc && out) {   /* both files checked before any computation */
    size_t len = strlen(out) + 16;
    qpath = malloc(len);
    if (!qpath) return cli_report("hysteresis", &(struct di_error){ .code = DI_ENOMEM, .msg = "out of memory" });
    const char *dot = strrchr(out, '.');
    int stem = (dot && strcmp(dot, ".csv") == 0) ? (int)(dot - out) : (int)strlen(out);
    snprintf(qpath, len, "%.*s.qs.csv", stem, out);
    struct di_outplan plan = { 0 };
    di_outplan_add(&plan, "--out", out, 0);
    di_outplan_add(&plan, "--out (quasi-static curve)", qpath, 0);
    if (di_outplan_check(&plan, &err)) cli_bad(&c, "%s", err.msg);
  }
  if (c.rc) {
    free(qpath);
    return cli_fail(&c);
  }

  struct di_body *b = NULL;
  struct di_hysteresis hy = { 0 };
  struct di_outfile fo = { 0 }, fq = { 0 };
  double *qh = NULL, *qF = NULL, A = 0.0;
  const double point_bytes = 2.0 * sizeof(struct di_hyst_point);   /* the trace of every step, x2 growth */
  if ((rc = cli_budget(&bp, 1, NULL, &o, v, 1, 0.0, point_bytes, max_mem, &err))) goto fail;
  if ((rc = di_body_create(&bp, &b, &err))) goto fail;
  if ((rc = cli_budget(&bp, 1, &b, &o, v, 1, 0.0, point_bytes, max_mem, &err))) goto fail;
  o.v = v * b->c;
  if ((rc = di_hysteresis_run(b, &o, &hz, &hy, &err))) goto fail;
  qh = malloc(sizeof(double) * (size_t)nqs);
  qF = malloc(sizeof(double) * (size_t)nqs);
  if (!qh || !qF) { rc = DI_FAIL(&err, DI_ENOMEM, "out of memory"); goto fail; }
  if ((rc = di_qs2d_curve(hy.v, hy.e < 1.0 ? hy.e : 1.0, (int)nqs, &A, qh, qF, &err))) goto fail;

  di_tprintf(stdout, "model %s (%s %d), %s dt %g\n", b->model->name, b->model->size_name,
         di_body_size(b), o.scheme->name, o.dt);
  summary(stdout, "", &hy, &hz, A);
  if (out) {
    if ((rc = di_outfile_open(&fo, out, &err))) goto fail;
    FILE *fp = fo.fp;
    di_table_begin(fp, "t,force,h_own,approach,ymin,vy,hertz_own", argc, argv);
    di_tprintf(fp, "# model %s, %s %d, integrator %s, dt %.17g (internal), v %.17g c, a0 %.17g (internal 1/length), contact threshold %.17g\n",
            b->model->name, b->model->size_name, di_body_size(b), o.scheme->name, o.dt, v,
            b->a0, o.contact_frac);
    di_tprintf(fp, "# units: t in R/c, force in M c^2/R, h_own/approach/ymin in R, vy in c; h_own = own compression "
                "(COM to lowest rim point, without the wall's give); approach = R - y0 shifted to 0 at the first step "
                "with F > %g x peak (includes the wall's give); hertz_own = eq. (hertz) F(h_own), constant %s, NaN beyond h_max\n",
            o.contact_frac, di_hertz_name(&hz));
    summary(fp, "# result: ", &hy, &hz, A);
    for (size_t k = 0; k < hy.n; k += (size_t)every) {
      const struct di_hyst_point *p = &hy.p[k];
      di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p->t, p->force, p->h_own, p->approach, p->ymin, p->vy,
              hertz_at(&hz, p->h_own));
    }
    if ((rc = di_outfile_open(&fq, qpath, &err))) goto fail;
    di_table_begin(fq.fp, "h,force,hertz", argc, argv);
    di_tprintf(fq.fp, "# quasi-static eq. (2d-quasi): h'' = -(h + A h')/ln(4/h), h(0) = 0, h'(0) = %.17g c, A = %.17g R/c "
                   "(fitted so that e = %.17g); F = (h + A h')/ln(4/h) in M c^2/R, h in R; hertz = eq. (hertz) F(h)\n",
            hy.v, A, hy.e);
    for (long i = 0; i < nqs; i++) di_tprintf(fq.fp, "%.17g,%.17g,%.17g\n", qh[i], qF[i], hertz_at(&hz, qh[i]));
    struct di_outfile *all[2] = { &fo, &fq };   /* both appear together */
    if ((rc = di_outfile_commit_all(all, 2, &err))) goto fail;
  }
  free(qh);
  free(qF);
  free(qpath);
  di_hysteresis_free(&hy);
  di_body_free(b);
  return 0;
fail:
  di_outfile_abort(&fo);
  di_outfile_abort(&fq);
  free(qh);
  free(qF);
  free(qpath);
  di_hysteresis_free(&hy);
  if (b) di_body_free(b);
  return cli_report("hysteresis", &err);
}
