/* A model A disk hitting the elastic lattice wall through the pair law, with
 * no scene interface: velocity Verlet on the combined state written here.
 * Independent routes:
 * - energy of disk + wall + interaction: its error is O(dt^2) (halving dt
 *   divides it by 4, within [3, 5.3]);
 * - momentum: the change of the total momentum equals the impulse of the
 *   fixed points (the trapezoid sum of the support force that velocity Verlet
 *   applies), to round-off;
 * - mirror symmetry: the disk at theta = 0 and the slab are mirror images of
 *   themselves under x -> -x, so vt -> -vt flips vt_out and omega_out and
 *   keeps e_n (to round-off); a slab shifted by d/4 breaks it by far more;
 * - a stiffer wall approaches the frozen wall (the kappa_w -> oo limit), and a
 *   dense frozen wall approaches the rigid exponential wall of di_impact_run.
 * Exploration (not run by ctest): `test_pairs_impact sweep` prints e_n against
 * kappa_w and the spacing (docs/pairs.md table), `test_pairs_impact oblique`
 * e_n and e_t against tan psi; `test_pairs_impact KW D`
 * one run; `test_pairs_impact 0 0 A0` the rigid wall at a0 = A0. */
#include <stdlib.h>
#include <string.h>

#include "diskimpact/impact.h"
#include "diskimpact/lattice.h"
#include "diskimpact/pairs.h"
#include "test_util.h"

#define A0 25.0     /* pair decay rate 1/d0 (the rigid wall's a0 of the reference run) */
#define RDISK 6.0   /* disk radius, d0 */
#define YTOP 10.0   /* top of the slab: the disk's own rigid wall (y = 0) is beyond its cut */

struct run_opts {
  double vn, vt, omega, dt;
  double kappa_w, mass_w, spacing, x_shift;   /* wall; kappa_w = 0: frozen (infinitely stiff) */
};

struct run_out {
  double e_n, vt_out, omega_out, vt_in, vy_in;
  double energy_err;      /* max |E - E0| over the run */
  double e0;              /* initial total energy */
  double dP[2], impulse[2];/* change of total momentum, trapezoid sum of the support force */
  double contact_time;    /* span with pairs in range */
  int wall_points, steps;
};

struct scene {
  const struct di_lattice *L;
  const struct di_body *disk;
  struct di_lwall *W;     /* NULL-free even when frozen: the frozen wall keeps its rest positions */
  int frozen;
  struct di_pair_law law;
  struct di_pair_cells *cells;
  int *surf, nsurf, Nd, Nw;
  double *qd, *pd, *fd, *qw, *pw, *fw, *work, *wwork;
  double epair, support[2];
  long npairs;
};

/* Forces on both bodies at their current positions. */
static void scene_force(struct scene *S)
{
  S->disk->model->force(S->disk, S->qd, S->fd, S->work);
  if (!S->frozen) {   /* a frozen wall stays at rest: its springs are never stretched */
    di_lwall_spring_forces_rows(S->W, S->qw, S->fw, S->wwork);
    di_lwall_support_force(S->W, S->qw, &S->support[0], &S->support[1]);
  }
  struct di_pair_set a = { S->qd, S->qd + S->Nd, NULL, S->Nd, S->fd, S->fd + S->Nd, 0, 0 };
  struct di_pair_set b = { S->qw, S->qw + S->Nw, S->surf, S->nsurf, S->fw, S->fw + S->Nw, 0, 0 };
  struct di_pair_sum sum;
  if (di_pair_eval(&S->law, &a, &b, S->cells, &sum, NULL, NULL)) { printf("FAIL: pair eval\n"); exit(1); }
  S->epair = sum.energy;
  S->npairs = sum.npairs;
  if (S->frozen) memset(S->fw, 0, sizeof(double) * 2 * S->Nw), S->support[0] = S->support[1] = 0.0;
}

static double scene_energy(const struct scene *S)
{
  return S->disk->model->energy(S->disk, S->qd, S->pd, S->work) + S->W->body.model->energy(&S->W->body, S->qw, S->pw, NULL) +
         S->epair;
}

