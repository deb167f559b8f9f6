/* diskimpact theory thermal | plastic | quasistatic3d (library: diskimpact/theory.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "diskimpact/io.h"
#include "diskimpact/theory.h"
#include "theory_cmd.h"

/* ---- thermal ---- */
static const struct cli_opt th_opts[] = {
  { "Rhat", "LIST", "R/a values, 1 < X <= 1e8 (e.g. 10,100,1000)" },
  { "domain", "flat|tangent", "flat: disk cut by the contact chord (default); tangent: undeformed disk (Fig. 10)" },
  { "epsrel", "X", "quadrature relative tolerance, 1e-12 <= X <= 1e-2 (default 1e-10)" },
  { "direct", NULL, "also the direct (x, y) quadrature with the strip |x| < a / outer split (slower)" },
  { NULL, NULL, NULL },
};

int theory_sub_thermal(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory thermal", th_opts, "--Rhat LIST [--domain flat|tangent] [--direct]", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  double *R;
  int n;
  theory_list(&c, "Rhat", 1.0, 1e8, &R, &n);
  const char *ds = cli_str(&c, "domain", "flat");
  enum di_thermal_domain d = DI_THERMAL_FLAT;
  if (strcmp(ds, "tangent") == 0) d = DI_THERMAL_TANGENT;
  else if (strcmp(ds, "flat") != 0) cli_bad(&c, "--domain: '%s' is not accepted; expected flat or tangent", ds);
  double eps = cli_num(&c, "epsrel", 1e-10, 1e-12, 1, 1e-2, "a tolerance 1e-12 <= X <= 1e-2");
  int direct = cli_has(&c, "direct");
  if (c.rc) {
    free(R);
    return cli_fail(&c);
  }
  char units[1024];
  snprintf(units, sizeof units,
           "# G(R/a) = int_D |grad^(sigma_ii/p0)|^2 dx^ dy^ (dimensionless, x^ = x/a), domain %s; E_dot = -(kappa_T T0 alpha^2 p0^2/(4 Cp^2)) G\n"
           "#   = -gamma kappa_T T0 Y alpha^2 F/(Cp^2 (1-sigma^2) R) with gamma = G/(4 pi^2) (a from eq. (a6) as printed)\n"
           "# G_est: paper's inner+outer approximation with consistent prefactors, 8 (a14) + 2 I(a18); G_paper = 4 pi^2 gamma0 = %.10g\n",
           d == DI_THERMAL_FLAT ? "flat" : "tangent", di_thermal_g_paper());
  theory_header(argc, argv, units, "Rhat,G,G_err,G_strip,G_outer,G_est,G_paper,G_over_est,G_over_paper,gamma,gamma0_paper");
  for (int i = 0; i < n; i++) {
    struct di_thermal_g g, gd = { NAN, NAN, NAN, NAN };
    struct di_error err = { 0 };
    if ((rc = di_thermal_g_mapped(R[i], d, eps, &g, &err)) ||
        (direct && (rc = di_thermal_g_direct(R[i], d, fmax(eps, 1e-9), &gd, &err)))) {
      free(R);
      return cli_report("theory thermal", &err);
    }
    double ge = di_thermal_g_estimate(R[i]), gp = di_thermal_g_paper();
    di_tprintf(stdout, "%.17g,%.17g,%.3g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", R[i], g.G, g.G_err, gd.G_strip, gd.G_outer, ge,
           gp, g.G / ge, g.G / gp, g.G / (4 * M_PI * M_PI), di_thermal_gamma0_paper());
  }
  free(R);
  return 0;
}

/* ---- plastic ---- */
static const struct cli_opt pl_opts[] = {
  { "dim", "2|3", "dimension of the scaling law (default 2)" },
  { "v", "LIST", "optional: impact speeds (> 0) of data to fit e ~ v^-alpha" },
  { "e", "LIST", "optional: restitution coefficients (> 0), same count as --v" },
  { NULL, NULL, NULL },
};

