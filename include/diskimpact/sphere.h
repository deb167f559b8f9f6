/* diskimpact/sphere.h — model B in 3D: the isotropic elastic sphere expanded
 * in its free-vibration modes (Lamb 1882; derivation in docs/sphere.md).
 *
 * Units: R = 1 and c_t = sqrt(mu/rho) = 1, so frequencies are omega R / c_t
 * ("omega_ct").  A mode is (family, l, m, n): l the angular degree, m = -l..l
 * (the 2l + 1 degenerate partners; the table lists one row per (family, l, n)
 * with its multiplicity), n = 0, 1, ... the radial index by increasing
 * frequency.  Shapes use real spherical harmonics Y_lm normalised to 1 on the
 * unit sphere; for m = 0 (the axisymmetric modes a normal impact excites)
 * Y_l0(theta) = sqrt((2l+1)/4pi) P_l(cos theta), theta the polar angle.
 *
 *   spheroidal: u = U(r) Y e_r + V(r) r grad Y            (u_theta = V dY/dtheta)
 *   torsional:  u = -W(r) e_r x r grad Y                  (u_phi = -W dY/dtheta for m = 0)
 * normalised so that rho int |u|^2 dV = M (the sphere's mass), i.e.
 *   int_0^1 (U^2 + l(l+1) V^2) r^2 dr = 4 pi / 3,   int_0^1 l(l+1) W^2 r^2 dr = 4 pi / 3. */
#ifndef DISKIMPACT_SPHERE_H
#define DISKIMPACT_SPHERE_H

#include <stdio.h>

#include "diskimpact/error.h"

enum di_sphere_family {
  DI_SPHERE_SPHEROIDAL = 0,   /* l >= 0 (l = 0: radial breathing); l = 1 rigid translation excluded */
  DI_SPHERE_TORSIONAL = 1     /* l >= 1; l = 1 rigid rotation excluded */
};

/* One (family, l, n) multiplet. */
struct di_sphere_mode {
  int family;           /* enum di_sphere_family */
  int l;                /* angular degree */
  int n;                /* radial index 0, 1, ... within (family, l), by increasing frequency */
  int multiplicity;     /* 2 l + 1 */
  double omega_ct;      /* omega R / c_t: the root of the frequency equation */
  double A, B;          /* spheroidal potentials phi = A j_l(k r) Y, chi = B j_l(K r) Y; torsional: W = A j_l(K r) */
  double U1, V1;        /* U(R), V(R) of the normalised shape (spheroidal; U1 >= 0, or V1 > 0 when U1 = 0);
                           torsional: U1 = 0, V1 = W(R) > 0 */
};

struct di_sphere_table {
  double sigma;         /* Poisson's ratio, in (-1, 1/2) */
  int lmax;             /* l <= lmax */
  double xmax;          /* omega R / c_t <= xmax */
  int count;
  struct di_sphere_mode *mode;  /* sorted by (family, l, n) */
  double min_gap;       /* smallest gap between consecutive roots of one (family, l) (resolution check) */
};

/* c_l / c_t = sqrt(2 (1 - sigma) / (1 - 2 sigma)). */
double di_sphere_ratio_lt(double sigma);

/* Build the table of every multiplet with l <= lmax and 0 < omega R/c_t <= xmax
 * of both families (rigid modes excluded); roots bracketed on a grid of step
 * dx (0 = default 0.01) and polished with Brent.  lmax in [0, 400], xmax in
 * (0, 400], sigma in (-1, 0.5). */
int di_sphere_modes_build(int lmax, double xmax, double sigma, double dx, struct di_sphere_table **out,
                          struct di_error *err);
void di_sphere_modes_free(struct di_sphere_table *t);

/* Scaled frequency functions at x = omega R / c_t: zero exactly at the
 * eigenfrequencies, O(1), no poles (docs/sphere.md eq. freq). */
double di_sphere_freqfun(int l, double x, double sigma);   /* spheroidal */
double di_sphere_torsfun(int l, double x);                 /* torsional (sigma-free) */
/* Lowest grid point of degree l: no root of either family lies below it. */
double di_sphere_xlo(int l);
/* Sign changes of the family's function on (x_lo, xmax] with step dx,
 * evaluated point by point (an independent count for the tests). */
int di_sphere_count_grid(int family, int l, double xmax, double sigma, double x_lo, double dx);