/* Disk COM velocity and spin omega = L / I about the COM (m = 1). */
static void disk_motion(const struct scene *S, double *vx, double *vy, double *om)
{
  const int N = S->Nd;
  double X = 0, Y = 0, px = 0, py = 0;
  for (int k = 0; k < N; k++) { X += S->qd[k]; Y += S->qd[N + k]; px += S->pd[k]; py += S->pd[N + k]; }
  X /= N; Y /= N;
  double Lz = 0, I = 0;
  for (int k = 0; k < N; k++) {
    double dx = S->qd[k] - X, dy = S->qd[N + k] - Y;
    Lz += dx * S->pd[N + k] - dy * S->pd[k];
    I += dx * dx + dy * dy;
  }
  *vx = px / N; *vy = py / N; *om = Lz / I;
}

static void total_momentum(const struct scene *S, double P[2])
{
  P[0] = P[1] = 0.0;
  for (int k = 0; k < S->Nd; k++) { P[0] += S->pd[k]; P[1] += S->pd[S->Nd + k]; }
  for (int k = 0; k < S->Nw; k++) { P[0] += S->pw[k]; P[1] += S->pw[S->Nw + k]; }
}

static void scene_init(struct scene *S, const struct di_lattice *L, const struct run_opts *o)
{
  memset(S, 0, sizeof *S);
  S->L = L; S->disk = &L->body; S->Nd = L->npoints;
  struct di_lwall_params wp;
  di_lwall_params_default(&wp, RDISK);
  wp.y_top = YTOP;
  wp.spacing = o->spacing;
  wp.kappa = o->kappa_w > 0 ? o->kappa_w : 1.0;
  wp.mass = o->mass_w;
  struct di_error err;
  if (di_lwall_check_path(&wp, RDISK, 1.0, o->vn, o->vt, 0.0, 1, &err) || di_lwall_create(&wp, &S->W, &err) || di_pair_law_init(&S->law, 0.5 * A0, A0, 1.0, 30.0, &err)) {
    printf("FAIL: %s\n", err.msg);
    exit(1);
  }
  S->frozen = o->kappa_w <= 0.0;
  S->Nw = S->W->nfree;
  if (o->x_shift != 0.0) for (int k = 0; k < S->Nw; k++) S->W->x0[k] += o->x_shift;   /* the test's own asymmetric slab */
  if (o->x_shift != 0.0) for (int k = 0; k < S->W->nfixed; k++) S->W->xf[k] += o->x_shift;
  S->surf = malloc(sizeof(int) * S->Nw);
  S->nsurf = di_lwall_surface(S->W, S->law.rc + 0.5, S->surf);
  S->cells = di_pair_cells_alloc();
  const size_t nd = S->disk->n + DI_PAD, nw = 2 * (size_t)S->Nw + DI_PAD;
  S->qd = calloc(nd, sizeof(double)); S->pd = calloc(nd, sizeof(double)); S->fd = calloc(nd, sizeof(double));
  S->qw = calloc(nw, sizeof(double)); S->pw = calloc(nw, sizeof(double)); S->fw = calloc(nw, sizeof(double));
  S->work = calloc(S->disk->model->work_size(S->disk) + DI_PAD, sizeof(double));
  S->wwork = calloc(di_lwall_work_size(S->W), sizeof(double));
  for (int k = 0; k < S->Nw; k++) { S->qw[k] = S->W->x0[k]; S->qw[S->Nw + k] = S->W->y0[k]; }
  /* disk: rest lattice, lowest point just out of reach, COM velocity (vt, -vn), spin omega */
  const int N = S->Nd;
  double ymin = INFINITY, Y = 0;
  for (int k = 0; k < N; k++) { ymin = fmin(ymin, L->y0[k]); Y += L->y0[k]; }
  Y /= N;
  const double lift = YTOP + S->law.rc + 0.01 - ymin;
  for (int k = 0; k < N; k++) {
    S->qd[k] = L->x0[k];
    S->qd[N + k] = L->y0[k] + lift;
    S->pd[k] = o->vt - o->omega * (L->y0[k] - Y);
    S->pd[N + k] = -o->vn + o->omega * L->x0[k];
  }
}

static void scene_free(struct scene *S)
{
  di_lwall_free(S->W);
  di_pair_cells_free(S->cells);
  free(S->surf); free(S->qd); free(S->pd); free(S->fd); free(S->qw); free(S->pw); free(S->fw); free(S->work); free(S->wwork);
}

/* Velocity Verlet (kick-drift-kick) on disk + wall until the disk has left
 * the wall's reach moving up. */
