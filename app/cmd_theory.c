/* diskimpact theory SUB: the quasi-static theory of sections 2, 5, 6 (library: diskimpact/theory.h).
 * Every subcommand prints CSV on stdout with a provenance header and a units line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "commands.h"
#include "diskimpact/io.h"
#include "diskimpact/theory.h"
#include "theory_cmd.h"


/* ---- hertz ---- */
static const struct cli_opt hertz_opts[] = {
  { "h", "X", "compression h in R (0 <= X; one of --h, --F)" },
  { "F", "X", "force per unit length in M c^2/R (0 <= X; one of --h, --F)" },
  { "sigma", "S", "Poisson's ratio, -1 < S < 1 (default 1/3)" },
  { "constant", "gz|printed-c1|impact", "law: gz = eq. (hertz) as printed, C = 1 + sigma (default); printed-c1 = the printed form with C = 1 (formerly 'johnson'); impact = derived for a disk held by a body force, h = u [ln(R/u) - (1+sigma)/4]" },
  { NULL, NULL, NULL },
};

static int sub_hertz(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory hertz", hertz_opts, "--h X | --F X [--sigma S] [--constant gz|printed-c1|impact]", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  struct di_hertz hz;
  di_hertz_default(&hz);
  int hh = cli_has(&c, "h"), hf = cli_has(&c, "F");
  if (hh == hf) cli_bad(&c, "give exactly one of --h X (compression in R) or --F X (force in M c^2/R)");
  double h = cli_num(&c, "h", 0, 0, 1, 1e300, "a compression in R, X >= 0, e.g. 0.01");
  double F = cli_num(&c, "F", 0, 0, 1, 1e300, "a force per unit length in M c^2/R, X >= 0, e.g. 0.001");
  hz.sigma = cli_num(&c, "sigma", 1.0 / 3.0, -1.0, 0, 0.999999, "Poisson's ratio with -1 < S < 1, e.g. 0.3333");
  const char *k = cli_str(&c, "constant", "gz");
  if (strcmp(k, "gz") == 0) hz.constant = DI_HERTZ_GZ;
  else if (strcmp(k, "printed-c1") == 0) hz.constant = DI_HERTZ_PRINTED_C1;
  else if (strcmp(k, "impact") == 0) hz.constant = DI_HERTZ_IMPACT;
  else if (strcmp(k, "johnson") == 0) cli_bad(&c, "--constant: 'johnson' was renamed printed-c1 (it is not Johnson's formula); expected gz, printed-c1 or impact");
  else cli_bad(&c, "--constant: '%s' is not accepted; expected gz, printed-c1 or impact", k);
  if (c.rc) return cli_fail(&c);
  double Fmax, hmax;
  di_hertz_max(&hz, &Fmax, &hmax);
  struct di_error err = { 0 };
  const char *note = "ok";
  /* the law's domain is its increasing branch 0 <= h <= h_max (0 <= F <= F_max):
   * beyond it h(F) has no inverse and the leading-log form no meaning */
  if (hh && !(h <= hmax))
    cli_bad(&c, "--h: %g R is beyond h_max = %.6g R, where the 2D Hertz law has its maximum force; expected 0 <= h <= %.6g",
            h, hmax, hmax);
  if (hf && !(F <= Fmax))
    cli_bad(&c, "--F: %g M c^2/R is above F_max = %.6g, the largest force of the 2D Hertz law; expected 0 <= F <= %.6g", F,
            Fmax, Fmax);
  if (c.rc) return cli_fail(&c);
  if (hh) {
    if (di_hertz_force(&hz, h, &F, &err)) note = "h > h_max: F set to F_max";
  } else {
    h = di_hertz_h(&hz, F);
    if (F > Fmax) note = "F > F_max: h(F) is on its decreasing branch";
  }
  theory_header(argc, argv, UNITS_SPEC "# law: h = (F/(pi Y)) [ln(K R pi Y/F) - C]; gz, printed-c1: K = 4/(1-sigma^2); impact: K = 1, C = (1+sigma)/4 "
         "(docs/theory.md 1.1); small-h form F = pi Y h/ln(4R/h)\n",
         "h,F,F_small_h,h_max,F_max,sigma,C,constant,note");
  di_tprintf(stdout, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%s\n", h, F, di_hertz_force_small(&hz, h), hmax, Fmax, hz.sigma,
         di_hertz_c(&hz), di_hertz_name(&hz), note);
  return 0;
}

/* ---- quasistatic (2D) ---- */
static const struct cli_opt qs_opts[] = {
  { "v", "LIST", "impact speeds in c, 0 < V <= 0.9 (e.g. 0.001,0.01 or 1e-4:0.3:8:log)" },
  { "A", "X", "dissipative constant A in R/c, X >= 0 (default 0)" },
  { "end", "force|h0", "end of contact: total force back to 0 (default) or h back to 0" },
  { "epsrel", "X", "odeiv2 relative tolerance, 1e-15 <= X <= 1e-3 (default 1e-12)" },
  { "law", "paper|impact", "elastic law: paper = ln(4R/h) as in eq. (2d-quasi) (default); impact = the contact law of an impact, ln(4R/h) -> L(h) = pi Y h/F(h) (docs/theory.md 1.1)" },
  { NULL, NULL, NULL },
};

