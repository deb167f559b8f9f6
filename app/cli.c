/* Command-line plumbing (see cli.h). */
#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <math.h>
#include <stdarg.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "diskimpact/io.h"

static int opt_index(const struct cli *c, const char *name)
{
  for (int i = 0; c->opts[i].name; i++)
    if (strcmp(c->opts[i].name, name) == 0) return i;
  return -1;
}

void cli_bad(struct cli *c, const char *fmt, ...)
{
  if (c->rc) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->msg, sizeof c->msg, fmt, ap);
  va_end(ap);
  c->rc = EXIT_BADINPUT;
}

/* Under mpirun every rank parses the same argv: only rank 0 reports. */
static int other_rank(void)
{
  const char *r = getenv("OMPI_COMM_WORLD_RANK");
  if (!r) r = getenv("PMIX_RANK");
  return r && strcmp(r, "0") != 0;
}

/* One line on stderr: control characters of the message (an echoed value
 * such as '0.1\n') are shown escaped, so the error stays one line. */
static void print_line(const char *cmd, const char *msg)
{
  fprintf(stderr, "diskimpact %s: ", cmd);
  for (const unsigned char *p = (const unsigned char *)msg; *p; p++) {
    if (*p == '\n') fputs("\\n", stderr);
    else if (*p == '\r') fputs("\\r", stderr);
    else if (*p == '\t') fputs("\\t", stderr);
    else if (*p < 0x20 || *p == 0x7f) fprintf(stderr, "\\x%02x", *p);
    else fputc(*p, stderr);
  }
  fputc('\n', stderr);
}

int cli_fail(struct cli *c)
{
  if (!other_rank()) print_line(c->cmd, c->msg);
  return c->rc ? c->rc : EXIT_BADINPUT;
}

static void print_help(const char *cmd, const struct cli_opt *opts, const char *usage)
{
  printf("usage: diskimpact %s %s\n\n%s options:\n", cmd, usage ? usage : "[options]", cmd);
  for (int i = 0; opts[i].name; i++) {
    char left[64];
    snprintf(left, sizeof left, "--%s%s%s", opts[i].name, opts[i].arg ? " " : "", opts[i].arg ? opts[i].arg : "");
    printf("  %-30s %s\n", left, opts[i].help);
  }
  printf("  %-30s %s\n", "--config FILE", "read options from FILE: lines 'name = value' (the command line wins)");
  printf("  %-30s %s\n", "--help", "this text");
}

/* Values read from --config files stay alive until exit (reachable, so not
 * a leak): the option table points into them. */
static char *config_text;
static char *config_vals[CLI_MAXOPT];
static int config_from_file[CLI_MAXOPT];
static int config_line[CLI_MAXOPT];
static const char *config_path;

/* " (--config FILE:LINE)" when the option's value came from the options file. */
static const char *origin(const struct cli *c, const char *name)
{
  static char buf[300];
  int k = opt_index(c, name);
  if (k < 0 || !config_vals[k] || c->val[k] != config_vals[k]) return "";
  snprintf(buf, sizeof buf, " (--config %.256s:%d)", config_path, config_line[k]);
  return buf;
}

struct config_ctx {
  struct cli *c;
  const char *path;
};

static int config_entry(void *vp, const char *key, const char *val, int line, struct di_error *err)
{
  struct config_ctx *x = vp;
  struct cli *c = x->c;
  if (key[0] == '-' && key[1] == '-') key += 2;
  if (strcmp(key, "config") == 0)
    return DI_FAIL(err, DI_EINVAL, "--config %s:%d: an options file cannot name another options file", x->path, line);
  int k = opt_index(c, key);
  if (k < 0)
    return DI_FAIL(err, DI_EINVAL, "--config %s:%d: unknown option '%s' for '%s' (see 'diskimpact %s --help')", x->path,
                   line, key, c->cmd, c->cmd);
  if (config_from_file[k])
    return DI_FAIL(err, DI_EINVAL, "--config %s:%d: option '%s' given twice in the file", x->path, line, key);
  config_from_file[k] = 1;
  if (!c->opts[k].arg) {
    if (*val && strcmp(val, "true") && strcmp(val, "yes") && strcmp(val, "1") && strcmp(val, "false") &&
        strcmp(val, "no") && strcmp(val, "0"))
      return DI_FAIL(err, DI_EINVAL, "--config %s:%d: '%s' is a flag; write '%s', '%s = true' or '%s = false'", x->path,
                     line, key, key, key, key);
    int on = !*val || !strcmp(val, "true") || !strcmp(val, "yes") || !strcmp(val, "1");
    if (!c->val[k] && on) c->val[k] = "1";
    return DI_OK;
  }
  if (!*val)
    return DI_FAIL(err, DI_EINVAL, "--config %s:%d: '%s' needs a value: '%s = %s'", x->path, line, key, key, c->opts[k].arg);
  if (c->val[k]) return DI_OK;   /* the command line wins */
  config_line[k] = line;
  config_path = x->path;
  config_vals[k] = strdup(val);
  if (!config_vals[k]) return DI_FAIL(err, DI_ENOMEM, "out of memory");
  c->val[k] = config_vals[k];
  return DI_OK;
}

