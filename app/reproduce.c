/* The figure table and the helpers every figure uses (interface: reproduce.h). */
#include "reproduce.h"
#include "diskimpact/table.h"
#include "diskimpact/progress.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Listed once: `--only`, --help, progress and the report follow this order. */
const struct repro_figure repro_figures[] = {
  { "fig1", "fig01", "the model: model A's lattice disk (1459 points, springs) above the wall at the start of an impact", fig1_run },
  { "fig2", "fig02", "e vs v/c: model A (1459 points, a0 = 25/d0) and model B (437, 1189 modes)", fig2_run },
  { "fig3", "fig03", "F_tot vs h at v = 0.01c and 0.001c (model B, 1189 modes) with Hertz and quasi-static", fig3_run },
  { "fig4", "fig04", "COM height vs t under g = 0.01 c^2/R: model B (437 preset, T = 1e-8), model A, A with random springs", fig4_run },
  { "fig5", "fig05", "contact time vs v, model A at R = 20..80 d0, fit tau c/R = b sqrt(ln(4c/v))", fig5_run },
  { "fig6", "fig06", "<e(T)> - e(0) vs v, model B 437 preset, T = 1e-8 M c^2, 120 samples", fig6_run },
  { "fig7", "fig07", "std(e) vs v and the fraction e > 1, model B 437 preset, T = 1e-8 M c^2, 120 samples", fig7_run },
  { "fig8", "fig08", "e vs v/v_cr for T/T0 = 0.02..0.05, model A, 10 samples: collapse", fig8_run },
  { "fig9", "fig09", "v_cr vs T, model A, fit v_cr/c = a T/T0 + b (e-drop and flips criteria)", fig9_run },
  { "fig10", "fig10", "the compressed disk: model A at peak wall force (v = 0.05c) with its contact region", fig10_run },
  { "fig11", "fig11", "plastic deformation at v = 0.22c, T = 0.03 m c^2 (model A) and e ~ v^-alpha above v_cr", fig11_run },
  { "poisson", "poisson", "e vs v of model B at sigma = 0.1, 1/3, 0.45, mode spectrum checked at each sigma", figpoisson_run },
  { "continuum", "continuum", "e vs v of model A (nonlinear and linear springs, R -> inf) and model B (N, a0 -> inf), and the differences", figcont_run },
  { "sphere", "sphere", "e vs v of a 3D ball on a wall: lattice and modal spheres, thermal ensemble, contact time vs Hertz, N and a0 -> inf, vs the 2D disk", figsphere_run },
  { "oblique", "oblique", "e_n and e_t vs tan psi at v_n = 0.1c: model A on a stiffer and a softer lattice wall and the rigid wall", figoblique_run },
  { "collide", "collide", "two disks colliding (A-A, B-B) against a disk on a wall at half the relative speed (mirror mapping); off-centre e, e_t vs b", figcollide_run },
  { NULL, NULL, NULL, NULL },
};

double repro_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int repro_selected(const struct repro_ctx *rc, const char *name)
{
  if (!rc->only) return 1;
  const size_t n = strlen(name);
  for (const char *p = rc->only; *p;) {
    const char *comma = strchr(p, ',');
    const size_t len = comma ? (size_t)(comma - p) : strlen(p);
    if (len == n && strncmp(p, name, n) == 0) return 1;
    if (!comma) break;
    p = comma + 1;
  }
  return 0;
}

int repro_csv_open(struct repro_ctx *rc, const struct repro_figure *f, struct di_outfile *o, const char *columns,
                   struct di_error *err)
{
  size_t len = strlen(rc->dir) + strlen(f->stem) + 8;
  char *path = malloc(len);
  if (!path) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  snprintf(path, len, "%s/%s.csv", rc->dir, f->stem);
  int r = di_outfile_open(o, path, err);
  free(path);
  if (r) return r;
  di_table_begin(o->fp, columns, rc->argc, rc->argv);
  di_tprintf(o->fp, "# reproduce %s (%s): %s\n# mode %s\n", f->name, f->stem, f->title,
          rc->quick ? "quick (coarse grids, fewer orientations, sym4)" : "full (the paper's parameters)");
  return DI_OK;
}

void repro_progress(struct repro_ctx *rc, long done, long total)
{
  /* one reporter for every command (diskimpact/progress.h): live line on a terminal,
   * a line per tenth or per 10 s otherwise; rc->bar is started per figure */
  if (total != rc->bar.total) di_progress_set_total(&rc->bar, total);
  di_progress_update(&rc->bar, done);
}

void repro_gp_var(struct repro_ctx *rc, const char *fmt, ...)
{
  size_t n = strlen(rc->gp_vars);
  if (n + 2 >= sizeof rc->gp_vars) return;
  if (n) { strcat(rc->gp_vars, "; "); n += 2; }
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(rc->gp_vars + n, sizeof rc->gp_vars - n, fmt, ap);
  va_end(ap);
}

struct sweep_prog {
  struct repro_ctx *rc;
  long done, total;
};

static void on_task(void *ctx, int k, const struct di_sweep_row *row)
{
  struct sweep_prog *p = ctx;
  p->done++;
  repro_progress(p->rc, p->done, p->total);
}

int repro_sweep(struct repro_ctx *rc, const struct di_sweep_spec *s, struct di_body *const *bodies,
                struct di_sweep_row *rows, long done0, long total, struct di_error *err)
{
  struct sweep_prog p = { rc, done0, total };
  return di_sweep_run(s, bodies, rows, on_task, &p, NULL, err);
}

void repro_spec(struct repro_ctx *rc, struct di_sweep_spec *s, const struct di_body_params *bp, const char *scheme,
                double dt)
{
  memset(s, 0, sizeof *s);
  s->body = *bp;
  di_impact_opts_default(&s->impact);
  s->impact.scheme = di_scheme_find(scheme);
  s->impact.dt = dt > 0 ? dt
                        : (di_model_dt_default(bp->model, s->impact.scheme));
  s->impact.seed = 1;
  s->samples = 1;
  s->threads = rc->threads;
}

void repro_spec_a(struct repro_ctx *rc, struct di_sweep_spec *s, const struct di_body_params *bp)
{
  repro_spec(rc, s, bp, rc->schemeA->name, rc->dtA);
}

void repro_impact_a(const struct repro_ctx *rc, struct di_impact_opts *o)
{
  o->scheme = rc->schemeA;
  o->dt = rc->dtA;
}
