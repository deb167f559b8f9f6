/* An independent route to the sphere's frequencies: Rayleigh-Ritz on a
 * polynomial basis, no Bessel function and no boundary condition (the free
 * surface is the natural condition of the energy functional; docs/sphere.md §5).
 *
 * The m = 0 field of degree l, P = P_l(x), x = cos(theta):
 *   spheroidal  u_r = U(r) P, u_theta = V(r) dP/dtheta = -V sin(theta) P'(x)
 *   torsional   u_phi = W(r) sin(theta) P'(x)
 * with U, V = r^(l-1) P_k(2 r^2 - 1) (l >= 1; l = 0: U = r P_k(2 r^2 - 1), V = 0) and
 * W = r^l P_k(2 r^2 - 1), k < nbasis.  The strain components are written in
 * spherical coordinates straight from the displacement (using
 * d^2P/dtheta^2 = x P' - L P and cot(theta) dP/dtheta = -x P', L = l(l+1)):
 *   e_rr = U' P,  e_tt = (V (x P' - L P) + U P)/r,  e_pp = (U P - V x P')/r,
 *   e_rt = (V' - V/r + U/r) (-sin P')/2,
 *   e_rp = (W' - W/r) sin P'/2,  e_tp = (W/r) (L P - 2 x P')/2,
 * the energy density lambda/2 (tr e)^2 + mu e:e and the kinetic density
 * rho |u|^2/2 are integrated over (r, x) with Gauss-Legendre (dV = 2 pi r^2 dr dx),
 * and K a = omega^2 M a is solved by LAPACK dsygv.  Units mu = rho = R = 1. */
#include "diskimpact/sphere.h"

#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_legendre.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Basis function r^p P_k(2 r^2 - 1) and its r-derivative, for k < nb. */
static void radial_basis(int nb, int p, double r, double *f, double *df)
{
  const double s = 2.0 * r * r - 1.0;
  double P0 = 1.0, P1 = s, dP0 = 0.0, dP1 = 1.0;   /* Legendre P_k(s), dP_k/ds */
  const double rp = p ? pow(r, p) : 1.0, rpm = p ? p * pow(r, p - 1) : 0.0;
  for (int k = 0; k < nb; k++) {
    double Pk, dPk;
    if (k == 0) { Pk = P0; dPk = dP0; }
    else if (k == 1) { Pk = P1; dPk = dP1; }
    else {
      Pk = ((2.0 * k - 1.0) * s * P1 - (k - 1.0) * P0) / k;
      dPk = dP0 + (2.0 * k - 1.0) * P1;   /* P_k' = P_{k-2}' + (2k - 1) P_{k-1} */
      P0 = P1; P1 = Pk; dP0 = dP1; dP1 = dPk;
    }
    f[k] = rp * Pk;
    df[k] = rpm * Pk + rp * 4.0 * r * dPk;
  }
}

/* Strain (6 components: rr, tt, pp, rt, rp, tp) and displacement (3) of one
 * basis field at (r, x): dof kind 0 = U, 1 = V, 2 = W with radial value f, f'. */
static void basis_field(int kind, int l, double f, double df, double r, double x, double P, double dP,
                        double e[6], double u[3])
{
  const double L = (double)l * (l + 1), sn = sqrt(fmax(0.0, 1.0 - x * x));
  memset(e, 0, 6 * sizeof(double));
  memset(u, 0, 3 * sizeof(double));
  if (kind == 0) {          /* U */
    e[0] = df * P;
    e[1] = f * P / r;
    e[2] = f * P / r;
    e[3] = 0.5 * (f / r) * (-sn * dP);
    u[0] = f * P;
  } else if (kind == 1) {   /* V */
    e[1] = f * (x * dP - L * P) / r;
    e[2] = -f * x * dP / r;
    e[3] = 0.5 * (df - f / r) * (-sn * dP);
    u[1] = -f * sn * dP;
  } else {                  /* W */
    e[4] = 0.5 * (df - f / r) * sn * dP;
    e[5] = 0.5 * (f / r) * (L * P - 2.0 * x * dP);
    u[2] = f * sn * dP;
  }
}

