/* Thermal initial states, the other parity of model B, T -> 0 continuity,
 * plastic flips at T = 0, compression under a field (issue 5).
 *
 * Moment tests are chi-square tests on sums of squared standard normals:
 * S = sum z^2 over D degrees of freedom has mean D and sd sqrt(2D); we accept
 * |S - D| < 5 sqrt(2D) (false-alarm probability ~6e-7 per check).  With
 * D ~ 1e5 this detects a 2% error in the variance (5 sqrt(2/D) = 2.2%). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "diskimpact/body.h"
#include "diskimpact/compress.h"
#include "diskimpact/impact.h"
#include "diskimpact/rng.h"
#include "diskimpact/theory.h"
#include "test_util.h"

static void chi2_check(double S, double D, const char *what)
{
  char buf[256];
  snprintf(buf, sizeof buf, "%s: chi-square %.6g over %.0f dof, z = %.2f (|z| < 5)", what, S, D, (S - D) / sqrt(2 * D));
  test_true(fabs(S - D) < 5.0 * sqrt(2.0 * D), buf);
}

/* Model A: per-component variance T/m, zero mean after drift removal. */
static void test_lattice_moments(void)
{
  struct di_lattice_params lp = { .radius = 20, .a0 = 100 };
  struct di_lattice *L;
  struct di_error err = { 0 };
  if (di_lattice_create(&lp, &L, &err)) { test_true(0, err.msg); return; }
  struct di_body *b = &L->body;
  struct di_state s;
  di_state_alloc(&s, b, &err);
  const int N = L->npoints, K = 20;
  const double T = 0.03, v = 0.1;
  double S = 0.0, maxmean = 0.0, Sd = 0.0;
  for (int k = 0; k < K; k++) {
    struct di_rng rng;
    di_rng_init(&rng, 11, (uint64_t)k);
    struct di_init ini = { .v = v, .temperature = T };
    b->model->init_state(b, &ini, &s, &rng, &err);
    double mx = 0, my = 0;
    for (int i = 0; i < N; i++) {
      double ux = s.p[i], uy = s.p[N + i] + v;
      mx += ux; my += uy;
      S += (ux * ux + uy * uy) / T;
    }
    maxmean = fmax(maxmean, fmax(fabs(mx / N), fabs(my / N)));
    /* same stream, drift kept: the sample mean is N(0, T/N) per component */
    di_rng_init(&rng, 11, (uint64_t)k);
    ini.keep_drift = 1;
    b->model->init_state(b, &ini, &s, &rng, &err);
    mx = my = 0;
    for (int i = 0; i < N; i++) { mx += s.p[i]; my += s.p[N + i] + v; }
    Sd += (mx * mx + my * my) / N / T;
  }
  /* drift removed: 2N - 2 dof per sample */
  chi2_check(S, (double)K * (2 * N - 2), "model A: sum p^2/(m T) after drift removal (variance T/m per component)");
  test_true(maxmean < 1e-14, "model A: COM drift removed (|mean velocity| < 1e-14 c)");
  chi2_check(Sd, 2.0 * K, "model A --keep-drift: COM drift ~ N(0, T/(N m)) per component");
  di_state_free(&s);
  di_lattice_free(L);
}

