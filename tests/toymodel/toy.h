/* The toy third model (docs/architecture.md, "Adding a model"): a rigid disk
 * with a single breathing mode, kept as a test model. */
#ifndef DI_TOY_H
#define DI_TOY_H

#include "diskimpact/model.h"

/* Internal units R = M = c = 1. q = (y, Q): COM height and the breathing
 * amplitude (radial rim displacement, in R); p = (M dy/dt, m_b dQ/dt). */
struct toy_params {
  double omega;         /* breathing frequency, c/R */
  double mode_mass;     /* m_b / M */
  double a0;            /* wall stiffness, 1/R; V1 = M c^2 a0 R / 2 */
};

extern const struct di_model di_model_toy;

#endif
