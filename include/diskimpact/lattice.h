/* diskimpact/lattice.h — model A: a triangular lattice of mass points joined
 * by nearest-neighbour linear springs (docs/models.md §2).
 *
 * Internal units: lattice constant d0 = 1, point mass m = 1, spring constant
 * kappa = 1, so the bar sound speed c = d0 sqrt(kappa/m) = 1 and the time unit
 * is sqrt(m/kappa) = d0/c.  Continuum limit (Hoover 1991): Y = 2 kappa/sqrt(3),
 * sigma = 1/3, rho = 2 m/(sqrt(3) d0^2).
 *
 * Layout of q (and p): x of every point, then y of every point (n = 2 N). */
#ifndef DISKIMPACT_LATTICE_H
#define DISKIMPACT_LATTICE_H

#include "diskimpact/model.h"

extern const struct di_model di_model_lattice;

enum di_wall_mode { DI_WALL_ALL = 0, DI_WALL_RIM = 1 };
/* Spring law: the paper's (kappa/2)(|r_ij| - d0)^2, or its linearisation
 * (kappa/2)(e0_ij . (u_j - u_i))^2 about the rest lattice (force_linear.c). */
enum di_spring_law { DI_SPRINGS_NONLINEAR = 0, DI_SPRINGS_LINEAR = 1 };

struct di_lattice_params {
  double radius;        /* R in d0 (>= 2); sites with |r| <= R (1 + 1e-12) are kept */
  double theta;         /* orientation, radians: theta = 0 puts one bond direction along x */
  double a0;            /* wall stiffness a0 in 1/d0 (> 0); V0 = m c^2 a0 d0 / 2 */
  int wall;             /* enum di_wall_mode: every point or only rim points feel the wall */
  double kappa_disorder;/* relative spread of spring constants (uniform in [1-s, 1+s]); 0 = none */
  uint64_t disorder_seed;/* seed of the spring-constant disorder */
  int springs;          /* enum di_spring_law (0 = nonlinear, the paper's) */
};

/* A contiguous run of bonds (a + k, b + k), k = 0 .. len-1. */
struct di_bond_seg { int a, b, len, dir; };  /* dir 0: a1, 1: a2, 2: a2 - a1 */

/* Force-kernel layout (force.c): the a2 and a2 - a1 bonds of the point pair
 * rows (j, j+1) in one loop over the a-sites a .. a+len-1, whose a2 partner
 * is b + k and a2 - a1 partner b + k - 1. */
struct di_row_pair { int a, b, len; };

struct di_lattice {
  struct di_body body;  /* head: n = 2 N, mass = N, radius = R, c = 1, a0, wall_v = V0 */
  struct di_lattice_params par;
  int npoints;          /* N */
  int nbonds;           /* number of springs */
  int nrim;             /* points with fewer than 6 neighbours */
  int *rim;             /* indices of the rim points */
  int *ai, *aj;         /* axial lattice indices of each point: position = ai a1 + aj a2 (unrotated) */
  double *x0, *y0;      /* rest positions (rotated, centred on the central site) */
  int nseg;             /* bond segments (three directions, row by row) */
  struct di_bond_seg *seg;
  double *kbond;        /* per-bond spring constants (NULL when uniform), in segment order */
  int maxseg;           /* longest segment */
  double *kdir;         /* 3 N: constant of the bond from point s in direction d at kdir[d N + s], 0 if none */
  int nrp;              /* row pairs of the kernel */
  struct di_row_pair *rp;
  int maxrp;            /* longest row pair */
  int ntri;             /* elementary triangles (for plastic-flip detection) */
  int *tri;             /* 3 ntri point indices, counter-clockwise at rest */
};

/* Build the lattice. */
int di_lattice_create(const struct di_lattice_params *par, struct di_lattice **out,
                      struct di_error *err);
void di_lattice_free(struct di_lattice *L);
/* Number of points of a disk of radius R (d0 units), without building it. */
int di_lattice_count(double radius);
/* Spring energy only (no wall, no kinetic). */
double di_lattice_spring_energy(const struct di_lattice *L, const double *q);
/* Linearised springs (force_linear.c): forces into f (2 N, overwritten), energy. */
void di_lattice_linear_forces(const struct di_lattice *L, const double *q, double *f);
double di_lattice_linear_energy(const struct di_lattice *L, const double *q);
/* Number of elementary triangles whose signed area is negative (flipped). */
int di_lattice_flipped(const struct di_lattice *L, const double *q);

/* Residual (irreversible) deformation of a configuration q against the rest
 * lattice, after removing the rigid motion (least-squares translation and
 * rotation, 2D Kabsch).  Lengths in d0.  On a vibrating body this is the
 * instantaneous deformation: compare with a non-plastic run (the elastic floor). */
struct di_lattice_residual {
  int flipped;          /* triangles with negative signed area */
  double rim_rms, rim_max;   /* RMS and max |u . r0^| of the rim points (radial residual displacement) */
  double circle_rms, circle_max; /* RMS and max |distance to the best-fit circle (Kasa) - its radius| of the rim */
  double circle_rms0;   /* the same for the rest rim (the lattice's own roughness; the floor of circle_rms) */
  double circle_radius; /* radius of the best-fit circle (rest rim: see circle_radius0) */
  double circle_radius0;
  double disp_rms;      /* RMS residual displacement of all points */
  int bonds_strained;   /* bonds with |length - d0| > bond_tol */
  double bond_tol;      /* the threshold used */
  double strain_max;    /* max |length - d0| over all bonds */
  double rot;           /* rigid rotation removed, radians */
  double dx, dy;        /* rigid translation removed (centroid shift) */
};
int di_lattice_residual(const struct di_lattice *L, const double *q, double bond_tol,
                        struct di_lattice_residual *r, struct di_error *err);
/* Rigid motion removed (src/lattice/rigid.c): positions relative to the
 * centroid of q (xc, yc) and, with the rotation rot (r->rot above) undone,
 * xr = cos(rot) xc + sin(rot) yc, yr = -sin(rot) xc + cos(rot) yc; d0, each
 * array npoints long, any may be NULL. */
void di_lattice_unrotate(const struct di_lattice *L, const double *q, double rot, double *xc, double *yc, double *xr,
                         double *yr);

/* Continuum constants of the lattice (docs/models.md §2), in units of kappa, m, d0. */
double di_lattice_young(void);       /* Y = 2 kappa / sqrt(3) */
double di_lattice_density(void);     /* rho = 2 m / (sqrt(3) d0^2) */

#endif