static struct run_out run(const struct di_lattice *L, const struct run_opts *o)
{
  struct scene S;
  scene_init(&S, L, o);
  struct run_out r = { 0 };
  const double dt = o->dt, im = 1.0 / S.W->par.mass;
  const size_t nd = S.disk->n, nw = 2 * (size_t)S.Nw;
  double P0[2], om;
  scene_force(&S);
  total_momentum(&S, P0);
  disk_motion(&S, &r.vt_in, &r.vy_in, &om);
  r.e0 = scene_energy(&S);
  double t_first = -1, t_last = -1, t = 0;
  int touched = 0;
  for (int step = 1; step < 2000000; step++) {
    r.impulse[0] += 0.5 * dt * S.support[0]; r.impulse[1] += 0.5 * dt * S.support[1];
    for (size_t i = 0; i < nd; i++) S.pd[i] += 0.5 * dt * S.fd[i];
    for (size_t i = 0; i < nw; i++) S.pw[i] += 0.5 * dt * S.fw[i];
    for (size_t i = 0; i < nd; i++) S.qd[i] += dt * S.pd[i];
    for (size_t i = 0; i < nw; i++) S.qw[i] += dt * im * S.pw[i];
    scene_force(&S);
    for (size_t i = 0; i < nd; i++) S.pd[i] += 0.5 * dt * S.fd[i];
    for (size_t i = 0; i < nw; i++) S.pw[i] += 0.5 * dt * S.fw[i];
    r.impulse[0] += 0.5 * dt * S.support[0]; r.impulse[1] += 0.5 * dt * S.support[1];
    t += dt;
    r.energy_err = fmax(r.energy_err, fabs(scene_energy(&S) - r.e0));
    if (S.npairs > 0) { if (t_first < 0) t_first = t; t_last = t; touched = 1; }
    double vx, vy;
    if (touched && S.npairs == 0) {
      disk_motion(&S, &vx, &vy, &om);
      if (vy > 0) { r.steps = step; break; }
    }
  }
  double vx, vy, P1[2];
  disk_motion(&S, &vx, &vy, &om);
  total_momentum(&S, P1);
  r.e_n = vy / -r.vy_in;
  r.vt_out = vx;
  r.omega_out = om;
  r.dP[0] = P1[0] - P0[0]; r.dP[1] = P1[1] - P0[1];
  r.contact_time = t_last - t_first;
  r.wall_points = S.Nw;
  scene_free(&S);
  return r;
}

static struct di_lattice *disk(void)
{
  struct di_lattice_params p = { .radius = RDISK, .theta = 0.0, .a0 = A0, .wall = DI_WALL_ALL };
  struct di_lattice *L;
  struct di_error err;
  if (di_lattice_create(&p, &L, &err)) { printf("FAIL: %s\n", err.msg); exit(1); }
  return L;
}

static void print_run(const char *name, const struct run_out *r)
{
  printf("%s: e_n %.12f vt_out %.6g omega_out %.6g  |dE|max %.3g (E0 %.4g)  contact %.4g  wall %d pts, %d steps\n", name,
         r->e_n, r->vt_out, r->omega_out, r->energy_err, r->e0, r->contact_time, r->wall_points, r->steps);
}

static double rigid_e(const struct di_lattice *L, double v)
{
  struct di_impact_opts io;
  di_impact_opts_default(&io);
  io.scheme = di_scheme_find("sym4");
  io.dt = 0.005;
  io.v = v;
  struct di_impact_result res;
  struct di_error err;
  if (di_impact_run(&L->body, &io, &res, &err)) { printf("FAIL: rigid: %s\n", err.msg); exit(1); }
  printf("rigid wall a0 = %g: e = %.12f contact %.4g\n", L->body.a0, res.e, res.contact_time);
  return res.e;
}

