/* The wall as a contact law acting on a body's surface (diskimpact/contact.h):
 *  - model A: force, energy and wall observables through the law equal,
 *    bitwise, a copy of the formula that used to be fused into force.c
 *    (V0 exp(-a0 y) per point, E += e, F = a0 e + F, f = a0 e + f, in point
 *    order, terms with a0 y > 60 dropped), for the all-points and the rim wall,
 *    on a deformed, displaced configuration near the wall;
 *  - model B: energy and mode forces through the law against an independent
 *    route: the trapezoid rule on the full half circle with the rim shape of
 *    eq. (rim) summed mode by mode, y = y0 - cos phi - sum_j Q_j g_j(phi),
 *    g_j = C_j cos(n_j phi) cos(phi) - S_j sin(n_j phi) sin(phi), no harmonic
 *    factorisation and no window (to 1e-12 relative);
 *  - the model does not know which wall it meets: a law set with
 *    di_body_set_wall is the one used (twice the prefactor doubles energy and
 *    forces exactly; the surface hook + law reproduce wall() bitwise). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/body.h"
#include "diskimpact/defaults.h"
#include "diskimpact/rng.h"
#include "diskimpact/scene.h"
#include "test_util.h"

/* The old force.c wall_add, written out (no block skipping: it never changed a value). */
static double old_wall(const struct di_lattice *L, const double *q, double *f, double *ftot)
{
  const int N = L->npoints;
  const double *y = q + N, a0 = L->body.a0, V0 = L->body.wall_v, ycut = 60.0 / a0;
  double E = 0.0, F = 0.0;
  const int rim = L->par.wall == DI_WALL_RIM, n = rim ? L->nrim : N;
  for (int r = 0; r < n; r++) {
    const int k = rim ? L->rim[r] : r;
    if (y[k] < ycut) {
      double e = V0 * exp(-a0 * y[k]);
      E += e;
      F = a0 * e + F;
      if (f) f[N + k] = a0 * e + f[N + k];
    }
  }
  *ftot = F;
  return E;
}

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static void lattice_case(int wall_mode)
{
  struct di_body_params bp;
  di_body_params_default(&bp, di_model_find("lattice"));
  bp.lattice.radius = 12.0;
  bp.lattice.wall = wall_mode;
  struct di_body *b;
  struct di_error err;
  if (di_body_create(&bp, &b, &err)) { test_true(0, err.msg); return; }
  const struct di_lattice *L = (const struct di_lattice *)b;
  const int N = L->npoints;
  struct di_state s;
  di_state_alloc(&s, b, &err);
  struct di_init ini = { .v = 0.1, .y_gap = -0.05 };   /* lowest points pushed into the wall */
  b->model->init_state(b, &ini, &s, NULL, &err);
  struct di_rng rng;
  di_rng_init(&rng, 7, 0);
  for (size_t i = 0; i < b->n; i++) s.q[i] += 0.02 * di_rng_normal(&rng);   /* deformed */
  /* springs alone: the law with v0 = 0 adds exact zeros */
  struct di_contact none = di_contact_wall_exp(b->a0, 0.0);
  double *fs = calloc(b->n + DI_PAD, sizeof(double)), *fw = calloc(b->n + DI_PAD, sizeof(double));
  di_body_set_wall(b, &none);
  b->model->force(b, s.q, fs, s.work);
  di_body_set_wall(b, NULL);
  b->model->force(b, s.q, fw, s.work);
  double Fold, Eold = old_wall(L, s.q, fs, &Fold);
  int nf = 0, hit = 0;
  for (size_t i = 0; i < b->n; i++) nf += !same(fs[i], fw[i]);
  for (int k = 0; k < N; k++) hit += s.q[N + k] < 60.0 / b->a0;
  char what[160];
  snprintf(what, sizeof what, "model A (%s wall): forces via the law = old formula bitwise (%d points within reach)",
           wall_mode == DI_WALL_RIM ? "rim" : "all-points", hit);
  test_true(nf == 0 && hit > 0 && Eold > 0.0, what);
  struct di_wall w;
  b->model->wall(b, s.q, &w);
  test_true(same(w.energy, Eold) && same(w.force, Fold), "model A: wall() energy and force = old formula bitwise");
  double K = 0.0;
  for (size_t i = 0; i < b->n; i++) K += 0.5 * s.p[i] * s.p[i];
  test_rel(b->model->energy(b, s.q, s.p, s.work), K + di_lattice_spring_energy(L, s.q) + Eold, 1e-14,
           "model A: energy() = kinetic + springs + old wall");
  struct di_wall wo;
  double yc;
  s.f_valid = 0;
  di_state_force(b, &s);
  test_true(b->model->observed(b, &s, &wo, &yc) && same(wo.energy, Eold) && same(wo.force, Fold) && same(wo.ymin, w.ymin),
            "model A: force-pass by-products = old formula bitwise");
  /* the same through the hooks a scene uses: surface -> law -> node forces -> surface_force */
  {
    struct di_contact own;
    const struct di_contact *c = di_body_contact(b, &own);
    struct di_surface sf;
    b->model->surface(b, s.q, INFINITY, &sf, s.work);
    double *fyn = calloc((size_t)N + DI_PAD, sizeof(double)), *f3 = calloc(b->n + DI_PAD, sizeof(double));
    struct di_contact_sum a = { 0 };
    c->law->points(c, &sf, NULL, fyn, &a);   /* node forces alone */
    di_body_set_wall(b, &none);
    b->model->force(b, s.q, f3, s.work);     /* springs alone */
    di_body_set_wall(b, NULL);
    b->model->surface_force(b, &sf, NULL, fyn, f3, s.work);
    int nd = 0;
    for (size_t i = 0; i < b->n; i++) nd += !same(f3[i], fw[i]);   /* fw: force() with the wall */
    test_true(nd == 0 && same(a.e, Eold), "model A: surface + law + surface_force = force() bitwise");
    free(fyn);
    free(f3);
  }
  /* twice the prefactor: every wall term doubles exactly */
  struct di_contact two = di_contact_wall_exp(b->a0, 2.0 * b->wall_v);
  di_body_set_wall(b, &two);
  struct di_wall w2;
  b->model->wall(b, s.q, &w2);
  test_true(w2.energy == 2.0 * w.energy && w2.force == 2.0 * w.force, "model A: the law set on the body is the one used");
  di_body_set_wall(b, NULL);
  free(fs);
  free(fw);
  di_state_free(&s);
  di_body_free(b);
}

