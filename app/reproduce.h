/* The figure framework of `diskimpact reproduce` (docs/reproduce.md).
 *
 * A figure is one const struct repro_figure, defined in its own file
 * (app/figNN.c) and listed once in the table repro_figures[] (app/reproduce.c).
 * Adding Fig. 4 is: write app/fig4.c with
 *
 *     int fig4_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
 *
 * declare it below, add one row { "fig4", "fig04", "title", fig4_run } to the
 * table, and write plots/fig04.gp (gnuplot, reading the variables `in` and `out`).
 *
 * Contract of run():
 *  - compute, honouring rc->quick (coarse grids), rc->threads and, for model A's impacts
 *    in Figs. 2, 5, 8, 9 and 11, rc->schemeA and rc->dtA (repro_spec_a);
 *  - write DIR/<stem>.csv through repro_csv_open/di_outfile_commit (the column-name
 *    line and the provenance header — version, git hash, command, mode — are written
 *    by repro_csv_open; the figure adds every parameter and seed as '#' lines, then
 *    the data with di_tprintf: "%.17g" prints the shortest round-tripping decimal);
 *  - append its report section (Markdown: "## ..." heading, the paper's statement,
 *    our numbers, agreement in numbers) to rc->report;
 *  - report progress with repro_progress(rc, done, total) (stderr, diskimpact/progress.h; --quiet silences it);
 *  - return DI_OK or a library status with err filled (the library never exits).
 * The framework draws DIR/<stem>.<format> (png, svg or pdf: --format) from
 * plots/<stem>.gp after run() returns, passing in, out, fmt, plotdir and the figure's
 * repro_gp_var assignments, and records in the report whether it was drawn. */
#ifndef DI_APP_REPRODUCE_H
#define DI_APP_REPRODUCE_H

#include <stdio.h>

#include "diskimpact/error.h"
#include "diskimpact/io.h"
#include "diskimpact/progress.h"
#include "diskimpact/sweep.h"

struct repro_ctx {
  const char *dir;      /* output directory */
  int quick;            /* 1: --quick (coarse grids, fewer orientations) */
  int threads;          /* OpenMP threads for sweeps; 0 = default */
  int argc;             /* full command line, for provenance */
  char **argv;
  FILE *report;         /* the report being written (Markdown); figures append sections */
  int fig_k, fig_n;     /* this figure is number fig_k of fig_n (1-based), for progress */
  const char *fig_name; /* e.g. "fig2" */
  int show;             /* progress on stderr (not --quiet) */
  struct di_progress bar; /* progress of the current figure (diskimpact/progress.h) */
  const char *format;   /* figure format: png (default), svg or pdf */
  char gp_vars[1024];   /* gnuplot assignments the figure passes to its script (repro_gp_var) */
  double t_fig0;        /* start of this figure (monotonic seconds) */
  const char *only;     /* the --only list, NULL = every figure (repro_selected) */
  /* Model A's integrator in Figs. 2, 5, 8, 9 and 11 (--integrator-a, --dt-a): rkn4 at dt 0.02
   * sqrt(m/kappa) by default, 2.4x cheaper than sym4 at 5e-3 and closer to the converged e
   * (docs/reproduce.md "Model A's integrator"); `--integrator-a sym4` gives the older protocol's bits */
  const struct di_scheme *schemeA;
  double dtA;
};

struct repro_figure {
  const char *name;     /* --only name, e.g. "fig2" */
  const char *stem;     /* file stem: DIR/<stem>.csv, DIR/<stem>.png, plots/<stem>.gp */
  const char *title;    /* one line, for --help and the report */
  /* compute, write DIR/<stem>.csv, append the report section (contract above) */
  int (*run)(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
};

/* The figures, in order, terminated by a NULL name. */
extern const struct repro_figure repro_figures[];

/* Open DIR/<stem>.csv (atomic) and write the column-name line `columns` (first:
 * diskimpact/table.h), the provenance lines and the mode. */
int repro_csv_open(struct repro_ctx *rc, const struct repro_figure *f, struct di_outfile *o, const char *columns,
                   struct di_error *err);
/* Progress of the current figure: done of total tasks (running-average rate and ETA). */
void repro_progress(struct repro_ctx *rc, long done, long total);
/* di_sweep_run with progress reporting (offset done0 of total for multi-sweep figures). */
int repro_sweep(struct repro_ctx *rc, const struct di_sweep_spec *s, struct di_body *const *bodies,
                struct di_sweep_row *rows, long done0, long total, struct di_error *err);
/* The sweep spec every figure starts from: body bp, integrator `scheme` with
 * dt (0 = the scheme's default for the model), seed 1, rc->threads; the caller
 * sets speeds, orientations, samples and temperature. */
void repro_spec(struct repro_ctx *rc, struct di_sweep_spec *s, const struct di_body_params *bp, const char *scheme,
                double dt);
/* repro_spec with model A's integrator of the figures (rc->schemeA, rc->dtA). */
void repro_spec_a(struct repro_ctx *rc, struct di_sweep_spec *s, const struct di_body_params *bp);
/* The same for one impact's options (o already defaulted). */
void repro_impact_a(const struct repro_ctx *rc, struct di_impact_opts *o);
/* Append one gnuplot assignment (e.g. "Rs='20 40 60'", "fit_b=3.21") to the -e string of
 * this figure's script: what was computed (series, fit values) reaches the plot. */
void repro_gp_var(struct repro_ctx *rc, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Monotonic seconds. */
double repro_now(void);
/* 1 if the figure `name` is run by this command (--only; figures that share work plan it together). */
int repro_selected(const struct repro_ctx *rc, const char *name);

int fig1_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig10_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig2_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig3_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig5_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig4_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig6_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig7_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig8_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig9_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int fig11_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int figpoisson_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int figcont_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int figsphere_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int figoblique_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);
int figcollide_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err);

#endif