/* Model B: mean energy per mode 2T (paper's convention), both parities. */
static void test_modal_moments(void)
{
  struct di_modal_params mp = { .nmax = 30, .kmax = 30, .sigma = 1.0 / 3.0, .a0 = 500, .parity = DI_MODAL_ALL };
  struct di_modal *m;
  struct di_error err = { 0 };
  if (di_modal_create(&mp, &m, &err)) { test_true(0, err.msg); return; }
  struct di_body *b = (struct di_body *)m;
  const struct di_mode_table *t = di_modal_table(m);
  int Nm = di_modal_nmodes(m), nsin = 0, ntor = 0, ncos = 0;
  for (int j = 0; j < Nm; j++) {
    nsin += t->mode[j].parity == DI_MODE_SIN;
    ntor += t->mode[j].parity == DI_MODE_TORSION;
    ncos += t->mode[j].parity == DI_MODE_COS;
  }
  char buf[200];
  snprintf(buf, sizeof buf, "model B all parities: %d cos + %d sin + %d torsion = %d modes", ncos, nsin, ntor, Nm);
  test_true(ncos == 424 && nsin > 0 && ntor > 0 && Nm == ncos + nsin + ntor, buf);
  struct di_state s;
  di_state_alloc(&s, b, &err);
  const int K = 60;
  const double T = 1e-8, v = 0.1;
  double Sc = 0, Ss = 0, p0 = 0;
  for (int k = 0; k < K; k++) {
    struct di_rng rng;
    di_rng_init(&rng, 5, (uint64_t)k);
    struct di_init ini = { .v = v, .temperature = T };
    b->model->init_state(b, &ini, &s, &rng, &err);
    p0 = fmax(p0, fabs(s.p[0] + v));
    for (int j = 0; j < Nm; j++) {
      double w = t->mode[j].omega;
      double E = 0.5 * s.p[1 + j] * s.p[1 + j] + 0.5 * w * w * s.q[1 + j] * s.q[1 + j];
      /* E = T (z1^2 + z2^2): E/T is chi-square with 2 dof (mean 2: mean mode energy 2T) */
      if (t->mode[j].parity == DI_MODE_COS) Sc += E / T; else Ss += E / T;
    }
  }
  chi2_check(Sc, 2.0 * K * ncos, "model B cos parity: sum E_j/T (mean mode energy 2T)");
  chi2_check(Ss, 2.0 * K * (nsin + ntor), "model B sin parity + torsion: sum E_j/T (mean mode energy 2T)");
  test_true(p0 == 0.0, "model B: COM not thermalised (P0 = -M v exactly)");
  di_state_free(&s);
  di_modal_free(m);
}

/* Independent rim integral for one mode j of the other parity. */
struct rimp { double y0, Q, a0, C, S; int n, torsion; };
static double rim_integrand(double phi, void *vp)
{
  const struct rimp *p = vp;
  double ur, up;
  if (p->torsion) { ur = 0.0; up = p->S; }
  else { ur = p->C * sin(p->n * phi); up = -p->S * cos(p->n * phi); }
  double uy = -ur * cos(phi) + up * sin(phi);   /* e_r = (sin, -cos), e_phi = (cos, sin) */
  return exp(-p->a0 * (p->y0 - cos(phi) + p->Q * uy));
}

static void test_other_parity_coupling(void)
{
  struct di_modal_params mp = { .nmax = 8, .kmax = 10, .sigma = 1.0 / 3.0, .a0 = 500, .parity = DI_MODAL_ALL };
  struct di_modal *m;
  struct di_error err = { 0 };
  if (di_modal_create(&mp, &m, &err)) { test_true(0, err.msg); return; }
  struct di_body *b = (struct di_body *)m;
  const struct di_mode_table *t = di_modal_table(m);
  const int Nm = di_modal_nmodes(m);
  double *q = calloc(b->n + DI_PAD, sizeof(double)), *p = calloc(b->n + DI_PAD, sizeof(double));
  double *f = calloc(b->n + DI_PAD, sizeof(double)), *w = calloc(b->model->work_size(b) + DI_PAD, sizeof(double));
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  double worst = 0.0, worstf = 0.0;
  int checked = 0;
  for (int j = 0; j < Nm; j++) {
    const struct di_mode *md = &t->mode[j];
    if (md->parity == DI_MODE_COS) continue;
    if (md->parity == DI_MODE_SIN && !(md->n == 1 || md->n == 2 || md->n == 5)) continue;
    if (md->parity == DI_MODE_SIN && md->l > 1) continue;
    memset(q, 0, sizeof(double) * b->n);
    q[0] = 1.004;
    q[1 + j] = 0.004;
    double Ew = b->model->energy(b, q, p, w) - 0.5 * md->omega * md->omega * q[1 + j] * q[1 + j] - b->g * q[0];
    struct rimp rp = { q[0], q[1 + j], 500, md->C, md->S, md->n, md->parity == DI_MODE_TORSION };
    gsl_function F = { rim_integrand, &rp };
    double I, ie;
    gsl_integration_qag(&F, -M_PI / 2, M_PI / 2, 0, 1e-13, 2000, GSL_INTEG_GAUSS61, ws, &I, &ie);
    double Eref = b->wall_v * I;
    worst = fmax(worst, fabs(Ew - Eref) / Eref);
    /* force on the mode against a central difference of the wall energy */
    b->model->force(b, q, f, w);
    double hq = 1e-7, e1, e2;
    q[1 + j] += hq; e1 = b->model->energy(b, q, p, w) - 0.5 * md->omega * md->omega * q[1 + j] * q[1 + j];
    q[1 + j] -= 2 * hq; e2 = b->model->energy(b, q, p, w) - 0.5 * md->omega * md->omega * q[1 + j] * q[1 + j];
    q[1 + j] += hq;
    double fd = -(e1 - e2) / (2 * hq);
    worstf = fmax(worstf, fabs(f[1 + j] - fd) / fmax(fabs(fd), 1e-3 * fabs(f[0])));
    checked++;
  }
  char buf[200];
  snprintf(buf, sizeof buf, "other parity: wall energy = independent rim integral of u_y = -u_r cos + u_phi sin (%d modes, worst rel. err %.2g < 1e-7)", checked, worst);
  test_true(checked >= 5 && worst < 1e-7, buf);
  snprintf(buf, sizeof buf, "other parity: mode force = -dV/dQ by central differences (worst rel. err %.2g < 1e-5)", worstf);
  test_true(worstf < 1e-5, buf);
  /* a symmetric state leaves the other parity unforced */
  memset(q, 0, sizeof(double) * b->n);
  q[0] = 1.002;
  b->model->force(b, q, f, w);
  double fs = 0.0;
  for (int j = 0; j < Nm; j++) if (t->mode[j].parity != DI_MODE_COS) fs = fmax(fs, fabs(f[1 + j]));
  snprintf(buf, sizeof buf, "symmetric rim: forces on the other parity vanish (max %.2g < 1e-12 x COM force %.3g)", fs, f[0]);
  test_true(fs < 1e-12 * fabs(f[0]), buf);
  gsl_integration_workspace_free(ws);
  free(q); free(p); free(f); free(w);
  di_modal_free(m);
}

