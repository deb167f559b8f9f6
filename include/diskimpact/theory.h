/* diskimpact/theory.h — quasi-static contact theory of the 2D disk (paper sections 2, 5, 6).
 *
 * Units (docs/models.md §1) unless a function says otherwise: lengths in R, speeds in c = sqrt(Y/rho),
 * times in R/c, masses in M = rho pi R^2, forces per unit length in M c^2/R. Then
 * Y = rho c^2 = 1/pi and pi Y = M c^2/R^2 = 1. Poisson's ratio sigma defaults to 1/3.
 * Nothing here exits or aborts: fallible calls return an enum di_status and fill err.
 * Formulas, derivations and corrected misprints: docs/theory.md. */
#ifndef DISKIMPACT_THEORY_H
#define DISKIMPACT_THEORY_H

#include <stddef.h>

#include "diskimpact/error.h"

/* ---- 2D Hertz law: h = (F/(pi Y)) [ln(K R pi Y/F) - C], i.e. with u = F/(pi Y),
 *      h = u [ln(K R/u) - C]   (docs/theory.md §1) ---- */
enum di_hertz_constant {
  DI_HERTZ_GZ = 0,          /* eq. (hertz) as printed (Gerl & Zippelius 1999): K = 4/(1-sigma^2), C = 1 + sigma */
  DI_HERTZ_PRINTED_C1 = 1,  /* the printed form with C = 1 (K = 4/(1-sigma^2)); formerly called "johnson", which
                               it is not: Johnson's cylinder formulas have no (1-sigma^2) inside the log */
  DI_HERTZ_IMPACT = 2       /* derived here: free disk held against a rigid wall by a uniform body force,
                               h = approach of the COM to the contact; K = 1, C = (1 + sigma)/4 */
};
struct di_hertz {
  double radius;                    /* R, in R (default 1) */
  double young;                     /* 2D Young's modulus Y, in M c^2/R^2 (default 1/pi) */
  double sigma;                     /* Poisson's ratio (default 1/3) */
  enum di_hertz_constant constant;  /* O(1) constant C (default DI_HERTZ_GZ) */
};

void di_hertz_default(struct di_hertz *hz);
/* The constants C and K of the law's form h = u [ln(K R/u) - C]. */
double di_hertz_c(const struct di_hertz *hz);
double di_hertz_k(const struct di_hertz *hz);
/* Name of the constant: "gz", "printed-c1", "impact". */
const char *di_hertz_name(const struct di_hertz *hz);
/* Effective log L(h) = pi Y h / F(h) on the increasing branch (L > 1): the root of
 * L - ln L = ln(K R/h) - C (Newton); for h >= h_max, L = 1 (the law continued linearly,
 * F = pi Y h, outside its validity). Used by the quasi-static equation with a law. */
double di_hertz_leff(const struct di_hertz *hz, double h);
/* h(F) of eq. (hertz); F per unit length (M c^2/R), h in R; 0 for F <= 0. */
double di_hertz_h(const struct di_hertz *hz, double F);
/* Small-oscillation period of a disk resting on the exponential wall under a
 * field g: the rigid disk on the wall (stiffness a0 M g) in series with the
 * quasi-static 2D Hertz compliance at F = M g (default law). README units:
 * a0_R = a0 R, g_R = g R/c^2; the period in R/c (compress, Fig. 4). */
double di_hertz_period_series(double a0_R, double g_R);
/* h(F) has its maximum at F_max = pi Y u*, u* = K R e^{-(1+C)}, with h_max = u*
 * (dh/dF = 0 there). F(h) is single-valued only on [0, h_max]. */
void di_hertz_max(const struct di_hertz *hz, double *F_max, double *h_max);
/* Inverse F(h) on the monotone branch 0 <= F <= F_max (Brent bracketing, GSL).
 * h > h_max: *F = F_max and DI_EINVAL (no elastic force can produce such h). */
int di_hertz_force(const struct di_hertz *hz, double h, double *F, struct di_error *err);
/* Small-h form F = pi Y h / ln(4R/h) (Gerl & Zippelius); 0 for h <= 0; DI-free, valid h < 4R. */
double di_hertz_force_small(const struct di_hertz *hz, double h);

/* ---- Quasi-static impact equations ---- */
enum di_qs_end {
  DI_QS_END_FORCE = 0,  /* contact ends when the total force returns to zero (default) */
  DI_QS_END_H0 = 1      /* contact ends when h returns to 0 (Schwager-Poeschel 1998, Ramirez 1999) */
};

