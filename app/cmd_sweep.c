/* diskimpact sweep: e(v) over orientations and samples, in parallel, to CSV. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_statistics_double.h>

#include "cli.h"
#include "commands.h"
#include "diskimpact/io.h"
#include "diskimpact/sweep.h"

static const struct cli_opt sweep_opts[] = {
  { "v", "LIST", "impact speeds in c: 0.1 | 0.01,0.02 | 0.01:0.3:20 | 0.005:0.3:12:log (required)" },
  { "orientations", "K", "model A: theta = pi n/72 (2.5 n degrees), n = 1..K (default 12; 1 for model B)" },
  { "theta", "DEG", "model A: one fixed orientation in degrees instead of --orientations" },
  { "samples", "N", "samples per (v, theta) (default 1; thermal runs need > 1)" },
  CLI_MODEL_OPTS,
  CLI_RUN_OPTS,
  { "out", "F.csv", "per-task table (F.csv) and per-velocity summary (F.summary.csv)" },
  { "threads", "K", "OpenMP threads (default: all cores)" },
  { "quiet", NULL, "no progress on stderr" },
  { NULL, NULL, NULL },
};

struct progress {
  int total, done;
  double t0;
  int show;
};

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void on_task(void *ctx, int k, const struct di_sweep_row *row)
{
  struct progress *p = ctx;
  p->done++;
  if (!p->show) return;
  double el = now_s() - p->t0, rate = p->done / (el > 0 ? el : 1e-9);
  fprintf(stderr, "\rsweep: %d/%d tasks, %.2f tasks/s, ETA %.0f s   ", p->done, p->total, rate,
          (p->total - p->done) / rate);
  if (p->done == p->total) fputc('\n', stderr);
}

static void write_header(FILE *fp, struct cli *c, const struct di_sweep_spec *s, const struct di_body *b)
{
  di_write_provenance(fp, c->argc, c->argv);
  const struct di_impact_opts *o = &s->impact;
  fprintf(fp, "# model %s, %s %d", b->model->name, b->model == &di_model_lattice ? "points" : "modes", di_body_size(b));
  if (b->model == &di_model_lattice)
    fprintf(fp, ", radius %.17g d0, a0 %.17g /d0, wall %s, kappa-disorder %.17g",
            s->body.lattice.radius, s->body.lattice.a0, s->body.lattice.wall == DI_WALL_RIM ? "rim" : "all",
            s->body.lattice.kappa_disorder);
  else
    fprintf(fp, ", nmax %d, kmax %.17g, sigma %.17g, a0 %.17g /R", s->body.modal.nmax, s->body.modal.kmax,
            s->body.modal.sigma, s->body.modal.a0);
  fprintf(fp, "\n# integrator %s, dt %.17g, temperature %.17g (%s), seed %llu, samples %d, orientations %d\n",
          o->scheme->name, o->dt, o->temperature, o->keep_drift ? "drift kept" : "drift removed",
          (unsigned long long)o->seed, s->samples, s->ntheta);
  fprintf(fp, "# protocol: start gap where wall energy = %g x KE; end when moving away and wall energy <= %g x KE; "
              "contact = wall force > %g x peak; failure if |dE/E| > %g\n",
          o->gap_eps, o->end_eps, o->contact_frac, o->energy_tol);
  fprintf(fp, "# units: v in c, contact_time in R/c, peak_force in M c^2/R, max_compression in R, theta in degrees\n");
}

int cmd_sweep(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "sweep", sweep_opts, "--v LIST [options]", argc, argv, 2);
  if (rc) return rc < 0 ? 0 : rc;
  struct di_error err = { 0 };
  double *v = NULL, *theta = NULL;
  int nv = 0;
  if (!cli_has(&c, "v")) cli_bad(&c, "--v is required: a list such as 0.01:0.3:20 (speeds in units of c)");
  else if (di_parse_list("--v", cli_str(&c, "v", ""), 0.0, 10.0, &v, &nv, &err)) cli_bad(&c, "%s", err.msg);
  struct di_sweep_spec s;
  memset(&s, 0, sizeof s);
  cli_body_params(&c, &s.body);
  cli_impact_opts(&c, &s.body, &s.impact);
  int lattice = s.body.model == &di_model_lattice;
  long nor = cli_int(&c, "orientations", lattice ? 12 : 1, 1, 72);
  if (cli_has(&c, "theta") && cli_has(&c, "orientations")) cli_bad(&c, "--theta and --orientations exclude each other");
  if (!lattice && cli_has(&c, "orientations") && nor != 1) cli_bad(&c, "--orientations applies to --model lattice only (model B is isotropic)");
  s.samples = (int)cli_int(&c, "samples", 1, 1, 1000000);
  s.threads = (int)cli_int(&c, "threads", 0, 1, 1024);
  const char *out = cli_str(&c, "out", NULL);
  if (c.rc) {
    free(v);
    return cli_fail(&c);
  }
  if (cli_has(&c, "theta") || !lattice) nor = 1;
  theta = malloc(sizeof(double) * (size_t)nor);
  for (int i = 0; i < nor; i++) theta[i] = cli_has(&c, "theta") ? s.body.lattice.theta : M_PI * (i + 1) / 72.0;
  if (!lattice) theta[0] = 0.0;
  s.v = v;
  s.nv = nv;
  s.theta = theta;
  s.ntheta = (int)nor;

  struct di_body **bodies = NULL;
  struct di_sweep_row *rows = NULL;
  struct di_outfile fo = { 0 }, fs = { 0 };
  char *sumpath = NULL;
  if ((rc = di_sweep_bodies(&s, &bodies, &err))) goto fail;
  const int nt = di_sweep_ntasks(&s);
  rows = calloc((size_t)nt, sizeof *rows);
  if (!rows) { rc = DI_FAIL(&err, DI_ENOMEM, "out of memory for %d tasks", nt); goto fail; }
  for (int i = 0; i < nv; i++) v[i] *= bodies[0]->c;

  struct progress pg = { .total = nt, .t0 = now_s(), .show = isatty(2) && !cli_has(&c, "quiet") };
  rc = di_sweep_run(&s, bodies, rows, on_task, &pg, NULL, &err);
  if (rc) goto fail;
  double elapsed = now_s() - pg.t0;

  const struct di_body *b0 = bodies[0];
  const double tu = b0->radius / b0->c, fu = b0->mass * b0->c * b0->c / b0->radius;
  int nfail = 0;
  if (out) {
    if ((rc = di_outfile_open(&fo, out, &err))) goto fail;
    write_header(fo.fp, &c, &s, b0);
    fprintf(fo.fp, "task,v,theta,sample,status,e,contact_time,energy_error,steps,force_evals,plastic_flips,v_in,v_out,peak_force,max_compression\n");
    for (int k = 0; k < nt; k++) {
      const struct di_sweep_row *r = &rows[k];
      fprintf(fo.fp, "%d,%.17g,%.17g,%d,", k, v[r->iv] / b0->c, theta[r->itheta] * 180.0 / M_PI, r->sample);
      if (r->status) {
        fprintf(fo.fp, "%s,,,,,,,,,,\n", r->status == DI_ENUMERIC ? "numeric_failure" : "error");
        continue;
      }
      const struct di_impact_result *x = &r->res;
      fprintf(fo.fp, "ok,%.17g,%.17g,%.17g,%zu,%zu,%d,%.17g,%.17g,%.17g,%.17g\n", x->e, x->contact_time / tu,
              x->energy_error, x->steps, x->force_evals, x->defects, x->v_in / b0->c, x->v_out / b0->c,
              x->peak_force / fu, x->max_h / b0->radius);
    }
    size_t len = strlen(out) + 16;
    sumpath = malloc(len);
    const char *dot = strrchr(out, '.');
    int stem = (dot && strcmp(dot, ".csv") == 0) ? (int)(dot - out) : (int)strlen(out);
    snprintf(sumpath, len, "%.*s.summary.csv", stem, out);
    if ((rc = di_outfile_open(&fs, sumpath, &err))) goto fail;
    write_header(fs.fp, &c, &s, b0);
    fprintf(fs.fp, "v,n,n_failed,e_mean,e_std,e_sem,frac_e_gt_1,contact_time_mean,contact_time_std,plastic_flips_mean\n");
  }
  /* Per-velocity statistics (sample standard deviation, n - 1). */
  double *ev = malloc(sizeof(double) * (size_t)(s.ntheta * s.samples));
  double *tv = malloc(sizeof(double) * (size_t)(s.ntheta * s.samples));
  printf("# %s, %s, %d orientations x %d samples per speed, %.2f s\n", b0->model->name, s.impact.scheme->name, s.ntheta,
         s.samples, elapsed);
  printf("%-10s %-6s %-16s %-12s %-14s\n", "v/c", "n", "e_mean", "e_std", "tau (R/c)");
  for (int iv = 0; iv < nv; iv++) {
    int n = 0, nf = 0, gt1 = 0;
    double flips = 0;
    for (int j = 0; j < s.ntheta * s.samples; j++) {
      const struct di_sweep_row *r = &rows[iv * s.ntheta * s.samples + j];
      if (r->status) { nf++; continue; }
      ev[n] = r->res.e;
      tv[n] = r->res.contact_time / tu;
      gt1 += r->res.e > 1.0;
      flips += r->res.defects;
      n++;
    }
    nfail += nf;
    double em = n ? gsl_stats_mean(ev, 1, n) : 0, es = n > 1 ? gsl_stats_sd_m(ev, 1, n, em) : 0;
    double tm = n ? gsl_stats_mean(tv, 1, n) : 0, ts = n > 1 ? gsl_stats_sd_m(tv, 1, n, tm) : 0;
    if (n) printf("%-10.6g %-6d %-16.12f %-12.4g %-14.8g\n", v[iv] / b0->c, n, em, es, tm);
    else printf("%-10.6g %-6d %-16s %-12s %-14s\n", v[iv] / b0->c, 0, "failed", "", "");
    if (fs.fp) {
      if (n)
        fprintf(fs.fp, "%.17g,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[iv] / b0->c, n, nf, em, es,
                n > 1 ? es / sqrt(n) : 0.0, (double)gt1 / n, tm, ts, flips / n);
      else
        fprintf(fs.fp, "%.17g,0,%d,,,,,,,\n", v[iv] / b0->c, nf);
    }
  }
  free(ev);
  free(tv);
  if ((rc = di_outfile_commit(&fo, &err)) || (rc = di_outfile_commit(&fs, &err))) goto fail;
  if (nfail) {
    for (int k = 0; k < nt; k++)
      if (rows[k].status) {
        fprintf(stderr, "diskimpact sweep: %d of %d tasks failed; first (task %d, v = %g): %s\n", nfail, nt, k,
                v[rows[k].iv] / b0->c, rows[k].msg);
        break;
      }
    rc = EXIT_NUMERIC;
  }
  free(sumpath);
  free(rows);
  di_sweep_bodies_free(&s, bodies);
  free(v);
  free(theta);
  return rc;
fail:
  di_outfile_abort(&fo);
  di_outfile_abort(&fs);
  free(sumpath);
  free(rows);
  di_sweep_bodies_free(&s, bodies);
  free(v);
  free(theta);
  return cli_report("sweep", &err);
}
