/* The sphere's mode table as CSV (docs/sphere.md §6): one row per
 * (family, l, n) multiplet, names first, then provenance and parameters. */
#include "diskimpact/sphere.h"
#include "diskimpact/table.h"

int di_sphere_modes_write_csv(FILE *fp, const struct di_sphere_table *t, int argc, char **argv)
{
  int nsph = 0, deg = 0;
  for (int i = 0; i < t->count; i++) {
    nsph += t->mode[i].family == DI_SPHERE_SPHEROIDAL;
    deg += t->mode[i].multiplicity;
  }
  const double rlt = di_sphere_ratio_lt(t->sigma);
  di_table_begin(fp, "family,n,l,omega_ct,omega_cl,multiplicity,U_R,V_R", argc, argv);
  di_tprintf(fp, "# model B sphere mode table: traction-free isotropic elastic sphere, Lamb's spheroidal and torsional "
                 "families (docs/sphere.md)\n");
  di_tprintf(fp, "# lmax = %d, cutoff omega R/c_t <= %.17g, sigma = %.17g, c_l/c_t = %.17g\n", t->lmax, t->xmax, t->sigma, rlt);
  di_tprintf(fp, "# multiplets: %d spheroidal (l >= 0, l = 1 translation excluded), %d torsional (l >= 1, l = 1 rotation "
                 "excluded); modes counted with multiplicity 2l+1: %d\n", nsph, t->count - nsph, deg);
  di_tprintf(fp, "# units: omega_ct = omega R/c_t (c_t = sqrt(mu/rho)), omega_cl = omega R/c_l; n = radial index from 0; "
                 "U_R, V_R = U(R), V(R) in R of the shape u = U Y e_r + V r grad Y (torsional: U_R = 0, V_R = W(R)), "
                 "Y real spherical harmonics with int Y^2 dOmega = 1, rho int |u|^2 dV = M\n");
  for (int i = 0; i < t->count; i++) {
    const struct di_sphere_mode *m = &t->mode[i];
    if (di_tprintf(fp, "%s,%d,%d,%.17g,%.17g,%d,%.17g,%.17g\n", m->family ? "torsional" : "spheroidal", m->n, m->l,
                   m->omega_ct, m->omega_ct / rlt, m->multiplicity, m->U1, m->V1) < 0)
      return DI_EIO;
  }
  return ferror(fp) ? DI_EIO : DI_OK;
}