int theory_sub_plastic(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory plastic", pl_opts, "[--dim 2|3] [--v LIST --e LIST]", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  long dim = cli_int(&c, "dim", 2, 2, 3);
  double *v = NULL, *e = NULL;
  int nv = 0, ne = 0;
  if (cli_has(&c, "v") || cli_has(&c, "e")) {
    theory_list(&c, "v", 0.0, 1e300, &v, &nv);
    theory_list(&c, "e", 0.0, 1e300, &e, &ne);
    if (!c.rc && nv != ne) cli_bad(&c, "--v and --e must have the same number of values (got %d and %d)", nv, ne);
    if (!c.rc && nv < 3) cli_bad(&c, "--v/--e: need at least 3 points to fit an exponent with its error");
  }
  if (c.rc) {
    free(v);
    free(e);
    return cli_fail(&c);
  }
  struct di_plastic_scaling s;
  struct di_error err = { 0 };
  di_plastic_scaling((int)dim, &s, &err);
  theory_header(argc, argv,
         "# section 6, dimensional analysis (Johnson 1985): e ~ v^exponent; the fit is least squares of ln e on ln v (gsl_fit_linear),\n"
         "# alpha_err from the scatter; the paper observes e ~ v^-1.2 above the critical speed (model A)\n",
         "dim,exponent,form,fit_alpha,fit_alpha_err,fit_prefactor,n_points");
  double alpha = NAN, aerr = NAN, pref = NAN;
  if (nv && (rc = di_fit_power(v, e, (size_t)nv, &alpha, &aerr, &pref, &err))) {
    free(v);
    free(e);
    return cli_report("theory plastic", &err);
  }
  di_tprintf(stdout, "%ld,%.17g,\"%s\",%.17g,%.17g,%.17g,%d\n", dim, s.exponent, s.form, alpha, aerr, pref, nv);
  free(v);
  free(e);
  return 0;
}

/* ---- quasistatic3d ---- */
static const struct cli_opt q3_opts[] = {
  { "v", "LIST", "impact speeds, 0 < V <= 1e3 (units: lengths L, times T with k_h in L^-1/2 T^-2)" },
  { "A", "X", "dissipative constant A_h in T, X >= 0 (default 0)" },
  { "k", "K", "Hertz constant k_h of eq. (3), K > 0 (default 1)" },
  { "end", "force|h0", "end of contact: force back to 0 (default) or h back to 0 (as in Ramirez 1999)" },
  { NULL, NULL, NULL },
};

int theory_sub_quasistatic3d(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "theory quasistatic3d", q3_opts, "--v LIST [--A X] [--k K] [--end force|h0]", argc, argv, 3);
  if (rc) return rc < 0 ? 0 : rc;
  struct di_qs_opts o;
  di_qs_default(&o);
  double *v;
  int n;
  theory_list(&c, "v", 0.0, 1e3, &v, &n);
  o.A = cli_num(&c, "A", 0.0, 0.0, 1, 1e6, "a constant with 0 <= X <= 1e6, e.g. 0.01");
  o.k = cli_num(&c, "k", 1.0, 0.0, 0, 1e12, "a Hertz constant K > 0, e.g. 1");
  o.end = theory_end(&c);
  if (c.rc) {
    free(v);
    return cli_fail(&c);
  }
  char units[512];
  snprintf(units, sizeof units,
           "# eq. (oppenheim): h'' = -k_h (h^{3/2} + A_h sqrt(h) h'), k_h = %.17g, A_h = %.17g, end = %s; lengths L, times T, speeds L/T\n"
           "# first order: 1 - e = C1 A k^{2/5} v^{1/5}, C1 = %.12g\n",
           o.k, o.A, o.end == DI_QS_END_H0 ? "h0" : "force", di_qs3d_c1());
  theory_header(argc, argv, units, "v,e,one_minus_e,first_order,tau,h_max");
  for (int i = 0; i < n; i++) {
    struct di_qs_result r;
    struct di_error err = { 0 };
    if ((rc = di_qs3d_run(v[i], &o, &r, &err))) {
      free(v);
      return cli_report("theory quasistatic3d", &err);
    }
    di_tprintf(stdout, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[i], r.e, 1 - r.e, di_qs3d_c1() * o.A * pow(o.k, 0.4) * pow(v[i], 0.2), r.tau,
           r.h_max);
  }
  free(v);
  return 0;
}

