/* diskimpact reproduce: every figure of the paper as DIR/figNN.csv, DIR/figNN.png
 * (gnuplot, plots/figNN.gp) and one DIR/report.md comparing our numbers with the
 * paper's statements. Figures: app/reproduce.h (framework), app/figN.c. */
#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "commands.h"
#include "reproduce.h"
#include "diskimpact/progress.h"

#ifndef DI_SOURCE_DIR
#define DI_SOURCE_DIR "."
#endif
#ifndef DI_PLOTS_INSTALL_DIR
#define DI_PLOTS_INSTALL_DIR DI_SOURCE_DIR "/plots"
#endif

/* The gnuplot scripts: the source tree's plots/ while it exists (a build tree),
 * else the installed share/diskimpact/plots (cmake --install). */
static const char *plots_default(void)
{
  return access(DI_SOURCE_DIR "/plots/fig02.gp", R_OK) == 0 ? DI_SOURCE_DIR "/plots" : DI_PLOTS_INSTALL_DIR;
}

extern char **environ;

/* Exit status when every CSV and the report were written but a PNG could not be
 * drawn (gnuplot missing or failing): distinct from the library statuses 2..7. */
enum { EXIT_NOPLOT = 8 };

static const struct cli_opt repro_opts[] = {
  { "quick", NULL, "coarse grids, fewer orientations (under 3 minutes on 2 cores)" },
  { "out", "DIR", "output directory (default out/reproduce; created)" },
  { "only", "LIST", "comma list of figures, e.g. fig2,fig5 (default: all)" },
  { "threads", "K", "OpenMP threads for the sweeps (default: all cores)" },
  { "plots", "DIR", "directory of the gnuplot scripts figNN.gp (default: the source tree's plots/, else the installed share/diskimpact/plots)" },
  { "format", "png|svg|pdf", "figure format (gnuplot pngcairo, svg, pdfcairo; default png), sized for one journal column" },
  { "integrator-a", "NAME", "model A's integrator in Figs. 2, 5, 8, 9, 11: rkn4 (default), sym4 (the older protocol, bitwise), bm4, verlet or rk4" },
  { "dt-a", "X", "its time step in sqrt(m/kappa) (default 0.02 for rkn4, else the scheme's: sym4 0.005, rk4 0.0016)" },
  { "quiet", NULL, "no progress on stderr (default: a live line on a terminal, a line per tenth or 10 s otherwise)" },
  { NULL, NULL, NULL },
};

static int mkdir_p(const char *dir)
{
  char buf[4096];
  if (strlen(dir) >= sizeof buf) return -1;
  strcpy(buf, dir);
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = 0;
      if (mkdir(buf, 0777) && errno != EEXIST) return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  return 0;
}

/* 1 if an executable `name` is on PATH. */
static int on_path(const char *name)
{
  const char *path = getenv("PATH");
  if (!path) return 0;
  char buf[4096];
  while (*path) {
    const char *colon = strchr(path, ':');
    size_t n = colon ? (size_t)(colon - path) : strlen(path);
    snprintf(buf, sizeof buf, "%.*s/%s", (int)n, n ? path : ".", name);
    if (access(buf, X_OK) == 0) return 1;
    if (!colon) break;
    path = colon + 1;
  }
  return 0;
}

/* gnuplot -e "in='DIR/stem.csv'; out='DIR/stem.FMT'; fmt='FMT'; plotdir='PLOTS'; VARS" PLOTS/stem.gp;
 * 0 on success. */
