/* diskimpact/model.h — the model interface every experiment works through.
 *
 * A model is a const table of functions (struct di_model).  A *body* is one
 * instance of a model: its read-only data (lattice topology, mode tables),
 * created once and shared as const by every run.  A run owns a struct
 * di_state (coordinates, momenta, force cache) and never writes to the body,
 * so an OpenMP loop over runs needs no locks.
 *
 * Dynamics are Hamiltonian, H = H0(q, p) + V(q), with the split chosen so that
 * the flow of H0 is known exactly:
 *   model A (lattice): H0 = kinetic energy (free drift), V = springs + wall;
 *   model B (modal):   H0 = free flight + harmonic modes, V = wall only.
 * Splitting integrators alternate flow0 (exact H0 flow) and kicks by force();
 * RK4 uses deriv().  Each model works in its own internal units (model A:
 * d0 = m = kappa = 1; model B: R = M = c = 1) and converts through the
 * scale factors in struct di_body, so experiments report in README units.
 */
#ifndef DISKIMPACT_MODEL_H
#define DISKIMPACT_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "diskimpact/contact.h"
#include "diskimpact/error.h"

struct di_model;
struct di_rng;
struct di_scheme;
struct di_param;
struct di_body_estimate;
struct di_lattice_residual;

/* Every coordinate array (q, p, f and integrator stage copies) is allocated
 * with DI_PAD zero doubles past its n entries, so kernels may run whole SIMD
 * blocks past the end of a run of points (lanes masked, memory valid). */
#define DI_PAD 16

/* Common head of every model instance; a model's own struct embeds it as its
 * first member and casts back (see lattice.c, modal.c). Read-only after create. */
struct di_body {
  const struct di_model *model;
  size_t n;             /* number of generalised coordinates; q and p each hold n doubles */
  double mass;          /* total mass M in internal units */
  double radius;        /* R in internal length units */
  double c;             /* bar sound speed c = sqrt(Y/rho) in internal units */
  double a0;            /* wall stiffness a0 in internal 1/length */
  double wall_v;        /* wall prefactor: V0 (model A, per point) or V1 (model B) */
  double g;             /* uniform field pulling every mass element toward the wall (-y), an
                           acceleration in internal units (V += M g y_com); 0 after create, set by
                           the owner before any run (compress, Fig. 4) */
  const struct di_contact *wall; /* the law between this body's surface and the wall y = 0; NULL (as
                           created) = the exponential wall (a0, wall_v) of di_contact_wall_exp; set by
                           the owner before any run, like g (di_body_contact resolves it) */
};

/* Observables of the wall interaction at one configuration. */
struct di_wall {
  double force;         /* total wall force on the body, +y, internal units */
  double energy;        /* wall potential energy, internal units */
  double ymin;          /* lowest rim height (y of the point nearest the wall) */
};

/* The coordinates one thread owns in a threaded step (model hook share): entries
 * k * stride + i of q, p and f for the blocks k < nblk and lo <= i < hi. */
struct di_share {
  size_t lo, hi, stride;
  int nblk;
};

/* Doubles from a to the next cache-line (64-byte) boundary, 0 .. 7: element-wise loops run
 * these first, so that their vectors on arrays of the same alignment (di_state_alloc's q, p, f)
 * never straddle two lines. */
static inline size_t di_to_line(const double *a) { return (size_t)((0u - (uintptr_t)a) & 63u) / sizeof(double); }

/* Initial condition of one body: COM position (x, lowest rim point at y_gap),
 * velocity (vx, -v) and spin omega; today's normal impact is vx = omega = 0. */
struct di_init {
  double v;             /* normal impact speed (COM moving in -y, v_y = -v), internal units */
  double y_gap;         /* height of the lowest rim point above the wall at start */
  double temperature;   /* internal thermal energy scale (model A: T/(m c^2), B: T/(M c^2)); 0 = at rest */
  int keep_drift;       /* T>0: 0 = remove the sample's COM drift (impact speed exactly v), 1 = keep it */
  double vx;            /* COM velocity along the wall (+x), internal units; 0 = normal impact */
  double omega;         /* rigid spin about the COM (counter-clockwise +), internal 1/time; 0 = none */
  double x;             /* COM x position (model A: shift of the rest lattice), internal length */
};

/* Rigid-body motion of a body at (q, p): COM and spin. */
struct di_motion {
  double x, y;          /* centre of mass */
  double vx, vy;        /* its velocity */
  double L;             /* angular momentum about the COM (counter-clockwise +); 0 if the model has no spin */
  double inertia;       /* moment of inertia about the COM at q (model A: sum m r^2); 0 if none */
  double omega;         /* L / inertia: the rigid spin; 0 if none */
  int has_spin;         /* 1 when the model carries tangential motion and rotation (x, vx, L valid) */
};

