/* Command-line plumbing (see cli.h): parsing, help, typed getters, and the
 * expansion of CLI_MODEL_OPTS from the model tables (cli_gen.c). */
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

/* CLI_MODEL_OPTS and CLI_GENERATED expanded into c->optv (cli_gen.c). */
int cli_expand(struct cli *c, const struct cli_opt *opts);

int cli_opt_index(const struct cli *c, const char *name)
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

int cli_parse(struct cli *c, const char *cmd, const struct cli_opt *opts, const char *usage,
              int argc, char **argv, int first)
{
  const char *config = NULL;
  memset(c, 0, sizeof *c);
  c->cmd = cmd;
  if (cli_expand(c, opts)) return cli_fail(c);
  c->argc = argc;
  c->argv = argv;
  for (int i = first; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      print_help(cmd, c->opts, usage);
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
    int k = cli_opt_index(c, name);
    if (k < 0) {
      cli_bad(c, "unknown option '--%s' (see 'diskimpact %s --help')", name, cmd);
      return cli_fail(c);
    }
    if (c->val[k]) {
      cli_bad(c, "option --%s given twice", name);
      return cli_fail(c);
    }
    if (!c->opts[k].arg) {
      if (eq) {
        cli_bad(c, "--%s is a flag and takes no value", name);
        return cli_fail(c);
      }
      c->val[k] = "1";
    } else if (eq) {
      c->val[k] = eq + 1;
    } else {
      if (i + 1 >= argc || (strncmp(argv[i + 1], "--", 2) == 0 && !isdigit((unsigned char)argv[i + 1][2]))) {
        cli_bad(c, "--%s needs a value: --%s %s", name, name, c->opts[k].arg);
        return cli_fail(c);
      }
      c->val[k] = argv[++i];
    }
  }
  if (config) return cli_read_config(c, config);
  return 0;
}

int cli_has(const struct cli *c, const char *name)
{
  int k = cli_opt_index(c, name);
  return k >= 0 && c->val[k] != NULL;
}

const char *cli_str(struct cli *c, const char *name, const char *def)
{
  int k = cli_opt_index(c, name);
  return (k >= 0 && c->val[k]) ? c->val[k] : def;
}

double cli_num(struct cli *c, const char *name, double def, double lo, int lo_incl, double hi,
               const char *form)
{
  const char *s = cli_str(c, name, NULL);
  if (!s) return def;
  double v;
  if (di_parse_double(s, &v) || !(lo_incl ? v >= lo : v > lo) || !(v <= hi)) {
    cli_bad(c, "--%s: '%s' is not accepted; expected %s%s", name, s, form, cli_origin(c, name));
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
    cli_bad(c, "--%s: '%s' is not accepted; expected a whole number from %ld to %ld%s", name, s, lo, hi, cli_origin(c, name));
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
    cli_bad(c, "--%s: '%s' is not accepted; expected a whole number from 0 to 18446744073709551615%s", name, s, cli_origin(c, name));
    return def;
  }
  return v;
}


/* "radius must be ..." -> "--radius must be ...": a message that starts with
 * the name of a registered model parameter or of a run option names its option. */
static const struct cli_opt run_opts[] = { CLI_RUN_OPTS, { NULL, NULL, NULL } };

static const char *cli_option_msg(const char *msg, char *buf, size_t n)
{
  size_t len = strcspn(msg, " :");
  char word[64];
  if (len == 0 || len >= sizeof word) return msg;
  memcpy(word, msg, len);
  word[len] = '\0';
  int known = 0;
  for (int i = 0; di_models[i] && !known; i++) known = di_param_find(di_models[i]->params, word) != NULL;
  for (int i = 0; run_opts[i].name && !known; i++) known = strcmp(run_opts[i].name, word) == 0;
  if (!known) return msg;
  snprintf(buf, n, "--%s", msg);
  return buf;
}

int cli_report(const char *cmd, const struct di_error *e)
{
  char buf[sizeof e->msg + 2];
  if (!other_rank()) print_line(cmd, cli_option_msg(e->msg, buf, sizeof buf));
  switch (e->code) {
  case DI_EINVAL: return EXIT_BADINPUT;
  case DI_ENUMERIC: return EXIT_NUMERIC;
  case DI_EINTR: return EXIT_INTERRUPTED;
  default: return e->code ? e->code : 1;
  }
}

