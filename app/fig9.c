/* Fig. 9: v_cr against T (model A) with the linear fit; the searches: fig89.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/critical.h"
#include "diskimpact/table.h"
#include "diskimpact/lattice.h"
#include "diskimpact/theory.h"
#include "reproduce.h"
#include "fig89.h"

/* ---------------- Fig. 9 ---------------- */

int fig9_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err)
{
  struct f89 *E = &g89;
  int r = f89_ensure(rc, E, DI_CRIT_EDROP, 0, err);
  if (!r) r = f89_ensure(rc, E, DI_CRIT_FLIPS, 0, err);
  if (r) return r;
  double a[2], b[2], sa[2], sb[2], cab[2], chi[2];
  int n[2];
  for (int c = 0; c < 2; c++) {
    double T[F89_MAXT], v[F89_MAXT];
    n[c] = 0;
    for (int i = 0; i < E->nT; i++)
      if (E->res[c][i].bracketed) { T[n[c]] = E->T[i]; v[n[c]++] = E->res[c][i].v_cr; }
    a[c] = b[c] = sa[c] = sb[c] = cab[c] = chi[c] = NAN;
    struct di_error e2 = { 0 };
    if (n[c] >= 2) di_critical_fit_linear(T, v, n[c], &a[c], &b[c], &sa[c], &sb[c], &cab[c], &e2);
    /* rms residual of the fit against the bisection half-width */
    double ss = 0;
    for (int i = 0; i < n[c]; i++) ss += (v[i] - a[c] * T[i] - b[c]) * (v[i] - a[c] * T[i] - b[c]);
    chi[c] = n[c] ? sqrt(ss / n[c]) : NAN;
  }
  /* the fits, printed on the plot */
  for (int c = 0; c < 2; c++)
    if (isfinite(a[c]) && isfinite(b[c]))
      repro_gp_var(rc, "a_%s=%.6g; a_%s_err=%.3g; b_%s=%.6g; b_%s_err=%.3g", c == DI_CRIT_EDROP ? "edrop" : "flips", a[c],
                   c == DI_CRIT_EDROP ? "edrop" : "flips", sa[c], c == DI_CRIT_EDROP ? "edrop" : "flips", b[c],
                   c == DI_CRIT_EDROP ? "edrop" : "flips", sb[c]);
  struct di_outfile fo = { 0 };
  if ((r = repro_csv_open(rc, f, &fo, "T,vcr_edrop,lo_edrop,hi_edrop,evals_edrop,vcr_flips,lo_flips,hi_flips,evals_flips,fit_edrop,fit_flips", err))) return r;
  FILE *fp = fo.fp;
  f89_csv_params(rc, fp, E);
  for (int c = 1; c >= 0; c--)
    di_tprintf(fp, "# fit %s: v_cr/c = a T/T0 + b (gsl_fit_linear, unweighted, errors from the scatter): a %.17g +- %.17g, b %.17g +- %.17g, "
                "cov %.17g, rms residual %.17g c, n %d\n", c == DI_CRIT_EDROP ? "edrop" : "flips", a[c], sa[c], b[c], sb[c], cab[c], chi[c], n[c]);
  for (int i = 0; i < E->nT; i++) {
    const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][i], *p = &E->res[DI_CRIT_FLIPS][i];
    di_tprintf(fp, "%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%d,%.17g,%.17g\n", E->T[i], q->bracketed ? q->v_cr : NAN, q->v_lo, q->v_hi,
            q->nevals, p->bracketed ? p->v_cr : NAN, p->v_lo, p->v_hi, p->nevals, a[1] * E->T[i] + b[1], a[0] * E->T[i] + b[0]);
  }
  if ((r = di_outfile_commit(&fo, err))) return r;
  FILE *R = rc->report;
  di_tprintf(R, "\n## Fig. 9 — critical velocity against temperature (model A)\n\n");
  di_tprintf(R, "**Paper:** \"the critical velocity seems to obey a linear function of T\", v_cr/c = a T/T0 + b fitted between T/T0 = 0.02 "
             "and 0.05 (the values of a and b are not printed); \"the data is not on the function for both slow and fast impacts\".\n\n");
  di_tprintf(R, "**Ours** (%s): same ensembles as Fig. 8 (R = %g d0, %d points, %d samples, theta = 0, a0 = 100/d0), bisection to %g c. Two operational "
             "definitions: **edrop** = %s — the paper's \"abrupt decrease of COR\", used for Fig. 8; **flips** = %s — the plastic onset "
             "(Fig. 9's caption). Search time (summed over the parallel jobs; ensembles shared between the criteria are run once): edrop %.0f s, flips %.0f s.\n\n", rc->quick ? "quick" : "full", E->radius, E->npoints, E->samples, E->tol,
          f89_crit_def(DI_CRIT_EDROP), f89_crit_def(DI_CRIT_FLIPS), E->t_search[DI_CRIT_EDROP], E->t_search[DI_CRIT_FLIPS]);
  int nfb = 0;
  for (int c = 0; c < 2; c++)
    for (int i = 0; i < E->nT; i++) nfb += E->res[c][i].guess_fallback;
  di_tprintf(R, "Ensembles and T = 0 references run: %ld (%ld impacts, Fig. 8's scan included), reused from the memo: %ld (shared "
             "bisection levels of both criteria, e0(v) for every T). Searches started from a guess that fell back to the whole "
             "bracket: %d.\n\n", E->memo.misses, E->memo.impacts, E->memo.hits, nfb);
  long tot[2] = { 0, 0 }, tscan = 0;
  for (int i = 0; i < E->nT; i++) { tot[0] += E->imp_search[0][i]; tot[1] += E->imp_search[1][i]; tscan += E->imp_scan[i]; }
  di_tprintf(R, "Impacts by stage: edrop searches %ld, flips searches %ld (speeds edrop did not evaluate; each ensemble "
             "stopped once decided), Fig. 8 scan %ld, T = 0 references %ld; per T (edrop/flips/scan):", tot[1], tot[0], tscan, E->imp_ref);
  for (int i = 0; i < E->nT; i++)
    di_tprintf(R, " %g: %ld/%ld/%ld", E->T[i], E->imp_search[DI_CRIT_EDROP][i], E->imp_search[DI_CRIT_FLIPS][i], E->imp_scan[i]);
  di_tprintf(R, ".\n\n");
  di_tprintf(R, "| T/T0 | v_cr/c edrop [bracket] | v_cr/c flips [bracket] |\n|---|---|---|\n");
  for (int i = 0; i < E->nT; i++) {
    const struct di_critical_result *q = &E->res[DI_CRIT_EDROP][i], *p = &E->res[DI_CRIT_FLIPS][i];
    di_tprintf(R, "| %g | %.4f [%.4f, %.4f] | %.4f [%.4f, %.4f] |\n", E->T[i], q->v_cr, q->v_lo, q->v_hi, p->v_cr, p->v_lo, p->v_hi);
  }
  for (int c = 1; c >= 0; c--)
    di_tprintf(R, "\n- Fit (%s, %d temperatures): **v_cr/c = (%.3f ± %.3f) T/T0 + (%.4f ± %.4f)**; rms residual %.4f c against a bisection "
               "half-width %.4f c. %s", c == DI_CRIT_EDROP ? "edrop" : "flips", n[c], a[c], sa[c], b[c], sb[c], chi[c], E->tol / 2,
            !(n[c] >= 3) ? "Too few temperatures for errors." :
            chi[c] < E->tol ? "**Agrees**: linear within the resolution of the search (rms residual below the final bracket width)." :
                                  "Linear only roughly: the residuals exceed the bracket width (the largest residuals show which T leave the line; the paper too says the data leave it for slow and fast impacts).");
  di_tprintf(R, "\n- Slope: v_cr %s with T (a = %.3f edrop, %.3f flips); the paper's text gives no sign or values, only the linear "
             "form — a hotter lattice flipping at lower speed is the physical expectation.\n",
          a[1] < 0 && a[0] < 0 ? "decreases" : "does not decrease under both criteria", a[1], a[0]);
  return DI_OK;
}