/* One mass point of a body (model point hook), in internal units. */
struct di_point {
  double x, y;          /* position */
  double vx, vy;        /* velocity */
  double x0, y0;        /* rest site */
  int rim;              /* 1 for a rim point (3D: a surface point) */
  double z, vz, z0;     /* 3D bodies (model body "sphere"); 0 for a disk */
};

/* Per-run state. q, p, f are owned by the run (di_state_alloc/free). */
struct di_state {
  double t;             /* time, internal units */
  double *q;            /* n generalised coordinates */
  double *p;            /* n momenta */
  double *f;            /* n forces -dV/dq at q, valid iff f_valid == 1 */
  int f_valid;          /* 1 when f matches the current q; 2 when only the model's last force
                           pass (its by-products in work, observed()) is at q (RK4, integrate.h) */
  size_t force_evals;   /* number of force() calls made on this state */
  double *work;         /* model scratch (work_size doubles), e.g. bond forces */
};

struct di_model {
  const char *name;     /* "lattice", "modal" — the --model value */
  const char *doc;      /* one line for --help */
  /* ---- descriptor: what a caller needs to know without naming the model ---- */
  const char *size_name;      /* what di_body_size() counts: "points", "modes" */
  const char *size_key;       /* its JSON key / CSV column: "n_points", "n_modes" */
  const char *length_unit;    /* internal length unit: "d0", "R" */
  const char *time_unit;      /* internal time unit: "sqrt(m/kappa)", "R/c" */
  const char *energy_unit;    /* thermal energy unit of --temperature: "m c^2", "M c^2" */
  const char *default_scheme; /* integrator when none is named: "rk4", "sym4" */
  /* Default time step of a scheme (internal time units); NULL = sc->dt_default. */
  double (*dt_default)(const struct di_scheme *sc);
  /* DI_EINVAL with the reason when the scheme cannot integrate this model; NULL = all can. */
  int (*scheme_check)(const struct di_scheme *sc, struct di_error *err);
  /* Points or modes of a body (di_body_size). */
  int (*size)(const struct di_body *b);
  /* ---- parameters and construction (diskimpact/param.h, body.h) ---- */
  const char *body;           /* body shape, the --body value: "disk" (3D models: "sphere") */
  const struct di_param *params;  /* field table of the model's params struct (NULL-name terminated) */
  size_t params_size;         /* sizeof that struct */
  size_t params_offset;       /* where it lives in struct di_body_params (a new model: offsetof(..., any)) */
  /* Build a body from a params struct of this model (di_body_create). */
  int (*create)(const void *params, struct di_body **out, struct di_error *err);
  /* Upper estimates of a body's size before it is built (resource limits). */
  void (*estimate)(const void *params, struct di_body_estimate *e);
  /* Optional cross-field rules that need the run (NULL = none): model B's
   * parity auto becomes all iff temperature > 0 (internal energy units). */
  void (*params_resolve)(void *params, double temperature);
  /* Poisson's ratio of the body's material when the model fixes it (model A:
   * 1/3); 0 when it is the model's parameter "sigma" or not defined. */
  double poisson;
  /* JSON key of the defects() count ("plastic_flips"); NULL when defects is NULL. */
  const char *defects_key;
  /* ---- optional outputs (NULL = the model has none) ---- */
  /* Mass points of a body for point dumps (LAMMPS, final positions): their
   * number, and point i at (q, p) with its rest site and rim flag. */
  int (*points)(const struct di_body *b);
  void (*point)(const struct di_body *b, const double *q, const double *p, int i, struct di_point *pt);
  /* Residual deformation at q after the rigid motion is removed (diskimpact/lattice.h). */
  int (*residual)(const struct di_body *b, const double *q, double bond_tol, struct di_lattice_residual *r,
                  struct di_error *err);
  /* scratch doubles one state needs for force() */
  size_t (*work_size)(const struct di_body *b);
  void (*free)(struct di_body *b);
  /* Fill q, p with the initial condition (t = 0). rng may be NULL when T = 0. */
  int (*init_state)(const struct di_body *b, const struct di_init *ini,
                    struct di_state *s, struct di_rng *rng, struct di_error *err);
  /* Exact flow of H0 for time h (h may be negative). */
  void (*flow0)(const struct di_body *b, double h, double *q, double *p);
  /* f = -dV/dq at q; work is scratch; returns nothing, never fails. */
  void (*force)(const struct di_body *b, const double *q, double *f, double *work);
  /* Full Hamiltonian vector field: dq = dH/dp, dp = -dH/dq (for RK4). */
  void (*deriv)(const struct di_body *b, const double *q, const double *p,
                double *dq, double *dp, double *work);
  /* Total energy H(q, p). */
  double (*energy)(const struct di_body *b, const double *q, const double *p, double *work);
  /* Wall observables at q (cheap: touches only what is near the wall). */
  void (*wall)(const struct di_body *b, const double *q, struct di_wall *w);
  /* Centre of mass height and vertical velocity. */
  void (*com)(const struct di_body *b, const double *q, const double *p,
              double *y, double *vy);
  /* Irreversible defects at q (model A: flipped triangles); NULL if the model has none. */
  int (*defects)(const struct di_body *b, const double *q);
  /* Optional (NULL = none): the wall observables and the COM height at s->q taken
   * from the by-products of the last force pass (bitwise equal to wall() and
   * com()), so a time loop need not sweep the points again; returns 0 and
   * leaves w, ycom alone when it cannot give them (s->f not current and no sweep of its own:
   * then call wall(), com()); model A always gives them (one fused sweep when f is stale). */
  int (*observed)(const struct di_body *b, const struct di_state *s, struct di_wall *w, double *ycom);
  /* Optional (NULL = no): 1 when force() and flow0() of b may be called by every thread of an
   * OpenMP team at once, each doing its share with the barriers inside (model A, large disks:
   * one parallel region per integrator step, integrate.h); bitwise the serial result. */
  int (*team)(const struct di_body *b);
  /* Optional (NULL: thread id takes share id/nt of each half of the coordinates): the
   * coordinates thread id of nt kicks and drifts in threaded steps, the points its force pass
   * writes (model A: its slab of rows or planes, x, y (and z) of each), so that a step's
   * kicks, drifts and forces leave every cache line on one core.  Element-wise either way. */
  void (*share)(const struct di_body *b, int id, int nt, struct di_share *s);
  /* Optional (NULL = none): the kick p += hk f and then flow0(hd) in one pass over the
   * coordinates, bitwise the two apart (model A: the drift q += hd p is element-wise, so a
   * splitting step reads p once instead of twice); in a team step (di_team_active, integrate.h)
   * this thread's share of both. */
  void (*kick_flow0)(const struct di_body *b, double hk, const double *f, double hd, double *q, double *p);
  /* ---- bodies and contacts (scene.h, contact.h) ---- */
  /* COM position and velocity, angular momentum and spin at (q, p) (x, vx, L are 0 and has_spin 0
   * when the model has no such coordinates: model B today). */
  void (*motion)(const struct di_body *b, const double *q, const double *p, struct di_motion *m);
  /* The surface a contact law acts on at q, within `reach` of its lowest node (a model may
   * return more nodes); node arrays may point into q or into work (work_size doubles). */
  void (*surface)(const struct di_body *b, const double *q, double reach, struct di_surface *s, double *work);
  /* Add the generalised forces of node forces on the surface s (as surface() returned it) into f:
   * fx, fy indexed like the surface's coordinates (discrete: entry idx[i]; quadrature: node i);
   * fx may be NULL (model B takes fy only: its rim x is not formed). work as for surface(). */
  void (*surface_force)(const struct di_body *b, const struct di_surface *s, const double *fx, const double *fy,
                        double *f, double *work);
};

int di_state_alloc(struct di_state *s, const struct di_body *b, struct di_error *err);
void di_state_free(struct di_state *s);
/* Ensure s->f is the force at s->q. */
void di_state_force(const struct di_body *b, struct di_state *s);
/* The end of an init_state for a body whose q[0] is its COM height and p[0] the COM
 * momentum per unit mass (models B in 2D and 3D): q[0] = 0, the lowest surface point
 * found by the model's wall hook, then q[0] = y_gap - that height, p[0] = -v, and a
 * fresh clock (t, f_valid, force_evals = 0). */
void di_state_place_at_gap(const struct di_body *b, struct di_state *s, const struct di_init *ini);

void di_body_free(struct di_body *b);
/* The wall law of b: b->wall, or (NULL) its model's exponential wall built into *own. */
const struct di_contact *di_body_contact(const struct di_body *b, struct di_contact *own);
/* Point b's wall law at c (NULL = the model's exponential wall); before any run. */
void di_body_set_wall(struct di_body *b, const struct di_contact *c);

#endif