/* Independent model B wall: full trapezoid on [-pi/2, pi/2], mode by mode. */
static double modal_direct(const struct di_body *b, const double *q, double *fq)
{
  const struct di_modal *m = (const struct di_modal *)b;
  const struct di_mode_table *t = di_modal_table(m);
  const int nq = di_modal_nquad(m), N = t->count;
  const double h = M_PI / (nq - 1), a0 = b->a0, V1 = b->wall_v;
  double S = 0.0;
  for (int j = 0; j <= N; j++) fq[j] = 0.0;
  for (int i = 0; i < nq; i++) {
    const double phi = -M_PI / 2 + i * h, w = (i == 0 || i == nq - 1) ? 0.5 * h : h;
    double y = q[0] - cos(phi);
    for (int j = 0; j < N; j++) {
      const struct di_mode *md = &t->mode[j];
      y -= q[1 + j] * (md->C * cos(md->n * phi) * cos(phi) - md->S * sin(md->n * phi) * sin(phi));
    }
    const double e = w * exp(-a0 * y);
    S += e;
    fq[0] += a0 * V1 * e;
    for (int j = 0; j < N; j++) {
      const struct di_mode *md = &t->mode[j];
      fq[1 + j] -= a0 * V1 * e * (md->C * cos(md->n * phi) * cos(phi) - md->S * sin(md->n * phi) * sin(phi));
    }
  }
  return V1 * S;
}