struct di_qs_opts {
  double A;             /* dissipative constant: 2D in R/c; 3D in the time unit of k_h (default 0) */
  double k;             /* 3D only: k_h of eq. (oppenheim) (default 1) */
  enum di_qs_end end;   /* end-of-contact criterion */
  double epsabs;        /* odeiv2 absolute tolerance on (h, h') (default 1e-14) */
  double epsrel;        /* odeiv2 relative tolerance (default 1e-12) */
  double t_max;         /* give up after this time (default 1e5) */
  const struct di_hertz *law; /* 2D elastic law: NULL = the paper's ln(4/h) (default); else
                                 h'' = -(h + A h')/L(h), L = di_hertz_leff (README units: R = 1, pi Y = 1) */
};

struct di_qs_result {
  double e;             /* -h'(end)/v */
  double tau;           /* contact time, from h = 0 to the end criterion */
  double h_max;         /* maximal compression */
  double t_hmax;        /* time of h_max */
  size_t steps;         /* accepted odeiv2 steps */
};

void di_qs_default(struct di_qs_opts *o);
/* 2D, eq. (2d-quasi) in README units (M = 1, pi Y = 1, R = 1):
 *   h'' = -(h + A h') / ln(4/h),  h(0) = 0, h'(0) = v;  v in c, 0 < v < 1. */
int di_qs2d_run(double v, const struct di_qs_opts *o, struct di_qs_result *r, struct di_error *err);
/* 3D, eq. (oppenheim): h'' = -k (h^{3/2} + A sqrt(h) h'), h(0) = 0, h'(0) = v (units of k). */
int di_qs3d_run(double v, const struct di_qs_opts *o, struct di_qs_result *r, struct di_error *err);
/* Elastic 2D potential per unit mass U(h) = int_0^h x/ln(4/x) dx = 16 E1(2 ln(4/h)) (c^2). */
double di_qs2d_potential(double h);
/* Independent route for A = 0: tau = 2 int_0^{h*} dh / sqrt(v^2 - 2U(h)), U(h*) = v^2/2
 * (GSL qags). tau in R/c, h_star in R. */
int di_qs2d_tau_quad(double v, double *tau, double *h_star, struct di_error *err);
/* Contact-time law tau = pi sqrt(ln(4/v)) (R/c; leading log of the quasi-static oscillator). */
double di_contact_time_law(double v);
/* The paper's fit to model A: tau = 3.21758 sqrt(ln(4/v)) (R/c). */
double di_contact_time_fit(double v);

/* 3D Hertz constant k_h of eq. (3), h'' = -k_h h^{3/2}. */
enum di_kh_geometry {
  DI_KH_TWO_SPHERES = 0,  /* identical spheres, h = 2R - |r1 - r2|, M0 = sphere mass */
  DI_KH_SPHERE_WALL = 1   /* sphere on a rigid flat wall, h = R - y0 */
};
double di_kh_3d(enum di_kh_geometry g, double R, double Y0, double sigma, double M0);
/* C1 = sqrt(pi) Gamma(3/5) / (2^{1/5} 5^{2/5} Gamma(21/10)) = 1.15344...:
 * 1 - e = C1 A k^{2/5} v^{1/5} + O(A^2) for eq. (oppenheim). */
double di_qs3d_c1(void);

/* ---- Thermal diffusion, section 5 ---- */
struct di_thermal_material {
  double kappa_T;  /* thermal conductivity */
  double T0;       /* temperature without deformation */
  double alpha;    /* thermal expansion rate */
  double cp;       /* heat capacity at constant pressure */
  double young;    /* 2D Young's modulus Y */
  double sigma;    /* Poisson's ratio */
  double radius;   /* disk radius R */
};                 /* any consistent units; E_dot comes out in kappa_T T0 alpha^2 Y F/(Cp^2 R) */

/* Paper's gamma0 = (pi^2 + 128 - 32 pi)/(256 pi^2), eq. (a23.2). */
double di_thermal_gamma0_paper(void);
/* Contact half-width of eq. (a6) as printed: a^2 = 4 F R (1-sigma^2)/Y. */
double di_thermal_halfwidth(const struct di_thermal_material *m, double F);
/* Paper's estimate, eq. (a23.1): E_dot = -gamma0 kappa_T T0 Y alpha^2 F/(Cp^2 (1-sigma^2) R). */
double di_thermal_edot_estimate(const struct di_thermal_material *m, double F);
/* Full E_dot = -(kappa_T T0 alpha^2 p0^2/(4 Cp^2)) G(R/a), p0 = 2F/(pi a), a from eq. (a6). */
int di_thermal_edot_full(const struct di_thermal_material *m, double F, double *edot,
                         struct di_error *err);

/* Exact 2D Hertz stress trace (half-plane, McEwen/Johnson 1985 §5.6) in scaled coordinates
 * x^ = x/a, y^ = y/a (y = depth into the body, >= 0):
 *   sigma_ii/p0 = -2 [Re sqrt(1 + zeta^2) - y^],  zeta = y^ + i x^,
 * and its gradient d/dx^, d/dy^ (so grad sigma_ii = p0/a (gx, gy)). */