/* Radial functions of a mode at r in [0, 1]: spheroidal (U, V); torsional
 * (0, W).  Also valid a little past r = 1 (analytic continuation). */
void di_sphere_mode_radial(const struct di_sphere_mode *m, double sigma, double r, double *U, double *V);
/* The m = 0 partner's displacement at (r, theta): components along e_r,
 * e_theta, e_phi (theta the polar angle from the symmetry axis). */
void di_sphere_mode_field(const struct di_sphere_mode *m, double sigma, double r, double theta, double u[3]);
/* Surface displacement (r = R) of the normalised m = 0 shape at polar angle
 * theta: u_r, u_theta (spheroidal; u_phi = 0) or u_phi in *ut (torsional, u_r = 0). */
void di_sphere_mode_surface(const struct di_sphere_mode *m, double theta, double *ur, double *ut);

/* Independent route (src/sphere/ritz.c): Rayleigh-Ritz on a polynomial basis
 * (U, V or W = r^(l-1) P_k(2 r^2 - 1), k < nbasis), the strain energy and
 * kinetic energy of the m = 0 field integrated over (r, theta) with
 * Gauss-Legendre, generalised eigenproblem by LAPACK dsygv.  No Bessel
 * function, no boundary condition imposed (traction-free is natural).
 * Writes the nev lowest nonzero omega R / c_t into omega; returns the number
 * written or a negative status. */
int di_sphere_ritz(int family, int l, double sigma, int nbasis, int nev, double *omega, struct di_error *err);

/* ---- the axisymmetric sphere on a wall (src/sphere/modal3d.c, docs/sphere.md §7) ----
 * A normal impact at T = 0: COM height y0 + the m = 0 spheroidal modes.
 * Internal units R = M = c = 1 with c = sqrt(Y/rho) the bar speed (as the
 * 2D model B), so omega_j = omega_ct c_t/c = omega_ct / sqrt(2 (1 + sigma)).
 * H = P0^2/2 + sum_j (P_j^2 + omega_j^2 Q_j^2)/2 + W0 int exp(-a0 y) dOmega over
 * the lower hemisphere, W0 = M c^2 a0 R / (4 pi); q[0] = y0, q[1..N] = Q_j.
 * Model descriptor name "modal", body "sphere" (registered in di_models[]). */
struct di_model;
extern const struct di_model di_model_modal_sphere;   /* registered: --model modal --body sphere */
#include "diskimpact/param.h"
struct di_body;
struct di_body_estimate;
/* Its parameter table (src/sphere/params3d.c): lmax, wmax, sigma, a0, npanel. */
extern const struct di_param di_sphere_modal_param_table[];
int di_sphere_modal_create_hook(const void *params, struct di_body **out, struct di_error *err);
void di_sphere_modal_estimate_hook(const void *params, struct di_body_estimate *e);

struct di_sphere_modal_params {
  int lmax;             /* highest degree l of the m = 0 spheroidal modes kept (>= 0) */
  double wmax;          /* cutoff on omega R / c_t (> 0) */
  double sigma;         /* Poisson's ratio in (-1, 0.5) */
  double a0;            /* wall stiffness in 1/R (> 0) */
  int npanel;           /* Gauss-Legendre panels (8 nodes each) on theta in [0, pi/2]; 0 = automatic */
};

/* Defaults: lmax 30, wmax 30, sigma 1/3, a0 500 (1/R), npanel 0 (automatic). */
void di_sphere_modal_params_default(struct di_sphere_modal_params *par);

struct di_sphere_modal;
int di_sphere_modal_create(const struct di_sphere_modal_params *par, struct di_sphere_modal **out, struct di_error *err);
void di_sphere_modal_free(struct di_sphere_modal *m);
int di_sphere_modal_nmodes(const struct di_sphere_modal *m);
int di_sphere_modal_nnodes(const struct di_sphere_modal *m);
/* The j-th mode of the body (0-based, j < nmodes). */
const struct di_sphere_mode *di_sphere_modal_mode(const struct di_sphere_modal *m, int j);
/* Height of the surface point at material polar angle theta (from the
 * downward axis) for coordinates q (the exact field, no quadrature). */
double di_sphere_modal_height(const struct di_sphere_modal *m, const double *q, double theta);

/* The mode table as CSV (di_table_begin: names, provenance, '#' parameters, data). */
int di_sphere_modes_write_csv(FILE *fp, const struct di_sphere_table *t, int argc, char **argv);

#endif