static void modal_case(void)
{
  struct di_body_params bp;
  di_body_params_default(&bp, di_model_find("modal"));
  bp.modal.nmax = 10;
  bp.modal.kmax = 10;
  struct di_body *b;
  struct di_error err;
  if (di_body_create(&bp, &b, &err)) { test_true(0, err.msg); return; }
  struct di_state s;
  di_state_alloc(&s, b, &err);
  struct di_init ini = { .v = 0.1, .y_gap = -0.002 };
  b->model->init_state(b, &ini, &s, NULL, &err);
  struct di_rng rng;
  di_rng_init(&rng, 11, 0);
  for (size_t j = 1; j < b->n; j++) s.q[j] = 2e-4 * di_rng_normal(&rng) / (double)j;   /* deformed rim */
  double *f = calloc(b->n + DI_PAD, sizeof(double)), *fd = calloc(b->n + DI_PAD, sizeof(double));
  b->model->force(b, s.q, f, s.work);
  const double Ed = modal_direct(b, s.q, fd);
  struct di_wall w;
  b->model->wall(b, s.q, &w);
  test_rel(w.energy, Ed, 1e-12, "model B: wall energy via the law = direct full-circle quadrature");
  test_rel(f[0], fd[0], 1e-12, "model B: COM force via the law = direct quadrature");
  double emax = 0.0, fbig = 0.0;
  for (size_t j = 1; j < b->n; j++) {
    emax = fmax(emax, fabs(f[j] - fd[j]));
    fbig = fmax(fbig, fabs(fd[j]));
  }
  test_abs(emax / fbig, 0.0, 1e-11, "model B: mode forces via the law = direct quadrature (max error / max force)");
  test_true(same(w.force, f[0]), "model B: wall() (streaming) and force() (windowed) agree bitwise");
  /* the surface hook + the law = wall() */
  struct di_contact own;
  const struct di_contact *c = di_body_contact(b, &own);
  struct di_surface sf;
  b->model->surface(b, s.q, c->law->reach(c, DI_MODAL_CUT), &sf, s.work);
  struct di_contact_sum a = { 0 };
  c->law->nodes(c, &sf, NULL, &a);
  struct di_contact_total tot;
  c->law->nodes_total(c, &a, &tot, NULL);
  test_true(same(tot.energy, w.energy) && same(tot.force, w.force), "model B: surface hook + law = wall() bitwise");
  {   /* node forces k g_i back through surface_force = force() (the scale applied before the moments: 1e-12) */
    const int nn = sf.n;
    double *g = malloc(sizeof(double) * (nn + 1)), *fn = calloc(b->n + DI_PAD, sizeof(double)), k;
    struct di_contact_sum a2 = { 0 };
    c->law->nodes(c, &sf, g, &a2);
    c->law->nodes_total(c, &a2, &tot, &k);
    for (int i = 0; i < nn; i++) g[i] *= k;
    b->model->surface_force(b, &sf, NULL, g, fn, s.work);
    double dmax = 0.0, big = 0.0;
    for (size_t j = 0; j < b->n; j++) {
      dmax = fmax(dmax, fabs(fn[j] - f[j]));
      big = fmax(big, fabs(f[j]));
    }
    test_abs(dmax / big, 0.0, 1e-12, "model B: surface + law node forces + surface_force = force() (max error / max force)");
    free(g);
    free(fn);
  }
  struct di_contact two = di_contact_wall_exp(b->a0, 2.0 * b->wall_v);
  di_body_set_wall(b, &two);
  double *f2 = calloc(b->n + DI_PAD, sizeof(double));
  b->model->force(b, s.q, f2, s.work);
  int ok = 1;
  for (size_t j = 0; j < b->n; j++) ok &= f2[j] == 2.0 * f[j];
  test_true(ok, "model B: the law set on the body is the one used (2 v0: forces x2 exactly)");
  di_body_set_wall(b, NULL);
  free(f);
  free(fd);
  free(f2);
  di_state_free(&s);
  di_body_free(b);
}

int main(void)
{
  di_gsl_quiet();
  lattice_case(DI_WALL_ALL);
  lattice_case(DI_WALL_RIM);
  modal_case();
  return test_summary();
}
