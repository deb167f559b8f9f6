/* diskimpact contact: the 2D contact law of an impact measured on the models themselves
 * (issue 12, docs/theory.md §1.1).  A free disk held against the wall by a uniform field g
 * (the Fig. 4 set-up) is relaxed to rest (diskimpact/static.h); u = F/(pi Y) = g R (SPEC
 * units), h = approach of the COM to the contact with the wall's give removed, and
 *   C_eff = ln(4R/u) - h/u
 * is the constant of the form h = u [ln(4R/u) - C_eff], to compare with the derived
 * ln 4 + (1+sigma)/4 (impact law) and the printed 1 + sigma + ln(1 - sigma^2) (gz).
 * Model B: K = nmax = kmax list, extrapolated linearly in 1/sqrt(N), at each a0; model A
 * (linear springs, a0 R fixed): radii list at theta = 0 and 30 deg (mirror-symmetric, no
 * torque on the linearised rotation mode), averaged, extrapolated linearly in d0/R. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "diskimpact/table.h"
#include "commands.h"
#include "diskimpact/body.h"
#include "diskimpact/extrapolate.h"
#include "diskimpact/io.h"
#include "diskimpact/static.h"
#include "diskimpact/theory.h"

static const struct cli_opt contact_opts[] = {
  { "model", "lattice|modal", "model A (linear springs) or model B (default modal)" },
  { "u", "LIST", "loads u = F/(pi Y R) = g R/c^2 (default 0.005,0.01,0.02)" },
  { "nk", "LIST", "model B cutoffs K (default 30,40,50,60)" },
  { "radius", "LIST", "model A radii in d0 (default 20,40,60)" },
  { "a0R", "X", "wall stiffness a0 R (default 5000: give << compression)" },
  { "threads", "K", "OpenMP threads (default: all cores)" },
  { NULL, NULL, NULL },
};

struct ccell { double par, th, u, Ceff, h, F, Cdisp, hdisp; int N, status; char msg[600]; };

/* Model A, displacement route: h = sum_k w_k (u_y,k + x0_k^2/(2R)) - mean u_y, w_k = the wall-force weights
 * of the points, u = q - (rest lattice at the start); for a flat contact u_y + x0^2/(2R) is the same for every
 * contact point (= u_y at the contact centre), so h is the approach of the COM with no reference to where the
 * discrete rim was at rest. */
static double h_disp(const struct di_lattice *L, const double *q, double y_shift)
{
  const int N = L->npoints;
  double ybar = 0, W = 0, S = 0, R = L->par.radius;
  for (int k = 0; k < N; k++) ybar += q[N + k] - (L->y0[k] + y_shift);
  ybar /= N;
  for (int k = 0; k < N; k++) {
    double w = exp(-L->body.a0 * q[N + k]);
    if (w == 0) continue;
    W += w;
    S += w * (q[N + k] - (L->y0[k] + y_shift) + L->x0[k] * L->x0[k] / (2 * R));
  }
  return S / W - ybar;
}

