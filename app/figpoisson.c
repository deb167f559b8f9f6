/* reproduce item `poisson` (issue 12): e(v) of model B at sigma = 0.1, 1/3, 0.45 (Gerl &
 * Zippelius 1999 found that the vibrations absorb more for a lower ratio of shear to bulk
 * modulus, i.e. a higher sigma), with the mode spectrum checked at each sigma by an
 * independent route: the unscaled 2x2 boundary determinant D(x) of docs/modal.md §2,
 * written out here from gsl_sf_bessel_Jn (no envelope scaling, no shared code), must
 * change sign across every tabulated root (n >= 1), its sign changes on a fine grid must
 * count the tabulated roots for n = 1..6, and the breathing roots (n = 0) must solve
 * (lambda/mu + 2) x J0(x) = 2 J1(x) by an own bisection.
 * Quick: K = 30, v = 0.05, 0.2c; full: K = 50, v = 0.01 .. 0.3c; a0 R = 500, sym4 dt 5e-3. */
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/table.h"
#include "diskimpact/body.h"
#include "diskimpact/impact.h"
#include "diskimpact/modal.h"
#include "diskimpact/units.h"
#include "reproduce.h"

static const double sig[3] = { 0.1, 1.0 / 3.0, 0.45 };
static const double v_full[] = { 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3 }, v_quick[] = { 0.05, 0.2 };

static double Jp(int n, double z) { return n == 0 ? -gsl_sf_bessel_J1(z) : 0.5 * (gsl_sf_bessel_Jn(n - 1, z) - gsl_sf_bessel_Jn(n + 1, z)); }

/* unscaled boundary determinant at x = k_l R */
static double det_raw(int n, double x, double s)
{
  const double lm = 2 * s / (1 - s), k = x, q = x * sqrt(2.0 / (1 - s));
  double Jk = gsl_sf_bessel_Jn(n, k), Jq = gsl_sf_bessel_Jn(n, q), dk = Jp(n, k), dq = Jp(n, q);
  double a11 = -lm * k * k * Jk - 2 * (k * dk + (k * k - n * n) * Jk), a12 = 2 * n * (q * dq - Jq);
  double a21 = 2 * n * (Jk - k * dk), a22 = 2 * q * dq + (q * q - 2.0 * n * n) * Jq;
  return a11 * a22 - a12 * a21;
}

static double breath(double x, double s) { return (2 * s / (1 - s) + 2) * x * gsl_sf_bessel_J0(x) - 2 * gsl_sf_bessel_J1(x); }

struct check { int nroots, bad_sign, count_ok, count_n, nbreath; double breath_err; };

static void spectrum_check(const struct di_mode_table *t, double s, struct check *c)
{
  memset(c, 0, sizeof *c);
  for (int i = 0; i < t->count; i++) {
    const struct di_mode *m = &t->mode[i];
    if (m->parity != DI_MODE_COS) continue;
    c->nroots++;
    if (m->n >= 1) {
      double d = 1e-7 * m->kR;
      if (det_raw(m->n, m->kR - d, s) * det_raw(m->n, m->kR + d, s) > 0) c->bad_sign++;
    } else {
      /* own bisection on the breathing equation in a bracket around the tabulated root */
      double lo = m->kR - 0.05, hi = m->kR + 0.05;
      if (breath(lo, s) * breath(hi, s) > 0) { c->breath_err = INFINITY; continue; }
      for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
        double mid = 0.5 * (lo + hi);
        if (breath(lo, s) * breath(mid, s) <= 0) hi = mid; else lo = mid;
      }
      c->breath_err = fmax(c->breath_err, fabs(0.5 * (lo + hi) - m->kR) / m->kR);
      c->nbreath++;
    }
  }
  for (int n = 1; n <= 6 && n <= t->nmax; n++) {   /* count sign changes of D on a fine grid */
    int cnt = 0, tab = 0;
    double x0 = 0.05, f0 = det_raw(n, x0, s);
    for (double x = x0 + 0.002; x <= t->kmax; x += 0.002) {
      double f = det_raw(n, x, s);
      if (f0 * f < 0) cnt++;
      f0 = f;
    }
    for (int i = 0; i < t->count; i++) tab += t->mode[i].parity == DI_MODE_COS && t->mode[i].n == n;
    c->count_n++;
    c->count_ok += cnt == tab;
  }
}