static int draw(const char *plots, const char *dir, const char *stem, const char *fmt, const char *vars, char *why,
                size_t nwhy)
{
  char script[4096], expr[8192];
  snprintf(script, sizeof script, "%s/%s.gp", plots, stem);
  if (access(script, R_OK)) {
    snprintf(why, nwhy, "gnuplot script %.400s not found (use --plots DIR)", script);
    return -1;
  }
  if (strchr(dir, '\'') || strchr(plots, '\'')) {
    snprintf(why, nwhy, "output or plots directory contains a quote; cannot pass it to gnuplot");
    return -1;
  }
  /* gnuplot writes into a registered temporary of the output layer (it
   * truncates and fills that same file), renamed when gnuplot succeeded: an
   * interrupted or failed plot leaves no half-drawn figure */
  char png[4096];
  snprintf(png, sizeof png, "%s/%s.%s", dir, stem, fmt);
  struct di_outfile po;
  struct di_error e = { 0 };
  if (di_outfile_open(&po, png, &e)) {
    snprintf(why, nwhy, "%.400s", e.msg);
    return -1;
  }
  if (strchr(po.tmp, '\'')) {
    di_outfile_abort(&po);
    snprintf(why, nwhy, "output path contains a quote; cannot pass it to gnuplot");
    return -1;
  }
  snprintf(expr, sizeof expr, "in='%s/%s.csv'; out='%s'; fmt='%s'; plotdir='%s'%s%s", dir, stem, po.tmp, fmt, plots,
           vars[0] ? "; " : "", vars);
  char *args[] = { "gnuplot", "-e", expr, script, NULL };
  pid_t pid;
  int st = posix_spawnp(&pid, "gnuplot", NULL, NULL, args, environ);
  if (st) {
    di_outfile_abort(&po);
    snprintf(why, nwhy, "cannot run gnuplot: %s", strerror(st));
    return -1;
  }
  if (waitpid(pid, &st, 0) < 0 || !WIFEXITED(st) || WEXITSTATUS(st)) {
    di_outfile_abort(&po);
    snprintf(why, nwhy, "gnuplot %.400s failed (status %d)", script, WIFEXITED(st) ? WEXITSTATUS(st) : -1);
    return -1;
  }
  if (di_outfile_commit(&po, &e)) {
    snprintf(why, nwhy, "%.400s", e.msg);
    return -1;
  }
  return 0;
}

static int selected(const char *only, const char *name)
{
  if (!only) return 1;
  size_t n = strlen(name);
  for (const char *p = only; *p;) {
    const char *comma = strchr(p, ',');
    size_t len = comma ? (size_t)(comma - p) : strlen(p);
    if (len == n && strncmp(p, name, n) == 0) return 1;
    if (!comma) break;
    p = comma + 1;
  }
  return 0;
}