static double impact_e(struct di_body *b, const char *scheme, double v, double T, uint64_t seed, int *flips)
{
  struct di_impact_opts o;
  di_impact_opts_default(&o);
  o.scheme = di_scheme_find(scheme);
  o.dt = di_model_dt_default(b->model, o.scheme);
  o.v = v * b->c;
  o.temperature = T;
  o.seed = seed;
  struct di_impact_result r;
  struct di_error err = { 0 };
  if (di_impact_run(b, &o, &r, &err)) { test_true(0, err.msg); return NAN; }
  if (flips) *flips = r.defects;
  return r.e;
}

/* T -> 0: e(T) - e(0) is linear in the thermal amplitudes (~ sqrt(T)) for a
 * fixed stream, so it must vanish like sqrt(T): ratio 10 between T = 1e-12
 * and 1e-14, and be small (< 1e-3) at T = 1e-12. */
static void test_t_to_zero(void)
{
  struct di_error err = { 0 };
  struct di_modal_params mp = { .nmax = 30, .kmax = 30, .sigma = 1.0 / 3.0, .a0 = 500, .parity = DI_MODAL_ALL };
  struct di_modal *m;
  if (di_modal_create(&mp, &m, &err)) { test_true(0, err.msg); return; }
  struct di_body *b = (struct di_body *)m;
  double e0 = impact_e(b, "sym4", 0.1, 0.0, 3, NULL), e12 = impact_e(b, "sym4", 0.1, 1e-12, 3, NULL),
         e14 = impact_e(b, "sym4", 0.1, 1e-14, 3, NULL);
  double r = (e12 - e0) / (e14 - e0);
  char buf[200];
  snprintf(buf, sizeof buf, "model B: e(1e-12) - e(0) = %.3g (< 1e-3), ratio to T = 1e-14: %.3f (sqrt(100) = 10 within 20%%)", e12 - e0, r);
  test_true(fabs(e12 - e0) < 1e-3 && fabs(r - 10.0) < 2.0, buf);
  di_modal_free(m);
  struct di_lattice_params lp = { .radius = 10, .a0 = 100 };
  struct di_lattice *L;
  if (di_lattice_create(&lp, &L, &err)) { test_true(0, err.msg); return; }
  b = &L->body;
  e0 = impact_e(b, "sym4", 0.1, 0.0, 3, NULL);
  e12 = impact_e(b, "sym4", 0.1, 1e-12, 3, NULL);
  e14 = impact_e(b, "sym4", 0.1, 1e-14, 3, NULL);
  r = (e12 - e0) / (e14 - e0);
  snprintf(buf, sizeof buf, "model A: e(1e-12) - e(0) = %.3g (< 1e-3), ratio to T = 1e-14: %.3f (10 within 20%%)", e12 - e0, r);
  test_true(fabs(e12 - e0) < 1e-3 && fabs(r - 10.0) < 2.0, buf);
  di_lattice_free(L);
}