/* Read --config FILE into the unset options. */
static int read_config(struct cli *c, const char *path)
{
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    cli_bad(c, "--config: cannot read '%s': %s", path, strerror(errno));
    return cli_fail(c);
  }
  struct stat st;
  if (fstat(fileno(fp), &st) != 0 || !S_ISREG(st.st_mode)) {
    fclose(fp);
    cli_bad(c, "--config: '%s' is not a regular file; expected an options file of 'name = value' lines", path);
    return cli_fail(c);
  }
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
    n += got;
    if (n == cap) {
      if (cap >= (2u << 20)) break;
      char *nb = realloc(buf, cap *= 2);
      if (!nb) { free(buf); buf = NULL; }
      else buf = nb;
    }
  }
  fclose(fp);
  if (!buf) {
    cli_bad(c, "--config: out of memory reading '%s'", path);
    return cli_fail(c);
  }
  free(config_text);
  config_text = buf;
  struct config_ctx x = { c, path };
  struct di_error err = { 0 };
  if (di_config_parse(path, buf, n, config_entry, &x, &err)) {
    if (strncmp(err.msg, "--config", 8) == 0) cli_bad(c, "%s", err.msg);
    else cli_bad(c, "--config %.480s", err.msg);
    return cli_fail(c);
  }
  return 0;
}

int cli_parse(struct cli *c, const char *cmd, const struct cli_opt *opts, const char *usage,
              int argc, char **argv, int first)
{
  const char *config = NULL;
  memset(c, 0, sizeof *c);
  c->cmd = cmd;
  c->opts = opts;
  c->argc = argc;
  c->argv = argv;
  for (int i = first; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      print_help(cmd, opts, usage);
      return -1;
    }
    if (strncmp(a, "--", 2) != 0 || a[2] == '\0') {
      cli_bad(c, "unexpected argument '%s'; options look like --name value (see 'diskimpact %s --help')", a, cmd);
      return cli_fail(c);
    }
    char name[64];
    const char *eq = strchr(a + 2, '=');
    size_t len = eq ? (size_t)(eq - (a + 2)) : strlen(a + 2);
    if (len >= sizeof name) len = sizeof name - 1;
    memcpy(name, a + 2, len);
    name[len] = '\0';
    if (strcmp(name, "config") == 0) {   /* every command takes an options file */
      if (config) {
        cli_bad(c, "option --config given twice");
        return cli_fail(c);
      }
      config = eq ? eq + 1 : (i + 1 < argc ? argv[++i] : NULL);
      if (!config || !*config) {
        cli_bad(c, "--config needs a value: --config FILE (lines 'key = value')");
        return cli_fail(c);
      }
      continue;
    }
    int k = opt_index(c, name);
    if (k < 0) {
      cli_bad(c, "unknown option '--%s' (see 'diskimpact %s --help')", name, cmd);
      return cli_fail(c);
    }
    if (c->val[k]) {
      cli_bad(c, "option --%s given twice", name);
      return cli_fail(c);
    }
    if (!opts[k].arg) {
      if (eq) {
        cli_bad(c, "--%s is a flag and takes no value", name);
        return cli_fail(c);
      }
      c->val[k] = "1";
    } else if (eq) {
      c->val[k] = eq + 1;
    } else {
      if (i + 1 >= argc || (strncmp(argv[i + 1], "--", 2) == 0 && !isdigit((unsigned char)argv[i + 1][2]))) {
        cli_bad(c, "--%s needs a value: --%s %s", name, name, opts[k].arg);
        return cli_fail(c);
      }
      c->val[k] = argv[++i];
    }
  }
  if (config) return read_config(c, config);
  return 0;
}

int cli_has(const struct cli *c, const char *name)
{
  int k = opt_index(c, name);
  return k >= 0 && c->val[k] != NULL;
}

const char *cli_str(struct cli *c, const char *name, const char *def)
{
  int k = opt_index(c, name);
  return (k >= 0 && c->val[k]) ? c->val[k] : def;
}

double cli_num(struct cli *c, const char *name, double def, double lo, int lo_incl, double hi,
               const char *form)
{
  const char *s = cli_str(c, name, NULL);
  if (!s) return def;
  double v;
  if (di_parse_double(s, &v) || !(lo_incl ? v >= lo : v > lo) || !(v <= hi)) {
    cli_bad(c, "--%s: '%s' is not accepted; expected %s%s", name, s, form, origin(c, name));
    return def;
  }
  return v;
}