void di_hertz_trace(double xh, double yh, double *s, double *gx, double *gy);
/* Eq. (a5) with the prefactor y read as y^ (as printed, p0 y has the wrong dimension): the
 * components sigma_xx/p0, sigma_yy/p0. Their sum is y^ times the printed (a5b). */
void di_hertz_stress_a5(double xh, double yh, double *sxx, double *syy);
/* Eq. (a5b) exactly as printed (inconsistent with (a9) and (a10): for documentation/tests). */
double di_hertz_trace_a5b(double xh, double yh);
/* Eq. (a10) with the missing 1/a restored, by GSL quadrature: sigma_ii/p0 at (x^, y^ > 0). */
int di_hertz_trace_a10(double xh, double yh, double *s, struct di_error *err);

enum di_thermal_domain {
  DI_THERMAL_FLAT = 0,    /* disk of radius R^ cut flat by y^ = 0 along the contact |x^| <= 1 */
  DI_THERMAL_TANGENT = 1  /* undeformed disk tangent to y^ = 0 at the origin (paper's Fig. 10) */
};

struct di_thermal_g {
  double G;        /* int_D |grad^ (sigma_ii/p0)|^2 dx^ dy^ (dimensionless) */
  double G_err;    /* quadrature error estimate */
  double G_strip;  /* part with |x^| < 1 (direct route only; NaN otherwise) */
  double G_outer;  /* part with |x^| > 1 (direct route only; NaN otherwise) */
};
/* G(R^) by the conformal map zeta = sinh(u + i w), where |grad^ sigma^|^2 dA^ = 4 e^{-2u} du dw
 * (the edge singularity disappears); GSL qags over w. R^ > 1. Half-plane limit: 2 pi. */
int di_thermal_g_mapped(double Rhat, enum di_thermal_domain d, double epsrel,
                        struct di_thermal_g *g, struct di_error *err);
/* Same integral in physical coordinates, nested GSL qagp with a break at the edge |x^| = 1
 * (the 1/rho singularity there is integrable). Independent check; slower. */
int di_thermal_g_direct(double Rhat, enum di_thermal_domain d, double epsrel,
                        struct di_thermal_g *g, struct di_error *err);
/* Eq. (a14) closed form as printed: 2 + 4R^(1 - sqrt(1 + 1/(4R^2))) - atan(2R^). */
double di_thermal_a14(double Rhat);
/* The paper's inner+outer estimate, prefactors made consistent with (a9)/(a11):
 * G_est = 8 * (a14) + 2 * I(a18, exact over its theta limits) -> 4(4-pi) + pi/4. */
double di_thermal_g_estimate(double Rhat);
/* The value of G implied by the printed gamma0: G = 4 pi^2 gamma0 (E_dot = -gamma kappa..., gamma = G/(4 pi^2)). */
double di_thermal_g_paper(void);

/* ---- Plastic scaling, section 6 ---- */
struct di_plastic_scaling {
  double exponent;   /* e ~ v^exponent: -1/3 in 2D, -1/4 in 3D (Johnson 1985) */
  const char *form;  /* prefactor form, e.g. "p_d^(2/3) R^(1/3) Y^(-1/2) M^(-1/6)" */
};
/* dim = 2 or 3; DI_EINVAL otherwise. */
int di_plastic_scaling(int dim, struct di_plastic_scaling *s, struct di_error *err);
/* 2D prefactor C of e = C v^(-1/3) from eq. (e-plastic), up to an O(1) factor:
 * C = p_d^(2/3) R^(1/3) / (Y^(1/2) M^(1/6)). */
double di_plastic_prefactor_2d(double p_d, double R, double Y, double M);
/* Least squares ln e = ln C - alpha ln v (gsl_fit_linear); alpha_err from the scatter. n >= 3. */
int di_fit_power(const double *v, const double *e, size_t n, double *alpha, double *alpha_err,
                 double *prefactor, struct di_error *err);

/* Quasi-static curve: eq. (2d-quasi) in README units, h'' = -(h + A h')/ln(4/h),
 * with A chosen (bisection in ln A) so that its e equals e_target; n samples
 * (h, F = (h + A h')/ln(4/h)) equally spaced in time over the contact, into
 * h[n], F[n]. e_target = 1 gives A = 0 (the elastic curve). */
int di_qs2d_curve(double v, double e_target, int n, double *A, double *h, double *F, struct di_error *err);
/* The same with a 2D elastic law (NULL = the paper's ln(4/h); theory.h di_qs_opts.law). */
int di_qs2d_curve_law(double v, double e_target, int n, const struct di_hertz *law, double *A, double *h, double *F,
                      struct di_error *err);

#endif
