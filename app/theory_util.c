/* Helpers of the theory subcommands (theory_cmd.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "diskimpact/io.h"
#include "diskimpact/theory.h"
#include "theory_cmd.h"

void theory_header(int argc, char **argv, const char *units, const char *cols)
{
  di_table_begin(stdout, cols, argc, argv);
  fputs(units, stdout);
}

/* --v style list option; required. */
int theory_list(struct cli *c, const char *name, double lo, double hi, double **v, int *n)
{
  *v = NULL;
  *n = 0;
  if (c->rc) return c->rc;
  const char *s = cli_str(c, name, NULL);
  if (!s) {
    cli_bad(c, "--%s is required: a number, a comma list 'a,b,c' or a range 'lo:hi:n[:log]' with %g < value <= %g", name, lo, hi);
    return c->rc;
  }
  struct di_error err = { 0 };
  char opt[64];
  snprintf(opt, sizeof opt, "--%s", name);
  if (di_parse_list(opt, s, lo, hi, v, n, &err)) cli_bad(c, "%s", err.msg);
  return c->rc;
}

enum di_qs_end theory_end(struct cli *c)
{
  const char *s = cli_str(c, "end", "force");
  if (strcmp(s, "force") == 0) return DI_QS_END_FORCE;
  if (strcmp(s, "h0") == 0) return DI_QS_END_H0;
  cli_bad(c, "--end: '%s' is not accepted; expected force (total force back to 0) or h0 (h back to 0)", s);
  return DI_QS_END_FORCE;
}