long cli_int(struct cli *c, const char *name, long def, long lo, long hi)
{
  const char *s = cli_str(c, name, NULL);
  if (!s) return def;
  long v;
  if (di_parse_long(s, lo, hi, &v)) {
    cli_bad(c, "--%s: '%s' is not accepted; expected a whole number from %ld to %ld%s", name, s, lo, hi, origin(c, name));
    return def;
  }
  return v;
}

uint64_t cli_u64(struct cli *c, const char *name, uint64_t def)
{
  const char *s = cli_str(c, name, NULL);
  if (!s) return def;
  uint64_t v;
  if (di_parse_u64(s, &v)) {
    cli_bad(c, "--%s: '%s' is not accepted; expected a whole number from 0 to 18446744073709551615%s", name, s, origin(c, name));
    return def;
  }
  return v;
}

int cli_report(const char *cmd, const struct di_error *e)
{
  if (!other_rank()) print_line(cmd, e->msg);
  switch (e->code) {
  case DI_EINVAL: return EXIT_BADINPUT;
  case DI_ENUMERIC: return EXIT_NUMERIC;
  case DI_EINTR: return EXIT_INTERRUPTED;
  default: return e->code ? e->code : 1;
  }
}

void cli_body_params(struct cli *c, struct di_body_params *bp)
{
  memset(bp, 0, sizeof *bp);
  const char *mname = cli_str(c, "model", "lattice");
  bp->model = di_model_find(mname);
  if (!bp->model) {
    cli_bad(c, "--model: '%s' is not accepted; expected lattice or modal", mname);
    bp->model = &di_model_lattice;
  }
  int lattice = bp->model == &di_model_lattice;
  struct di_lattice_params *L = &bp->lattice;
  L->radius = cli_num(c, "radius", 20.0, 2.0, 1, 2000.0, "a radius in d0 from 2 to 2000");
  L->theta = cli_num(c, "theta", 0.0, -360.0, 1, 360.0, "an angle in degrees from -360 to 360") * M_PI / 180.0;
  L->a0 = lattice ? cli_num(c, "a0", 100.0, 0.0, 0, 1e6, "a positive number (1/d0)") : 100.0;
  const char *wall = cli_str(c, "wall", "all");
  if (strcmp(wall, "all") == 0) L->wall = DI_WALL_ALL;
  else if (strcmp(wall, "rim") == 0) L->wall = DI_WALL_RIM;
  else cli_bad(c, "--wall: '%s' is not accepted; expected all or rim", wall);
  L->kappa_disorder = cli_num(c, "kappa-disorder", 0.0, 0.0, 1, 0.999, "a number in [0, 0.999]");
  L->disorder_seed = cli_u64(c, "seed", 1);
  const char *spr = cli_str(c, "springs", "nonlinear");
  if (strcmp(spr, "nonlinear") == 0) L->springs = DI_SPRINGS_NONLINEAR;
  else if (strcmp(spr, "linear") == 0) L->springs = DI_SPRINGS_LINEAR;
  else cli_bad(c, "--springs: '%s' is not accepted; expected nonlinear or linear", spr);

  struct di_modal_params *M = &bp->modal;
  M->nmax = 30;
  M->kmax = 30.0;
  if (cli_has(c, "modes")) {
    const char *m = cli_str(c, "modes", "");
    if (strcmp(m, "437") == 0) { M->nmax = 30; M->kmax = 30.0; }
    else if (strcmp(m, "1189") == 0) { M->nmax = 50; M->kmax = 50.0; }
    else cli_bad(c, "--modes: '%s' is not accepted; expected 437 or 1189 (or use --nmax/--kmax)", m);
    if (cli_has(c, "nmax") || cli_has(c, "kmax")) cli_bad(c, "--modes cannot be combined with --nmax/--kmax");
  }
  M->nmax = (int)cli_int(c, "nmax", M->nmax, 1, 400);
  M->kmax = cli_num(c, "kmax", M->kmax, 0.0, 0, 400.0, "a positive cutoff on k_l R, at most 400");
  M->sigma = cli_num(c, "sigma", 1.0 / 3.0, -1.0, 0, 0.999999, "a Poisson's ratio strictly between -1 and 1");
  if (cli_has(c, "sigma") && !(M->sigma < 1.0)) cli_bad(c, "--sigma must be below 1");
  M->a0 = lattice ? 500.0 : cli_num(c, "a0", 500.0, 0.0, 0, 1e6, "a positive number (1/R)");
  M->nquad = (int)cli_int(c, "nquad", 0, 0, 1000000);
  /* Thermal samples excite both parities (docs/thermal.md); T = 0 needs only the cos parity. */
  const char *par = cli_str(c, "parity", "auto");
  if (strcmp(par, "cos") == 0) M->parity = DI_MODAL_COS;
  else if (strcmp(par, "all") == 0) M->parity = DI_MODAL_ALL;
  else if (strcmp(par, "auto") == 0) {
    const char *ts = cli_str(c, "temperature", NULL);
    double T = 0.0;
    M->parity = (ts && di_parse_double(ts, &T) == 0 && T > 0.0) ? DI_MODAL_ALL : DI_MODAL_COS;
  } else cli_bad(c, "--parity: '%s' is not accepted; expected auto, cos or all", par);
  if (lattice && (cli_has(c, "nmax") || cli_has(c, "kmax") || cli_has(c, "modes") || cli_has(c, "sigma") || cli_has(c, "nquad") || cli_has(c, "parity")))
    cli_bad(c, "--nmax/--kmax/--modes/--sigma/--nquad/--parity apply to --model modal only");
  if (!lattice && (cli_has(c, "radius") || cli_has(c, "wall") || cli_has(c, "kappa-disorder") || cli_has(c, "springs")))
    cli_bad(c, "--radius/--wall/--kappa-disorder/--springs apply to --model lattice only (model B lengths are in R)");
  if (!lattice && cli_has(c, "theta"))
    cli_bad(c, "--theta applies to --model lattice only (model B is isotropic: every orientation is the same disk)");
}