static int explore(int argc, char **argv, struct di_lattice *L)
{
  if (argc > 2) {   /* exploration: test_pairs_impact kw d [a0 of a rigid run] */
    if (argc > 3) {
      struct di_lattice_params p = L->par;
      p.a0 = atof(argv[3]);
      struct di_lattice *L2; struct di_error err;
      di_lattice_create(&p, &L2, &err);
      rigid_e(L2, 0.1);
      di_lattice_free(L2);
      return 1;
    }
    double k = atof(argv[1]), d = atof(argv[2]);
    struct run_opts o = { .vn = 0.1, .vt = 0.0, .dt = 0.01 / sqrt(k > 0 ? fmax(1.0, k / 16) : 1.0) * (d < 1 ? d : 1.0),
                          .kappa_w = k, .mass_w = d * d, .spacing = d };
    struct run_out r = run(L, &o);
    print_run(argv[1], &r);
    return 1;
  }
  if (argc > 1 && strcmp(argv[1], "oblique") == 0) {   /* e_n, e_t against tan psi (a preview for issue 13) */
    const double ks[] = { 0.25, 4, 0 }, tp[] = { 0, 0.25, 0.5, 1, 1.5, 2, 3 };
    printf("kappa_w tan_psi e_n e_t vt_out omega_out wall_points\n");
    for (int ik = 0; ik < 3; ik++)
      for (int it = 0; it < 7; it++) {
        struct run_opts o = { .vn = 0.1, .vt = 0.1 * tp[it], .dt = 0.01, .kappa_w = ks[ik], .mass_w = 1, .spacing = 1 };
        struct run_out r = run(L, &o);
        const double et = tp[it] > 0 ? -(r.vt_out + RDISK * r.omega_out) / r.vt_in : NAN;
        printf("%g %g %.6f %.6f %.6g %.6g %d\n", ks[ik], tp[it], r.e_n, et, r.vt_out, r.omega_out, r.wall_points);
      }
    return 1;
  }
  if (argc > 1 && strcmp(argv[1], "sweep") == 0) {
    rigid_e(L, 0.1);
    const double ks[] = { 1, 4, 16, 64, 256, 0 };
    const double ds[] = { 1.0, 0.5, 0.25 };
    for (int id = 0; id < 3; id++)
      for (int ik = 0; ik < 6; ik++) {
        double d = ds[id], k = ks[ik];
        if (k > 64 && d < 1) continue;
        struct run_opts o = { .vn = 0.1, .vt = 0.0, .dt = 0.01 / sqrt(k > 0 ? fmax(1.0, k / 16) : 1.0) * (d < 1 ? d : 1.0),
                              .kappa_w = k, .mass_w = d * d, .spacing = d };
        struct run_out r = run(L, &o);
        char nm[64];
        snprintf(nm, sizeof nm, "d %g kw %g", d, k);
        print_run(nm, &r);
      }
    return 1;
  }
  return 0;
}

/* 1. energy O(dt^2), momentum = support impulse */
static void test_energy_momentum(const struct di_lattice *L)
{
  char what[200];
  /* 1. energy O(dt^2), momentum = support impulse (kappa_w = 1, an oblique impact with spin) */
  struct run_opts o = { .vn = 0.1, .vt = 0.05, .omega = 0.004, .dt = 0.02, .kappa_w = 1.0, .mass_w = 1.0, .spacing = 1.0 };
  struct run_out a = run(L, &o);
  print_run("kappa_w 1, dt 0.02", &a);
  o.dt = 0.01;
  struct run_out b = run(L, &o);
  print_run("kappa_w 1, dt 0.01", &b);
  const double ratio = a.energy_err / b.energy_err;
  snprintf(what, sizeof what, "energy error O(dt^2): max |dE| %.3g -> %.3g, ratio %.3f in [3, 5.3]", a.energy_err, b.energy_err, ratio);
  test_true(ratio >= 3.0 && ratio <= 5.3, what);
  snprintf(what, sizeof what, "energy error bounded: max |dE|/E0 = %.2g <= 1e-6 at dt 0.01", b.energy_err / b.e0);
  test_true(b.energy_err / b.e0 <= 1e-6, what);
  const double Pscale = L->npoints * 0.1;
  snprintf(what, sizeof what, "momentum change = support impulse: dP = (%.6g, %.6g), impulse = (%.6g, %.6g)", b.dP[0], b.dP[1],
           b.impulse[0], b.impulse[1]);
  test_true(fabs(b.dP[0] - b.impulse[0]) <= 1e-11 * Pscale && fabs(b.dP[1] - b.impulse[1]) <= 1e-11 * Pscale &&
            fabs(b.impulse[1]) > 0.5 * Pscale, what);
  const double tcb = di_lwall_contact_time_bound(RDISK, 1.0, 0.1, 1.0);
  snprintf(what, sizeof what, "measured contact time %.4g below the path-check bound %.4g", b.contact_time, tcb);
  test_true(b.contact_time > 0.3 * tcb && b.contact_time <= tcb, what);

}

