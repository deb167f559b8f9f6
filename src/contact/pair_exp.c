/* Body-body exponential repulsion (issue 14's A-A law, minimal form) and the
 * empty law (a body with no wall: free flight, collisions).
 *
 * pair: V = v0 sum_{i in a, j in b, a0 r_ij < cut} exp(-a0 r_ij) between the
 * nodes of two discrete surfaces; the force on node i of a is
 * -a0 v0 exp(-a0 r) (r_j - r_i)/r and its opposite on node j of b, so the total
 * momentum is conserved term by term.  All pairs, O(na nb): issue 14 brings
 * the cell list for 1459-point disks. */
#include "diskimpact/contact.h"

#include <math.h>

static double pair_exp(const struct di_contact *c, const struct di_surface *sa, const struct di_surface *sb,
                       double *fxa, double *fya, double *fxb, double *fyb)
{
  const double a0 = c->a0, v0 = c->v0, rcut = c->cut / a0, rcut2 = rcut * rcut;
  double E = 0.0;
  for (int i = 0; i < sa->n; i++) {
    const int ka = sa->idx ? sa->idx[i] : i;
    const double xa = sa->x[ka], ya = sa->y[ka];
    for (int j = 0; j < sb->n; j++) {
      const int kb = sb->idx ? sb->idx[j] : j;
      const double dx = sb->x[kb] - xa, dy = sb->y[kb] - ya, r2 = dx * dx + dy * dy;
      if (r2 >= rcut2) continue;
      const double r = sqrt(r2), e = v0 * exp(-a0 * r), g = a0 * e / r;
      E += e;
      if (fxa) { fxa[ka] -= g * dx; fya[ka] -= g * dy; }
      if (fxb) { fxb[kb] += g * dx; fyb[kb] += g * dy; }
    }
  }
  return E;
}

const struct di_contact_law di_contact_law_pair_exp = {
  .name = "pair-exp",
  .doc = "body-body repulsion v0 exp(-a0 r) between the nodes of two discrete surfaces, a0 r < cut",
  .pair = pair_exp,
};

/* The empty wall: no energy, no force (a body in free flight). */
static void none_points(const struct di_contact *c, const struct di_surface *s, double *fx, double *fy,
                        struct di_contact_sum *a)
{
  (void)c, (void)s, (void)fx, (void)fy, (void)a;
}

static void none_nodes(const struct di_contact *c, const struct di_surface *s, double *g, struct di_contact_sum *a)
{
  (void)c, (void)a;
  if (g)
    for (int i = 0; i < s->n; i++) g[i] = 0.0;
}

static void none_total(const struct di_contact *c, const struct di_contact_sum *a, struct di_contact_total *t, double *k)
{
  (void)c, (void)a;
  *t = (struct di_contact_total){ 0 };
  if (k) *k = 0.0;
}

static double none_reach(const struct di_contact *c, double rel) { (void)c, (void)rel; return -INFINITY; }

static double none_lift(const struct di_contact *c, double energy, double target) { (void)c, (void)energy, (void)target; return 0.0; }

const struct di_contact_law di_contact_law_none = {
  .name = "none",
  .doc = "no wall: zero energy and force (free bodies, collisions)",
  .points = none_points,
  .nodes = none_nodes,
  .nodes_total = none_total,
  .reach = none_reach,
  .lift = none_lift,
};
