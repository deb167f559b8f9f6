/* A model A disk hitting the elastic lattice wall through the pair law: the
 * library's oblique impact (di_oblique_run, src/experiment/oblique_lwall.c),
 * velocity Verlet on the combined state (the driver this test used to hold).
 * Independent routes:
 * - energy of disk + wall + interaction: its error is O(dt^2) (halving dt
 *   divides it by 4, within [3, 5.3]);
 * - energy accounts: the reported parts (disk translation, rotation,
 *   vibration, wall energy) add up to E0 within the run's energy error;
 * - mirror symmetry: the disk at theta = 0 and the slab are mirror images of
 *   themselves under x -> -x, so vt -> -vt flips vt_out and omega_out and
 *   keeps e_n (to round-off); a disk shifted by d/4 off the slab's axis breaks it by far more;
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
#include "diskimpact/oblique.h"
#include "diskimpact/pairs.h"
#include "test_util.h"

#define A0 25.0     /* pair decay rate 1/d0 (the rigid wall's a0 of the reference run) */
#define RDISK 6.0   /* disk radius, d0 */

struct run_opts {
  double vn, vt, omega, dt;
  double kappa_w, mass_w, spacing, x_shift;   /* wall; kappa_w = 0: frozen (infinitely stiff); x_shift: the disk's offset */
  double thickness;                           /* wall thickness, d0; 0: the default 2 R */
  const char *scheme;                         /* NULL: verlet */
};

struct run_out {
  double e_n, vt_out, omega_out, vt_in, vy_in;
  double energy_err;      /* max |E - E0| over the run (checked every step) */
  double e0;              /* initial total energy */
  double contact_time;    /* force above 1% of its peak */
  double e_final;         /* disk translation + rotation + vibration + wall + pair at the end */
  int wall_points, steps;
  struct di_oblique_result r;
};

/* One impact through the library (di_oblique_run, src/experiment/oblique_lwall.c). */
static struct run_out run(const struct di_lattice *L, const struct run_opts *o)
{
  struct di_oblique_spec sp;
  di_oblique_spec_default(&sp, RDISK);
  sp.wall = DI_OWALL_LATTICE;
  sp.vt = o->vt;
  sp.omega = o->omega;
  sp.x0 = o->x_shift;
  sp.lw.spacing = o->spacing;
  sp.lw.kappa = o->kappa_w > 0 ? o->kappa_w : 1.0;
  sp.lw.mass = o->mass_w;
  if (o->thickness > 0) sp.lw.thickness = o->thickness;
  sp.frozen = o->kappa_w <= 0.0;
  sp.widen = 1;
  sp.surface_depth = 2.2 + 0.5;   /* rc + 0.5 */
  struct di_impact_opts io;
  di_impact_opts_default(&io);
  io.scheme = di_scheme_find(o->scheme ? o->scheme : "verlet");
  io.dt = o->dt;
  io.v = o->vn;
  io.energy_every = 1;
  struct run_out r = { 0 };
  struct di_error err;
  if (di_oblique_run(&L->body, &io, &sp, &r.r, &err)) { printf("FAIL: %s\n", err.msg); exit(1); }
  r.e_n = r.r.e_n;
  r.vt_out = r.r.vt_out;
  r.omega_out = r.r.omega_out;
  r.vt_in = r.r.vt_in;
  r.vy_in = -r.r.vn_in;
  r.e0 = r.r.e_total0;
  r.energy_err = r.r.imp.energy_error * fabs(r.e0);
  r.contact_time = r.r.imp.contact_time;
  r.e_final = r.r.trans_energy_out + r.r.rot_energy_out + r.r.vib_energy_disk + r.r.wall_energy_out + r.r.pair_energy_out;
  r.wall_points = r.r.wall_points;
  r.steps = (int)r.r.imp.steps;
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

/* 1. energy O(dt^2), the reported energies add up to the conserved total */
static void test_energy_momentum(const struct di_lattice *L)
{
  char what[400];
  /* 1. energy O(dt^2), accounts (kappa_w = 1, an oblique impact with spin) */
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
  const double parts = b.r.trans_energy_out + b.r.rot_energy_out + b.r.vib_energy_disk + b.r.wall_energy_out;
  snprintf(what, sizeof what, "energy accounts: translation %.6g + rotation %.3g + disk vibration %.6g + wall %.6g = %.9g vs E0 %.9g "
           "(|diff| %.2g <= max |dE| %.2g); wall energy > 1%% of E0", b.r.trans_energy_out, b.r.rot_energy_out, b.r.vib_energy_disk,
           b.r.wall_energy_out, b.e_final, b.e0, fabs(b.e_final - b.e0), b.energy_err);
  test_true(fabs(b.e_final - b.e0) <= b.energy_err + 1e-12 * b.e0 && b.r.pair_energy_out == 0.0 && b.r.wall_energy_out > 0.01 * b.e0 &&
            b.r.vib_energy_disk > 0.0 && parts == parts, what);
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
    /* A frozen wall's points below the pair law's reach (rc = 2.2 d0; the surface set is the top
     * 2.7 d0) never act on the disk: a 4 d0 slab (3620 points) gives the default 2 R = 12 d0 slab's
     * (10668 points) run exactly (e_n 0.872742994418, vt_out, omega_out, |dE|max, steps: all printed
     * digits equal; `test_pairs_impact 0 0.25` is the default slab). The bulk's spring energy, forces
     * and defect count, evaluated every step, made that one run 95% of this test's time (105 s CPU). */
    struct run_opts f = { .vn = 0.1, .dt = 0.01 * dd[i], .kappa_w = 0, .mass_w = dd[i] * dd[i], .spacing = dd[i],
                          .thickness = 4.0 };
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
