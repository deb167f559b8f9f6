/* Ensemble statistics (diskimpact/ensemble.h) against values worked out by
 * hand for a small table of sweep rows, and the unit boundary (units.h)
 * against the README definitions on both models' bodies. */
#include <math.h>
#include <string.h>

#include "diskimpact/body.h"
#include "diskimpact/defaults.h"
#include "diskimpact/ensemble.h"
#include "diskimpact/units.h"
#include "test_util.h"

static void row(struct di_sweep_row *r, double e, double tau, int defects, int dmax, double eerr)
{
  memset(r, 0, sizeof *r);
  r->done = 1;
  r->res.e = e;
  r->res.contact_time = tau;
  r->res.defects = defects;
  r->res.defects_max = dmax;
  r->res.energy_error = eerr;
}

static void test_stats(void)
{
  /* 2 speeds x 2 orientations x 3 samples; speed 0: e = 0.7, 0.8, 0.9, 1.1 ok, one failed, one not run */
  struct di_sweep_row r[12];
  row(&r[0], 0.7, 2.0, 0, 0, 1e-9);
  row(&r[1], 0.8, 4.0, 2, 3, 1e-8);
  row(&r[2], 0.9, 6.0, 0, 1, 1e-10);
  row(&r[3], 1.1, 8.0, 1, 1, 1e-9);
  row(&r[4], 0.5, 1.0, 0, 0, 0.0);
  r[4].status = DI_ENUMERIC;
  row(&r[5], 0.5, 1.0, 0, 0, 0.0);
  r[5].done = 0;
  for (int k = 6; k < 12; k++) row(&r[k], 0.5, 1.0, -1, -1, 0.0);   /* speed 1: a model without defects */
  struct di_sweep_spec s;
  memset(&s, 0, sizeof s);
  s.nv = 2;
  s.ntheta = 2;
  s.samples = 3;
  struct di_ensemble_opts o;
  di_ensemble_opts_default(&o);
  o.time_unit = 2.0;
  o.count_missing = 1;
  struct di_ensemble st;
  struct di_error err = { 0 };
  test_true(di_ensemble_speed(&s, r, 0, &o, &st, &err) == 0, "speed 0 computed");
  test_true(st.n == 4 && st.n_failed == 1 && st.n_missing == 1, "n = 4 ok, 1 failed, 1 missing");
  /* mean 0.875; sample variance = sum (e - m)^2 / 3 = (0.030625+0.005625+0.000625+0.050625)/3 */
  const double sd = sqrt((0.030625 + 0.005625 + 0.000625 + 0.050625) / 3.0);
  test_rel(st.e_mean, 0.875, 1e-14, "e mean");
  test_rel(st.e_std, sd, 1e-13, "e sample std (n - 1)");
  test_rel(st.e_sem, sd / 2.0, 1e-13, "sem = std/sqrt(4)");
  test_true(st.e_min == 0.7 && st.e_max == 1.1 && st.n_gt1 == 1, "min, max, one e > 1");
  test_rel(st.tau_mean, 2.5, 1e-14, "contact time mean in the given unit (5 / 2)");
  test_true(st.n_plastic == 2 && st.n_plastic_during == 3 && st.n_elastic == 2, "plastic 2, during 3, elastic 2");
  test_rel(st.elastic_mean, 0.8, 1e-14, "elastic-only mean (0.7, 0.9)");
  test_rel(st.defects_mean, 0.75, 1e-14, "defect mean 3/4");
  test_rel(st.energy_error_max, 1e-8, 1e-14, "largest energy error");
  o.min_defects = 2;
  di_ensemble_speed(&s, r, 0, &o, &st, &err);
  test_true(st.n_plastic == 1, "min_defects 2: one plastic task");
  test_true(di_ensemble_cell(&s, r, 0, 1, &o, &st, &err) == 0 && st.n == 1 && st.n_failed == 1 && st.n_missing == 1,
            "cell (0, 1): rows 3..5");
  test_true(isnan(st.e_std) && isnan(st.e_sem), "spread of one value is NaN");
  di_ensemble_speed(&s, r, 1, &o, &st, &err);
  test_true(st.n == 6 && isnan(st.defects_mean) && st.n_plastic == 0, "model without defects: defect mean NaN");
  test_true(st.e_std == 0.0, "equal values: std 0");
  long cnt[4];
  double lo, hi, w;
  int nb, n;
  test_true(di_ensemble_histogram(r, 6, &o, 4, cnt, &lo, &hi, &w, &nb, &n, &err) == 0, "histogram");
  /* 0.7 .. 1.1 in 4 bins of 0.1: 0.7 | 0.8 | 0.9 | 1.1 (the top value goes in the last bin) */
  test_true(n == 4 && nb == 4 && lo == 0.7 && hi == 1.1 && cnt[0] + cnt[1] + cnt[2] + cnt[3] == 4 && cnt[3] >= 1,
            "histogram: 4 values over 4 bins, the maximum in the last");
  test_rel(w, 0.1, 1e-12, "bin width (max - min)/bins");
  di_ensemble_histogram(r + 6, 6, &o, 4, cnt, &lo, &hi, &w, &nb, &n, &err);
  test_true(nb == 1 && w == 0.0 && cnt[0] == 6, "equal values: one bin holding all");
}

static void test_units(void)
{
  const char *names[2] = { "lattice", "modal" };
  for (int i = 0; i < 2; i++) {
    struct di_body_params bp;
    memset(&bp, 0, sizeof bp);
    bp.model = di_model_find(names[i]);
    bp.lattice = (struct di_lattice_params){ .radius = 5.0, .a0 = 100.0, .wall = DI_WALL_ALL, .disorder_seed = 1 };
    bp.modal = (struct di_modal_params){ .nmax = 6, .kmax = 6, .sigma = 1.0 / 3.0, .a0 = 100.0 };
    struct di_body *b;
    struct di_error err = { 0 };
    if (di_body_create(&bp, &b, &err)) { test_true(0, err.msg); continue; }
    struct di_units u = di_body_units(b);
    char what[96];
    snprintf(what, sizeof what, "%s: time = length / speed, force = energy / length", names[i]);
    test_true(u.time == u.length / u.speed && u.force == u.energy / u.length && u.energy == u.mass * u.speed * u.speed, what);
    if (i == 0) test_true(u.length == 5.0 && u.speed == 1.0 && u.mass == (double)di_body_size(b), "lattice: R = 5 d0, c = 1, M = N m");
    else test_true(u.length == 1.0 && u.speed == 1.0 && u.mass == 1.0, "modal: R = M = c = 1");
    di_body_free(b);
  }
}

int main(void)
{
  test_stats();
  test_units();
  return test_summary();
}