int cmd_contact(int argc, char **argv)
{
  struct cli c;
  int rc = cli_parse(&c, "contact", contact_opts, "[--model modal|lattice] [--u LIST] [--nk LIST | --radius LIST] [--a0R X]", argc, argv, 2);
  if (rc) return rc < 0 ? 0 : rc;
  struct di_error err = { 0 };
  const char *mn = cli_str(&c, "model", "modal");
  int lattice = strcmp(mn, "lattice") == 0;
  if (!lattice && strcmp(mn, "modal") != 0) cli_bad(&c, "--model: '%s' is not accepted; expected modal or lattice", mn);
  double a0R = cli_num(&c, "a0R", 5000.0, 0.0, 0, 1e7, "a positive wall stiffness a0 R");
  int threads = (int)cli_int(&c, "threads", 0, 1, 1024);
  double *u = NULL, *par = NULL;
  int nu = 0, np = 0;
  if (!c.rc && di_parse_list("--u", cli_str(&c, "u", "0.005,0.01,0.02"), 0.0, 0.2, &u, &nu, &err)) cli_bad(&c, "%s", err.msg);
  if (!c.rc && lattice && cli_has(&c, "nk")) cli_bad(&c, "--nk applies to --model modal");
  if (!c.rc && !lattice && cli_has(&c, "radius")) cli_bad(&c, "--radius applies to --model lattice");
  if (!c.rc && di_parse_list(lattice ? "--radius" : "--nk", lattice ? cli_str(&c, "radius", "20,40,60") : cli_str(&c, "nk", "30,40,50,60"),
                             lattice ? 4.0 : 4.0, lattice ? 2000.0 : 400.0, &par, &np, &err))
    cli_bad(&c, "%s", err.msg);
  if (!c.rc && np < 2) cli_bad(&c, "%s needs at least 2 values", lattice ? "--radius" : "--nk");
  if (c.rc) { free(u); free(par); return cli_fail(&c); }
  const int nth = lattice ? 2 : 1, nc = nu * np * nth;
  struct ccell *x = calloc((size_t)nc, sizeof *x);
  if (threads > 0) omp_set_num_threads(threads);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = nc - 1; k >= 0; k--) {   /* largest bodies first */
    struct ccell *y = &x[k];
    y->u = u[k % nu];
    y->par = par[(k / nu) % np];
    y->th = lattice ? 30.0 * (k / (nu * np)) : 0.0;
    struct di_body_params bp;
    memset(&bp, 0, sizeof bp);
    if (lattice) {
      bp.model = di_model_find("lattice");
      bp.lattice = (struct di_lattice_params){ .radius = y->par, .theta = y->th * M_PI / 180.0, .a0 = a0R / y->par,
                                               .wall = DI_WALL_ALL, .springs = DI_SPRINGS_LINEAR };
    } else {
      bp.model = di_model_find("modal");
      bp.modal = (struct di_modal_params){ .nmax = (int)y->par, .kmax = y->par, .sigma = 1.0 / 3.0, .a0 = a0R };
    }
    struct di_error e2 = { 0 };
    struct di_body *b = NULL;
    y->status = di_body_create(&bp, &b, &e2);
    if (!y->status) {
      const double R = b->radius, cc = b->c;
      struct di_static_opts o = { .g = y->u * cc * cc / R, .dt = lattice ? 0.1 : 5e-3 * fmin(1.0, 500.0 / a0R),
                                  .gamma = 0.5 * cc / R, .tmax = 4000.0 * R / cc, .tol = lattice ? 1e-8 : 1e-9 };
      struct di_static_result r;
      double *qf = lattice ? malloc(sizeof(double) * (b->n + DI_PAD)) : NULL;
      o.q_final = qf;
      y->status = di_static_compress(b, &o, &r, &e2);
      if (!y->status) {
        const double piY = b->mass * cc * cc / (R * R);   /* pi Y = M c^2/R^2 */
        double uu = r.force / piY / R;
        y->h = r.h / R;
        y->F = uu;
        y->Ceff = log(4.0 / uu) - y->h / uu;
        if (lattice) {
          const struct di_lattice *L = (const struct di_lattice *)b;
          double ymin0 = INFINITY;
          for (int kk = 0; kk < L->npoints; kk++) ymin0 = fmin(ymin0, L->y0[kk]);
          /* the start (init_state, v = 0) puts the rest lattice at y0 - ymin0 + y_gap; only differences matter:
           * the shift cancels between the weighted mean and the mean */
          y->hdisp = h_disp(L, qf, -ymin0) / R;
          y->Cdisp = log(4.0 / uu) - y->hdisp / uu;
        }
      }
      free(qf);
      y->N = di_body_size(b);
      di_body_free(b);
    }
    if (y->status) snprintf(y->msg, sizeof y->msg, "%s", e2.msg);
  }
  for (int k = 0; k < nc; k++)
    if (x[k].status) { rc = DI_FAIL(&err, x[k].status, "%g: %s", x[k].par, x[k].msg); goto fail; }
  struct di_hertz hz;
  di_hertz_default(&hz);
  hz.constant = DI_HERTZ_IMPACT;
  const double C_imp = log(4.0) + di_hertz_c(&hz), C_gz = 1.0 + 1.0 / 3.0 + log(1.0 - 1.0 / 9.0);
  di_table_begin(stdout, lattice ? "u,R_d0,theta_deg,N,h_over_R,C_eff,h_disp_over_R,C_eff_disp" : "u,K,N,h_over_R,C_eff", argc, argv);
  printf("# model %s, a0 R %g, sigma 1/3, static relaxation (damped splitting), C_eff = ln(4R/u) - h/u;\n"
         "# theory: impact law ln 4 + (1+sigma)/4 = %.6f, printed gz law 1 + sigma + ln(1-sigma^2) = %.6f\n",
         lattice ? "lattice (A, linear springs; theta 0 and 30 deg averaged)" : "modal (B)", a0R, C_imp, C_gz);
  for (int k = 0; k < nc; k++) {
    if (lattice) printf("%g,%g,%g,%d,%.10g,%.6f,%.10g,%.6f\n", x[k].u, x[k].par, x[k].th, x[k].N, x[k].h, x[k].Ceff, x[k].hdisp, x[k].Cdisp);
    else printf("%g,%g,%d,%.10g,%.6f\n", x[k].u, x[k].par, x[k].N, x[k].h, x[k].Ceff);
  }
  double xs[64], ys[64], Cu[64];
  for (int i = 0; i < nu && i < 64; i++) {
    int m = 0;
    for (int j = 0; j < np && j < 64; j++) {
      double s = 0;
      for (int t = 0; t < nth; t++) s += lattice ? x[t * nu * np + j * nu + i].Cdisp : x[t * nu * np + j * nu + i].Ceff;
      xs[m] = lattice ? 1.0 / par[j] : 1.0 / sqrt((double)x[j * nu + i].N);
      ys[m++] = s / nth;
    }
    struct di_linfit f;
    if ((rc = di_linfit(xs, ys, NULL, (size_t)m, &f, &err))) goto fail;
    Cu[i] = f.c0;
    printf("# u %g: C_eff%s extrapolated (%s -> 0, linear) = %.4f +- %.2g (slope %.4g)\n", u[i], lattice ? " (displacement route)" : "", lattice ? "d0/R" : "1/sqrt(N)", f.c0,
           f.c0_err, f.c1);
  }
  if (nu >= 2) {
    struct di_linfit f;
    if ((rc = di_linfit(u, Cu, NULL, (size_t)nu, &f, &err))) goto fail;
    printf("# u -> 0 (linear in u): C = %.4f +- %.2g; impact law %.4f, gz %.4f\n", f.c0, f.c0_err, C_imp, C_gz);
  }
  free(x); free(u); free(par);
  return 0;
fail:
  free(x); free(u); free(par);
  return cli_report("contact", &err);
}
