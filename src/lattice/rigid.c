/* Rigid motion removed from a lattice configuration (diskimpact/lattice.h):
 * the one place where the final positions of Fig. 11 and impact --final are
 * taken to the COM frame and un-rotated by di_lattice_residual's angle. */
#include <math.h>

#include "diskimpact/lattice.h"

void di_lattice_unrotate(const struct di_lattice *L, const double *q, double rot, double *xc, double *yc, double *xr, double *yr)
{
  const int N = L->npoints;
  double mx = 0, my = 0;
  for (int k = 0; k < N; k++) { mx += q[k]; my += q[N + k]; }
  mx /= N;
  my /= N;
  const double cp = cos(rot), sp = sin(rot);
  for (int k = 0; k < N; k++) {
    double x = q[k] - mx, y = q[N + k] - my;
    if (xc) xc[k] = x;
    if (yc) yc[k] = y;
    if (xr) xr[k] = cp * x + sp * y;
    if (yr) yr[k] = -sp * x + cp * y;
  }
}
