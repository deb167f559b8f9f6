/* diskimpact/modal.h — model B: a continuum elastic disk expanded in its
 * free-vibration modes (Gerl & Zippelius 1999; SPEC §3).
 *
 * Internal units: R = M = c = 1 (c = sqrt(Y/rho)), so times are in R/c,
 * energies in M c^2.  Layout of q (and p): q[0] = COM height y0, q[1..N] =
 * mode amplitudes Q_j (n = N + 1). */
#ifndef DISKIMPACT_MODAL_H
#define DISKIMPACT_MODAL_H

#include "diskimpact/model.h"

extern const struct di_model di_model_modal;

struct di_modal_params {
  int nmax;             /* highest angular order n (>= 1) */
  double kmax;          /* cutoff on k_l R = omega R / c_l (> 0) */
  double sigma;         /* Poisson's ratio, in (-1, 1); default 1/3 */
  double a0;            /* wall stiffness in 1/R (> 0); V1 = M c^2 a0 R / 2 */
  int nquad;            /* rim quadrature points on the contact arc; 0 = automatic */
};

struct di_modal;
int di_modal_create(const struct di_modal_params *par, struct di_modal **out, struct di_error *err);
void di_modal_free(struct di_modal *m);
/* Number of modes (excluding COM) of the body. */
int di_modal_nmodes(const struct di_modal *m);

#endif