/* 2. mirror symmetry */
static void test_mirror(const struct di_lattice *L)
{
  char what[200];
  struct run_opts o = { .vn = 0.1, .vt = 0.05, .dt = 0.02, .kappa_w = 1.0, .mass_w = 1.0, .spacing = 1.0 };
  /* 2. mirror symmetry: vt -> -vt, omega -> -omega */
  struct run_out m = run(L, &o);
  o.vt = -0.05;
  struct run_out mm = run(L, &o);
  print_run("vt +0.05", &m);
  print_run("vt -0.05", &mm);
  const double dvt = fabs(m.vt_out + mm.vt_out), dom = fabs(m.omega_out + mm.omega_out), den = fabs(m.e_n - mm.e_n);
  snprintf(what, sizeof what, "mirror: vt_out, omega_out flip, e_n kept (|sum| %.2g, %.2g; |diff e_n| %.2g)", dvt, dom, den);
  test_true(dvt <= 1e-12 * 0.05 && dom <= 1e-12 * 0.05 / RDISK && den <= 1e-12 && fabs(m.vt_out) > 0.01, what);
  o.x_shift = 0.25;
  struct run_out s1 = run(L, &o);
  o.vt = 0.05;
  struct run_out s2 = run(L, &o);
  o.x_shift = 0.0;
  const double dvt_s = fabs(s1.vt_out + s2.vt_out);
  snprintf(what, sizeof what, "control: a slab shifted by d/4 breaks the mirror (|sum vt_out| %.2g)", dvt_s);
  test_true(dvt_s > 1e4 * (dvt + 1e-18), what);

}

/* 3. the stiff limit; returns e_n of the frozen wall (d = 1) */
static double test_stiff(const struct di_lattice *L)
{
  char what[200];
  struct run_opts o = { .vn = 0.1, .vt = 0.0, .dt = 0.01, .kappa_w = 1.0, .mass_w = 1.0, .spacing = 1.0 };
  /* 3. the stiff limit: e_n(kappa_w) -> e_n(frozen) as 1/kappa_w (normal impact, d = m_w = 1) */
  const double ks[3] = { 1024, 4096, 0 };
  double ek[3];
  for (int i = 0; i < 3; i++) {
    o.kappa_w = ks[i];
    o.dt = ks[i] > 0 ? 0.01 / sqrt(ks[i] / 16) : 0.01;
    struct run_out r = run(L, &o);
    snprintf(what, sizeof what, "kappa_w %g", ks[i]);
    print_run(what, &r);
    ek[i] = r.e_n;
  }
  const double q = (ek[0] - ek[2]) / (ek[1] - ek[2]);
  snprintf(what, sizeof what, "stiff wall -> frozen wall as 1/kappa_w: (e(1024) - e(oo)) / (e(4096) - e(oo)) = %.3f in [3, 5.3]", q);
  test_true(q >= 3.0 && q <= 5.3, what);

  return ek[2];
}

/* 4. dense frozen wall -> rigid wall */
static void test_dense(const struct di_lattice *L, double e_frozen1)
{
  char what[200];
  /* 4. a dense frozen wall -> the rigid exponential wall (same a0, V0 per point of the disk) */
  const double er = rigid_e(L, 0.1);
  double ed[2] = { e_frozen1, 0 };   /* d = 1: the frozen run above */
  const double dd[2] = { 1.0, 0.25 };
  for (int i = 1; i < 2; i++) {
    struct run_opts f = { .vn = 0.1, .dt = 0.01 * dd[i], .kappa_w = 0, .mass_w = dd[i] * dd[i], .spacing = dd[i] };
    struct run_out r = run(L, &f);
    snprintf(what, sizeof what, "frozen wall, spacing %g", dd[i]);
    print_run(what, &r);
    ed[i] = r.e_n;
  }
  snprintf(what, sizeof what, "dense frozen wall -> rigid wall: |e - e_rigid| = %.3g (d = 1) -> %.3g (d = 1/4), < 1e-3 and 5x smaller",
           fabs(ed[0] - er), fabs(ed[1] - er));
  test_true(fabs(ed[1] - er) < 1e-3 && fabs(ed[1] - er) < 0.2 * fabs(ed[0] - er), what);
}

int main(int argc, char **argv)
{
  struct di_lattice *L = disk();
  printf("disk R = %g: %d points\n", RDISK, L->npoints);
  if (explore(argc, argv, L)) { di_lattice_free(L); return 0; }
  test_energy_momentum(L);
  test_mirror(L);
  test_dense(L, test_stiff(L));
  di_lattice_free(L);
  return test_summary();
}