/* Assemble K and M (n x n, row-major) for the family at degree l. */
static int assemble(int family, int l, double lam, int nb, double *K, double *M)
{
  const int kinds = family == DI_SPHERE_TORSIONAL ? 1 : (l == 0 ? 1 : 2), n = kinds * nb;
  const int p = family == DI_SPHERE_TORSIONAL ? l : (l == 0 ? 1 : l - 1);
  const int nr = 2 * nb + l + 24, nt = l + 4;
  gsl_integration_glfixed_table *gr = gsl_integration_glfixed_table_alloc((size_t)nr);
  gsl_integration_glfixed_table *gt = gsl_integration_glfixed_table_alloc((size_t)nt);
  double *f = malloc(sizeof(double) * nb), *df = malloc(sizeof(double) * nb);
  double *E = malloc(sizeof(double) * 6 * n), *Uf = malloc(sizeof(double) * 3 * n);
  double *Pl = malloc(sizeof(double) * (l + 1)), *dPl = malloc(sizeof(double) * (l + 1));
  int rc = (!gr || !gt || !f || !df || !E || !Uf || !Pl || !dPl) ? -1 : 0;
  memset(K, 0, sizeof(double) * n * n);
  memset(M, 0, sizeof(double) * n * n);
  for (int a = 0; !rc && a < nr; a++)
    for (int b = 0; b < nt; b++) {
      double r, wr, x, wt;
      gsl_integration_glfixed_point(0.0, 1.0, (size_t)a, &r, &wr, gr);
      gsl_integration_glfixed_point(-1.0, 1.0, (size_t)b, &x, &wt, gt);
      gsl_sf_legendre_Pl_deriv_array(l, x, Pl, dPl);
      radial_basis(nb, p, r, f, df);
      for (int i = 0; i < n; i++) {
        int kind = family == DI_SPHERE_TORSIONAL ? 2 : i / nb;
        basis_field(kind, l, f[i % nb], df[i % nb], r, x, Pl[l], dPl[l], E + 6 * i, Uf + 3 * i);
      }
      const double w = wr * wt * r * r;
      for (int i = 0; i < n; i++)
        for (int j = i; j < n; j++) {
          const double *ei = E + 6 * i, *ej = E + 6 * j, *ui = Uf + 3 * i, *uj = Uf + 3 * j;
          double tri = ei[0] + ei[1] + ei[2], trj = ej[0] + ej[1] + ej[2];
          double ee = ei[0] * ej[0] + ei[1] * ej[1] + ei[2] * ej[2] + 2.0 * (ei[3] * ej[3] + ei[4] * ej[4] + ei[5] * ej[5]);
          K[i * n + j] += w * (lam * tri * trj + 2.0 * ee);
          M[i * n + j] += w * (ui[0] * uj[0] + ui[1] * uj[1] + ui[2] * uj[2]);
        }
    }
  gsl_integration_glfixed_table_free(gr);
  gsl_integration_glfixed_table_free(gt);
  free(f); free(df); free(E); free(Uf); free(Pl); free(dPl);
  return rc ? rc : n;
}

int di_sphere_ritz(int family, int l, double sigma, int nbasis, int nev, double *omega, struct di_error *err)
{
  if (!(sigma > -1.0 && sigma < 0.5)) return -DI_FAIL(err, DI_EINVAL, "sigma must be in (-1, 0.5), got %g", sigma);
  if (l < 0 || l > 40 || (family == DI_SPHERE_TORSIONAL && l < 1) || nbasis < 2 || nbasis > 60 || nev < 1)
    return -DI_FAIL(err, DI_EINVAL, "Ritz: need 0 <= l <= 40 (torsional l >= 1), 2 <= nbasis <= 60, nev >= 1");
  const int nmax = 2 * nbasis;
  double *K = malloc(sizeof(double) * nmax * nmax), *M = malloc(sizeof(double) * nmax * nmax);
  double *w = malloc(sizeof(double) * nmax);
  if (!K || !M || !w) { free(K); free(M); free(w); return -DI_FAIL(err, DI_ENOMEM, "out of memory (Ritz)"); }
  const double lam = 2.0 * sigma / (1.0 - 2.0 * sigma);   /* lambda/mu */
  int n = assemble(family, l, lam, nbasis, K, M), got = 0;
  if (n < 0) got = -DI_FAIL(err, DI_ENOMEM, "out of memory (Ritz assembly)");
  else if (LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, 'N', 'U', n, K, n, M, n, w))
    got = -DI_FAIL(err, DI_ELIB, "LAPACK dsygv failed (Ritz, l = %d)", l);
  else
    for (int i = 0; i < n && got < nev; i++)
      if (w[i] > 1e-8) omega[got++] = sqrt(w[i]);   /* rigid modes (omega = 0) dropped */
  free(K); free(M); free(w);
  return got;
}
