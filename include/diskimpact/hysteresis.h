/* diskimpact/hysteresis.h — wall force against deformation during one impact
 * (the paper's Fig. 3), with the 2D Hertz curve and the quasi-static curve.
 *
 * Every quantity here is in README units (lengths in R, times in R/c, forces in
 * M c^2/R, energies in M c^2), whatever the model's internal units:
 * the records are divided by the factors of di_body_units (units.h), the one
 * conversion place; the exception among the experiment APIs, which otherwise
 * speak internal units (res below is internal).
 *
 * Two deformations are recorded at every step (docs/theory.md):
 *  - h_own: the disk's own compression, (rest distance COM - lowest rim
 *    point) - (current distance), without the wall's give (impact.h);
 *  - approach: the COM's approach to the wall, d = (y0 at the first step with
 *    F > contact_frac x peak) - y0, i.e. R - y0 up to a constant offset. It
 *    contains the wall's give y_min: d = h_own - y_min + const.
 * Loop areas (compression minus restitution branch, trapezoidal over every step):
 *  - area_approach = ∮ F dd = -∫ F dy0 = (1 - e^2) M v^2/2 exactly (work-energy
 *    theorem for the COM, M dv_y/dt = F): this is the energy left in vibration;
 *  - area_own = ∮ F dh_own = area_approach + ∮ F dy_min: the extra term is the
 *    work exchanged through the wall's give, not a dissipation; it need not vanish
 *    because the wall energy depends on the rim's shape, not on y_min alone.
 * Turning point: the step of maximal h_own (h_own' = 0). The quasi-static theory,
 * eq. (2d-quasi), F = pi Y (h + A h')/ln(4R/h), says that there F equals the
 * elastic (Hertz) force; turn_dev = F/F_Hertz(h_own) - 1 measures the violation. */
#ifndef DISKIMPACT_HYSTERESIS_H
#define DISKIMPACT_HYSTERESIS_H

#include <stddef.h>

#include "diskimpact/impact.h"
#include "diskimpact/theory.h"

/* One recorded step, README units. */
struct di_hyst_point {
  double t;             /* time, R/c */
  double force;         /* total wall force F_tot, M c^2/R */
  double h_own;         /* own compression, R */
  double approach;      /* COM approach d (see above), R */
  double ymin;          /* lowest rim height (the wall's give), R */
  double vy;            /* COM velocity, c */
};

struct di_hysteresis {
  size_t n, cap;        /* recorded points */
  struct di_hyst_point *p;
  struct di_impact_result res;  /* the impact (internal units, as returned by di_impact_run) */
  double v;             /* impact speed v_in, c */
  double e;             /* coefficient of restitution */
  double loss;          /* (1 - e^2) v^2/2, M c^2 (M = 1): energy left in vibration */
  double area_approach; /* ∮ F dd, M c^2 */
  double area_own;      /* ∮ F dh_own, M c^2 */
  double area_give;     /* ∮ F dy_min = area_own - area_approach, M c^2 */
  double peak_force;    /* max F, M c^2/R */
  double h_max;         /* max h_own (turning point), R */
  double t_turn;        /* time of h_max, R/c */
  double force_turn;    /* F at the turning point, M c^2/R */
  double hertz_turn;    /* Hertz force F_H(h_max), eq. (hertz) with the chosen constant */
  double turn_dev;      /* force_turn / hertz_turn - 1 */
  double force_vturn;   /* F where the COM velocity changes sign (d' = 0), interpolated */
  double h_vturn;       /* h_own there */
  double hertz_vturn;   /* F_H(h_vturn) */
};

/* Run one impact of body b with options o (o->observe is overridden) and record
 * F(t), h_own(t), d(t). hz names the Hertz law used for hertz_turn. */
int di_hysteresis_run(const struct di_body *b, const struct di_impact_opts *o, const struct di_hertz *hz,
                      struct di_hysteresis *hy, struct di_error *err);
void di_hysteresis_free(struct di_hysteresis *hy);
/* Trapezoidal ∮ F dx over the recorded points, x = h_own (which 0), approach (1), ymin (2). */
double di_hysteresis_area(const struct di_hysteresis *hy, int which);

/* The quasi-static curves of Fig. 3 (di_qs2d_curve, di_qs2d_curve_law) are theory: theory.h. */

#endif