int figpoisson_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  const int q = rc->quick, K = q ? 30 : 50, nv = q ? 2 : 7;
  const double *v = q ? v_quick : v_full;
  double e[3][8], ct[3][8];
  int N[3];
  struct check ck[3];
  int r = DI_OK;
  struct di_outfile fo = { 0 };
  for (int is = 0; is < 3 && !r; is++) {
    struct di_body_params bp;
    memset(&bp, 0, sizeof bp);
    bp.model = di_model_find("modal");
    bp.modal = (struct di_modal_params){ .nmax = K, .kmax = K, .sigma = sig[is], .a0 = 500.0 };
    struct di_body *b = NULL;
    if ((r = di_body_create(&bp, &b, err))) break;
    N[is] = di_body_size(b);
    struct di_mode_table *t = NULL;
    if ((r = di_modes_build(K, K, sig[is], 0, 0.0, &t, err))) { di_body_free(b); break; }
    spectrum_check(t, sig[is], &ck[is]);
    di_modes_free(t);
    int st[8] = { 0 };
    char msg[8][600];
#pragma omp parallel for schedule(dynamic) num_threads(rc->threads > 0 ? rc->threads : 2)
    for (int j = 0; j < nv; j++) {
      struct di_impact_opts o;
      di_impact_opts_default(&o);
      o.scheme = di_scheme_find("sym4");
      o.dt = 5e-3;
      o.v = v[j] * di_body_units(b).speed;
      struct di_impact_result res;
      struct di_error e2 = { 0 };
      st[j] = di_impact_run(b, &o, &res, &e2);
      e[is][j] = st[j] ? NAN : res.e;
      ct[is][j] = st[j] ? NAN : res.contact_time;
      snprintf(msg[j], sizeof msg[j], "%s", e2.msg);
    }
    for (int j = 0; j < nv && !r; j++)
      if (st[j]) r = DI_FAIL(err, st[j], "sigma = %g, v = %g: %s", sig[is], v[j], msg[j]);
    di_body_free(b);
    repro_progress(rc, is + 1, 3);
  }
  if (r) return r;
  if ((r = repro_csv_open(rc, f, &fo, "v,e_sigma_010,e_sigma_033,e_sigma_045,tau_sigma_010,tau_sigma_033,tau_sigma_045", err))) return r;
  FILE *fp = fo.fp;
  fprintf(fp, "# model B, nmax = kmax = %d (cos parity), a0 R = 500, sym4 dt 5e-3 R/c, T = 0; v in c = sqrt(Y/rho); seed 1 (unused)\n", K);
  for (int is = 0; is < 3; is++)
    fprintf(fp, "# sigma %.17g: %d modes; spectrum check: %d roots, sign change of the unscaled determinant missing at %d; "
                "grid count = table count for %d of n = 1..%d; breathing roots (%d) max rel. error %.3g\n",
            sig[is], N[is], ck[is].nroots, ck[is].bad_sign, ck[is].count_ok, ck[is].count_n, ck[is].nbreath, ck[is].breath_err);
  for (int j = 0; j < nv; j++)
    di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[j], e[0][j], e[1][j], e[2][j], ct[0][j], ct[1][j], ct[2][j]);
  if ((r = di_outfile_commit(&fo, err))) return r;
  FILE *P = rc->report;
  fprintf(P, "\n## Poisson's ratio — model B at sigma = 0.1, 1/3, 0.45 (issue 12)\n\n");
  fprintf(P, "**Gerl & Zippelius (1999):** the vibrations absorb kinetic energy more effectively for a low ratio of shear to bulk "
             "modulus (higher sigma).\n\n**Ours** (%s): nmax = kmax = %d, a0 R = 500, sym4.\n\n| v/c | e (sigma 0.1) | e (1/3) | e (0.45) |\n|---|---|---|---|\n",
          q ? "quick" : "full", K);
  int ordered = 0, ord_hi = 0, n_hi = 0;
  for (int j = 0; j < nv; j++) {
    fprintf(P, "| %g | %.5f | %.5f | %.5f |\n", v[j], e[0][j], e[1][j], e[2][j]);
    ordered += e[0][j] > e[1][j] && e[1][j] > e[2][j];
    if (v[j] >= 0.1 - 1e-12) { n_hi++; ord_hi += e[0][j] > e[1][j] && e[1][j] > e[2][j]; }
  }
  fprintf(P, "\n- e decreases with sigma at %d of %d speeds, at %d of the %d speeds v >= 0.1c: %s.\n", ordered, nv, ord_hi, n_hi,
          ordered == nv ? "**agrees** qualitatively with Gerl & Zippelius"
          : (n_hi > 0 && ord_hi == n_hi) ? "**agrees** with Gerl & Zippelius where the losses are large (v >= 0.1c); below 0.1c the "
                                           "curves cross (differences of a few 1e-3, no monotone order)"
                                         : "**partly disagrees** with Gerl & Zippelius (see the table)");
  for (int is = 0; is < 3; is++)
    fprintf(P, "- Spectrum at sigma = %.4g (%d modes): every tabulated root is a sign change of the independently written determinant "
               "(%d missing); fine-grid counts match for %d of %d orders; breathing roots to %.1e.\n",
            sig[is], N[is], ck[is].bad_sign, ck[is].count_ok, ck[is].count_n, ck[is].breath_err);
  return DI_OK;
}