int cmd_reproduce(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "reproduce", repro_opts, "[--quick] [--out DIR] [--only fig2,fig3,fig5] [--threads K]", argc, argv, 2);
  if (rc) return rc < 0 ? 0 : rc;
  struct repro_ctx ctx = { 0 };
  ctx.quick = cli_has(&c, "quick");
  ctx.dir = cli_str(&c, "out", "out/reproduce");
  ctx.threads = (int)cli_int(&c, "threads", 0, 1, 1024);
  ctx.argc = argc;
  ctx.argv = argv;
  ctx.show = !cli_has(&c, "quiet");
  ctx.format = cli_str(&c, "format", "png");
  if (strcmp(ctx.format, "png") && strcmp(ctx.format, "svg") && strcmp(ctx.format, "pdf"))
    cli_bad(&c, "--format: '%s' is not accepted; expected png, svg or pdf", ctx.format);
  const char *only = cli_str(&c, "only", NULL);
  ctx.only = only;
  {   /* model A's integrator of the paper's figures (docs/reproduce.md "Model A's integrator") */
    const char *ia = cli_str(&c, "integrator-a", "rkn4");
    ctx.schemeA = di_scheme_find(ia);
    if (!ctx.schemeA) {
      cli_bad(&c, "--integrator-a: '%s' is not accepted; expected %s", ia, di_scheme_names());
      ctx.schemeA = di_scheme_find("rkn4");
    }
    const double dt_def = strcmp(ctx.schemeA->name, "rkn4") == 0 ? 0.02
                          : di_model_dt_default(di_model_find("lattice"), ctx.schemeA);
    ctx.dtA = cli_num(&c, "dt-a", dt_def, 0.0, 0, 0.1, "a positive time step in sqrt(m/kappa), at most 0.1");
  }
  const char *plots = cli_str(&c, "plots", plots_default());
  int nfig = 0;
  if (only) {
    /* every listed name must exist; no empty item ('', 'fig2,', 'fig2,,fig3') */
    if (!*only) cli_bad(&c, "--only: the list is empty; expected a comma list of figures such as fig2,fig5");
    for (const char *p = only; !c.rc;) {
      const char *comma = strchr(p, ',');
      size_t len = comma ? (size_t)(comma - p) : strlen(p);
      if (len == 0) {
        cli_bad(&c, "--only: '%s' has an empty item; expected a comma list of figures such as fig2,fig5", only);
        break;
      }
      int found = 0;
      for (const struct repro_figure *f = repro_figures; f->name; f++)
        if (strlen(f->name) == len && strncmp(p, f->name, len) == 0) found = 1;
      if (!found) {
        char names[256] = "";
        for (const struct repro_figure *f = repro_figures; f->name; f++)
          snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", f == repro_figures ? "" : ",", f->name);
        cli_bad(&c, "--only: '%.*s' is not a figure; expected a comma list of %s", (int)len, p, names);
      }
      if (!comma) break;
      p = comma + 1;
    }
  }
  if (c.rc) return cli_fail(&c);
  for (const struct repro_figure *f = repro_figures; f->name; f++) nfig += selected(only, f->name);
  if (cli_has(&c, "plots"))   /* a given script directory must hold every selected figure's script, before computing */
    for (const struct repro_figure *f = repro_figures; f->name && !c.rc; f++) {
      char script[4096];
      snprintf(script, sizeof script, "%s/%s.gp", plots, f->stem);
      if (selected(only, f->name) && access(script, R_OK) != 0)
        cli_bad(&c, "--plots: '%.400s' has no readable %s.gp (for %s); expected the directory of the gnuplot scripts figNN.gp",
                plots, f->stem, f->name);
    }
  if (!*ctx.dir) cli_bad(&c, "--out: the directory name is empty; expected --out DIR");
  if (c.rc) return cli_fail(&c);
  if (mkdir_p(ctx.dir)) {
    fprintf(stderr, "diskimpact reproduce: --out: cannot create the output directory %s: %s\n", ctx.dir, strerror(errno));
    return EXIT_IO;
  }
  {   /* every file of the run checked before any computation */
    struct di_error err = { 0 };
    char path[4096];
    snprintf(path, sizeof path, "%s/report.md", ctx.dir);
    if (di_output_check("--out", path, 0, &err)) {
      cli_bad(&c, "%s", err.msg);
      return cli_fail(&c);
    }
    for (const struct repro_figure *f = repro_figures; f->name; f++) {
      if (!selected(only, f->name)) continue;
      snprintf(path, sizeof path, "%s/%s.csv", ctx.dir, f->stem);
      if (di_output_check("--out", path, 0, &err)) {
        cli_bad(&c, "%s", err.msg);
        return cli_fail(&c);
      }
    }
  }
  const int have_gnuplot = on_path("gnuplot");
  if (!have_gnuplot)
    fprintf(stderr, "diskimpact reproduce: gnuplot not found on PATH: CSV files and report.md are written, PNG figures are not; "
                    "install it with: apt-get install gnuplot-nox\n");

  char *body = NULL, *table = NULL;
  size_t nbody = 0, ntable = 0;
  FILE *bfp = open_memstream(&body, &nbody), *tfp = open_memstream(&table, &ntable);
  if (!bfp || !tfp) {
    fprintf(stderr, "diskimpact reproduce: out of memory\n");
    return EXIT_NOMEM;
  }
  ctx.report = bfp;
  di_tprintf(tfp, "| figure | what | wall time (s) | CSV | PNG |\n|---|---|---|---|---|\n");
  const double t0 = repro_now();
  int status = 0, k = 0;
  for (const struct repro_figure *f = repro_figures; f->name; f++) {
    if (!selected(only, f->name)) continue;
    ctx.fig_k = ++k;
    ctx.fig_n = nfig;
    ctx.fig_name = f->name;
    ctx.t_fig0 = repro_now();
    if (ctx.show) fprintf(stderr, "reproduce: figure %d/%d (%s): %s\n", k, nfig, f->name, f->title);
    char label[64];
    snprintf(label, sizeof label, "reproduce %s (%d/%d)", f->name, k, nfig);
    di_progress_init(&ctx.bar, label, 0, "tasks", ctx.show ? stderr : NULL);
    ctx.gp_vars[0] = 0;
    struct di_error err = { 0 };
    int r = f->run(&ctx, f, &err);
    di_progress_end(&ctx.bar);
    double tf = repro_now() - ctx.t_fig0;
    const char *png = "not drawn";
    char why[512] = "";
    if (r) {
      di_tprintf(bfp, "\n**%s failed**: %s\n", f->name, err.msg);
      int x = cli_report("reproduce", &err);
      if (!status) status = x ? x : 1;
    } else if (!have_gnuplot) {
      snprintf(why, sizeof why, "gnuplot missing (apt-get install gnuplot-nox)");
      if (!status) status = EXIT_NOPLOT;
    } else if (draw(plots, ctx.dir, f->stem, ctx.format, ctx.gp_vars, why, sizeof why)) {
      fprintf(stderr, "diskimpact reproduce: %s: %s\n", f->name, why);
      if (!status) status = EXIT_NOPLOT;
    } else {
      png = "drawn";
    }
    di_tprintf(tfp, "| %s | %s | %.1f | %s | %s%s%s%s |\n", f->name, f->title, tf, r ? "failed" : f->stem, png,
            why[0] ? " (" : "", why, why[0] ? ")" : "");
    if (ctx.show) fprintf(stderr, "reproduce: %s done in %.1f s\n", f->name, tf);
  }
  const double total = repro_now() - t0;
  fclose(bfp);
  fclose(tfp);

  char path[4096];
  snprintf(path, sizeof path, "%s/report.md", ctx.dir);
  struct di_outfile fo = { 0 };
  struct di_error err = { 0 };
  if (di_outfile_open(&fo, path, &err)) {
    free(body);
    free(table);
    return cli_report("reproduce", &err);
  }
  FILE *fp = fo.fp;
  di_tprintf(fp, "# diskimpact reproduce — report\n\n");
  di_tprintf(fp, "Program: diskimpact %s (git %s). Command:", di_version(), di_git_hash());
  for (int i = 0; i < argc; i++) di_tprintf(fp, " `%s`", argv[i]);
  di_tprintf(fp, "\n\nMode: **%s**. Threads: %s. Total wall time: **%.1f s**.%s\n\n",
          ctx.quick ? "quick" : "full", ctx.threads ? "as given" : "all cores", total,
          have_gnuplot ? "" : " gnuplot was not found: no PNG was drawn (apt-get install gnuplot-nox).");
  di_tprintf(fp, "Units (docs/models.md §1): speeds in c = sqrt(Y/rho), times in R/c, lengths in R, forces in M c^2/R, energies in M c^2.\n\n");
  fwrite(table, 1, ntable, fp);
  fwrite(body, 1, nbody, fp);
  free(body);
  free(table);
  if (di_outfile_commit(&fo, &err)) return cli_report("reproduce", &err);
  if (ctx.show || status) fprintf(stderr, "reproduce: wrote %s (%.1f s)\n", path, total);
  return status;
}