static int sub_quasistatic(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory quasistatic", qs_opts, "--v LIST [--A X] [--end force|h0]", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  struct di_qs_opts o;
  di_qs_default(&o);
  double *v;
  int n;
  theory_list(&c, "v", 0.0, 0.9, &v, &n);
  o.A = cli_num(&c, "A", 0.0, 0.0, 1, 1e6, "a constant in R/c with 0 <= X <= 1e6, e.g. 0.1");
  o.end = theory_end(&c);
  o.epsrel = cli_num(&c, "epsrel", 1e-12, 1e-15, 1, 1e-3, "a tolerance 1e-15 <= X <= 1e-3");
  static struct di_hertz hz_imp;
  di_hertz_default(&hz_imp);
  hz_imp.constant = DI_HERTZ_IMPACT;
  const char *law = cli_str(&c, "law", "paper");
  if (strcmp(law, "impact") == 0) o.law = &hz_imp;
  else if (strcmp(law, "paper") != 0) cli_bad(&c, "--law: '%s' is not accepted; expected paper or impact", law);
  if (c.rc) {
    free(v);
    return cli_fail(&c);
  }
  char units[640];
  snprintf(units, sizeof units, UNITS_SPEC "# eq. (2d-quasi): M h'' = -pi Y (h + A h')/%s, A = %.17g R/c, end = %s; tau_law = pi sqrt(ln(4c/v))\n",
           o.law ? "L(h), L = pi Y h/F(h) of the contact law of an impact h = u [ln(R/u) - (1+sigma)/4] (beyond h_max = 0.2636 R: L = 1)" : "ln(4R/h)",
           o.A, o.end == DI_QS_END_H0 ? "h0" : "force");
  theory_header(argc, argv, units, "v,e,tau,h_max,t_hmax,tau_law,tau_over_law,steps");
  for (int i = 0; i < n; i++) {
    struct di_qs_result r;
    struct di_error err = { 0 };
    if ((rc = di_qs2d_run(v[i], &o, &r, &err))) {
      free(v);
      return cli_report("theory quasistatic", &err);
    }
    double tl = di_contact_time_law(v[i]);
    di_tprintf(stdout, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%zu\n", v[i], r.e, r.tau, r.h_max, r.t_hmax, tl, r.tau / tl, r.steps);
  }
  free(v);
  return 0;
}

/* ---- contact-time ---- */
static const struct cli_opt ct_opts[] = {
  { "v", "LIST", "impact speeds in c, 0 < V <= 0.9" },
  { NULL, NULL, NULL },
};

static int sub_contact_time(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory contact-time", ct_opts, "--v LIST", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  double *v;
  int n;
  theory_list(&c, "v", 0.0, 0.9, &v, &n);
  if (c.rc) return cli_fail(&c);
  theory_header(argc, argv,
         "# units: v in c, times in R/c. tau_ode: eq. (2d-quasi) at A = 0; tau_quad = 2 int_0^h* dh/sqrt(v^2 - 2U(h)/M);\n"
         "# tau_law = pi sqrt(ln(4c/v)) (leading log); tau_fit = 3.21758 sqrt(ln(4c/v)) (paper's fit to model A)\n",
         "v,tau_ode,tau_quad,tau_law,tau_fit,quad_over_law,fit_over_law,h_star");
  struct di_qs_opts o;
  di_qs_default(&o);
  for (int i = 0; i < n; i++) {
    struct di_qs_result r;
    struct di_error err = { 0 };
    double tq, hs;
    if ((rc = di_qs2d_run(v[i], &o, &r, &err)) || (rc = di_qs2d_tau_quad(v[i], &tq, &hs, &err))) {
      free(v);
      return cli_report("theory contact-time", &err);
    }
    double tl = di_contact_time_law(v[i]), tf = di_contact_time_fit(v[i]);
    di_tprintf(stdout, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[i], r.tau, tq, tl, tf, tq / tl, tf / tl, hs);
  }
  free(v);
  return 0;
}

struct sub {
  const char *name;
  int (*run)(int, char **);
  const char *help;
};

static const struct sub subs[] = {
  { "hertz", sub_hertz, "2D Hertz law h(F) and its inverse F(h), eq. (hertz)" },
  { "quasistatic", sub_quasistatic, "e(v), tau(v) of eq. (2d-quasi) for a given A" },
  { "contact-time", sub_contact_time, "elastic contact time: ODE, energy quadrature, pi sqrt(ln 4c/v), paper's fit" },
  { "thermal", theory_sub_thermal, "thermal-diffusion integral G(R/a), full vs the paper's estimate (section 5)" },
  { "plastic", theory_sub_plastic, "plastic scaling e ~ v^-1/3 (2D) and a power-law fit of (v, e) data" },
  { "quasistatic3d", theory_sub_quasistatic3d, "e(v) of the 3D eq. (oppenheim), with the v^(1/5) first-order law" },
  { NULL, NULL, NULL },
};

static void usage(FILE *fp)
{
  di_tprintf(fp, "usage: diskimpact theory SUB [options]\n\nsubcommands:\n");
  for (const struct sub *s = subs; s->name; s++) di_tprintf(fp, "  %-14s %s\n", s->name, s->help);
  di_tprintf(fp, "\n'diskimpact theory SUB --help' lists its options. Units: lengths R, speeds c, times R/c,\n"
              "forces per unit length M c^2/R (pi Y = 1), sigma = 1/3 unless stated.\n");
}

int cmd_theory(int argc, char **argv)
{
  if (argc < 3) {
    fprintf(stderr, "diskimpact theory: a subcommand is required: hertz, quasistatic, contact-time, thermal, plastic or quasistatic3d (see 'diskimpact theory --help')\n");
    return EXIT_BADINPUT;
  }
  if (strcmp(argv[2], "--help") == 0 || strcmp(argv[2], "-h") == 0) {
    usage(stdout);
    return 0;
  }
  for (const struct sub *s = subs; s->name; s++)
    if (strcmp(s->name, argv[2]) == 0) return s->run(argc, argv);
  fprintf(stderr, "diskimpact theory: unknown subcommand '%s'; expected hertz, quasistatic, contact-time, thermal, plastic or quasistatic3d\n", argv[2]);
  return EXIT_BADINPUT;
}
