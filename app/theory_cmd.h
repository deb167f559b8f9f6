/* Shared by the theory subcommands (app/cmd_theory.c, theory_more.c, theory_util.c). */
#ifndef DI_APP_THEORY_CMD_H
#define DI_APP_THEORY_CMD_H

#include "cli.h"
#include "diskimpact/theory.h"

#define UNITS_SPEC "# units (README): lengths in R, speeds in c = sqrt(Y/rho), times in R/c, forces per unit length in M c^2/R (pi Y = 1), M = rho pi R^2\n"

/* CSV header with provenance, then the units line. */
void theory_header(int argc, char **argv, const char *units, const char *cols);
/* --v style list option; required. */
int theory_list(struct cli *c, const char *name, double lo, double hi, double **v, int *n);
/* --end force|h0. */
enum di_qs_end theory_end(struct cli *c);
int theory_sub_thermal(int argc, char **argv);
int theory_sub_plastic(int argc, char **argv);
int theory_sub_quasistatic3d(int argc, char **argv);

#endif