void cli_impact_opts(struct cli *c, const struct di_body_params *bp, struct di_impact_opts *o)
{
  di_impact_opts_default(o);
  const char *iname = cli_str(c, "integrator", bp->model->default_scheme);
  o->scheme = di_scheme_find(iname);
  if (!o->scheme) {
    cli_bad(c, "--integrator: '%s' is not accepted; expected %s", iname, di_scheme_names());
    o->scheme = di_model_default_scheme(bp->model);
  }
  struct di_error serr = { 0 };
  if (di_model_scheme_check(bp->model, o->scheme, &serr)) cli_bad(c, "--integrator: %s", serr.msg);
  double dt0 = di_model_dt_default(bp->model, o->scheme);
  char dtform[96];
  snprintf(dtform, sizeof dtform, "a positive time step in %s, at most 10", bp->model->time_unit);
  o->dt = cli_num(c, "dt", dt0, 0.0, 0, 10.0, dtform);
  /* critical takes --temperature LIST and parses it itself */
  int kt = opt_index(c, "temperature");
  int tlist = kt >= 0 && c->opts[kt].arg && strcmp(c->opts[kt].arg, "LIST") == 0;
  o->temperature = tlist ? 0.0 : cli_num(c, "temperature", 0.0, 0.0, 1, 1e3, "a temperature >= 0 (m c^2 for model A, M c^2 for model B)");
  o->keep_drift = cli_has(c, "keep-drift");
  if (o->keep_drift && !tlist && !(o->temperature > 0.0))
    cli_bad(c, "--keep-drift applies only with --temperature T > 0 (at T = 0 the disk has no thermal drift to keep)");
  o->seed = cli_u64(c, "seed", 1);
  o->contact_frac = cli_num(c, "contact-threshold", 0.01, 0.0, 0, 0.5, "a fraction of the peak force in (0, 0.5]");
  o->energy_tol = cli_num(c, "energy-tol", 1e-2, 0.0, 0, 1.0, "a relative energy error in (0, 1]");
}

double cli_time_unit(const struct di_body *b) { return b->radius / b->c; }

volatile sig_atomic_t cli_signal;
static volatile sig_atomic_t g_cooperative;

static void on_signal(int sig)
{
  static const char msg[] = "diskimpact: interrupted by a signal; no output written (temporary files removed), exit status 6\n";
  if (g_cooperative && !cli_signal) {
    cli_signal = sig;
    return;
  }
  di_outfile_remove_temps();
  ssize_t w = write(2, msg, sizeof msg - 1);
  (void)w;
  _exit(EXIT_INTERRUPTED);
}

void cli_signals(int cooperative)
{
  g_cooperative = cooperative;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
}

int cli_cancelled(void *ctx)
{
  (void)ctx;
  return cli_signal != 0;
}

double cli_max_memory(struct cli *c)
{
  long pages = sysconf(_SC_PHYS_PAGES), psz = sysconf(_SC_PAGESIZE);
  double phys = pages > 0 && psz > 0 ? (double)pages * (double)psz : 4e9;
  double def = 0.5 * phys / 1048576.0;   /* MiB: half the machine, room for the rest of it */
  return cli_num(c, "max-memory", def, 0.0, 0, 1e9, "a memory limit in MiB, e.g. 4096 (default half the physical memory)") * 1048576.0;
}