/* T = 0, a0 = 100/d0 (measured, see docs/thermal.md): no flips at theta = 2.5 deg
 * for v <= 0.20c, but flips at theta = 15 deg already at v = 0.15c -- the
 * paper's "no plastic deformation for v <= 0.2c" does not hold for every
 * orientation of this lattice. */
static void test_flips_t0(void)
{
  struct di_error err = { 0 };
  struct { double th, v; int plastic; } cases[] = { { 2.5, 0.20, 0 }, { 15.0, 0.15, 1 }, { 15.0, 0.18, 0 }, { 30.0, 0.22, 0 } };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    struct di_lattice_params lp = { .radius = 20, .a0 = 100, .theta = cases[i].th * M_PI / 180 };
    struct di_lattice *L;
    if (di_lattice_create(&lp, &L, &err)) { test_true(0, err.msg); return; }
    int fl = -1;
    double e = impact_e(&L->body, "sym4", cases[i].v, 0.0, 1, &fl);
    char buf[200];
    snprintf(buf, sizeof buf, "T = 0, a0 = 100/d0, theta = %g deg, v = %.2fc: %d flipped triangles (e = %.4f), expected %s", cases[i].th,
             cases[i].v, fl, e, cases[i].plastic ? "> 0" : "0");
    test_true(cases[i].plastic ? fl > 0 : fl == 0, buf);
    di_lattice_free(L);
  }
}

/* Compression: energy conserved; with a soft wall (a0 = 1/R) the period is
 * the rigid 2 pi/sqrt(a0 g) plus the Hertz compliance in series (<= 2%). */
static void test_compress(void)
{
  struct di_error err = { 0 };
  struct di_hertz hz;
  di_hertz_default(&hz);
  const double g = 0.01, F = g, eps = 1e-4;
  double dhdF = (di_hertz_h(&hz, F * (1 + eps)) - di_hertz_h(&hz, F * (1 - eps))) / (2 * eps * F);
  const double P_series = 2 * M_PI * sqrt(1.0 / (1.0 * g) + dhdF), P_rigid = 2 * M_PI / sqrt(1.0 * g);
  for (int model = 0; model < 2; model++) {
    struct di_body *b;
    struct di_body_params bp = { 0 };
    bp.model = model ? &di_model_modal : &di_model_lattice;
    bp.lattice = (struct di_lattice_params){ .radius = 5, .a0 = 0.2 };
    bp.modal = (struct di_modal_params){ .nmax = 30, .kmax = 30, .sigma = 1.0 / 3.0, .a0 = 1.0 };
    if (di_body_create(&bp, &b, &err)) { test_true(0, err.msg); return; }
    const double tu = b->radius / b->c;
    struct di_compress_opts o;
    di_compress_opts_default(&o);
    o.scheme = di_scheme_find("sym4");
    o.dt = model ? 5e-3 : 5e-3;
    o.g = g * b->c * b->c / b->radius;
    o.tmax = 300 * tu;
    o.t_sample = 0.1 * tu;
    o.touch = 0.9;
    struct di_compress_result r;
    if (di_compress_run(b, &o, &r, &err)) { test_true(0, err.msg); di_body_free(b); return; }
    char buf[256];
    snprintf(buf, sizeof buf, "compress %s: energy error %.2g < 1e-6", b->model->name, r.energy_error[0]);
    test_true(r.energy_error[0] < 1e-6, buf);
    double P = r.mean.period / tu;
    snprintf(buf, sizeof buf, "compress %s, a0 = 1/R: period %.5g R/c vs rigid + Hertz %.5g (2%%), rigid %.5g", b->model->name, P, P_series, P_rigid);
    test_true(fabs(P - P_series) < 0.02 * P_series && P > P_rigid, buf);
    snprintf(buf, sizeof buf, "compress %s: undamped (amplitude loss per period %.2g < 1e-3)", b->model->name, r.mean.decay_per_period);
    test_true(fabs(r.mean.decay_per_period) < 1e-3, buf);
    test_true(b->g == 0.0, "compress restores the body's field to 0");
    di_compress_result_free(&r);
    di_body_free(b);
  }
}

int main(void)
{
  di_gsl_quiet();
  test_lattice_moments();
  test_modal_moments();
  test_other_parity_coupling();
  test_t_to_zero();
  test_flips_t0();
  test_compress();
  return test_summary();
}
