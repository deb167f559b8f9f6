/* Contact time in bounded memory (diskimpact/contact_time.h). */
#include "diskimpact/contact_time.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/error.h"

#define DEFAULT_CAP 65536

int di_ctime_init(struct di_ctime *c, double frac, size_t cap)
{
  memset(c, 0, sizeof *c);
  c->frac = frac;
  c->cap = cap == 0 ? DEFAULT_CAP : cap < 8 ? 8 : cap;
  c->alloc = c->cap < 1024 ? c->cap : 1024;
  c->up = malloc(sizeof *c->up * c->alloc);
  c->dn = malloc(sizeof *c->dn * c->alloc);
  if (!c->up || !c->dn) {
    di_ctime_free(c);
    return DI_ENOMEM;
  }
  return DI_OK;
}

/* Room for one more entry in both lists: grow up to cap; 0 when full (then thin). */
static int grow(struct di_ctime *c)
{
  if (c->alloc >= c->cap) return 0;
  size_t na = 2 * c->alloc < c->cap ? 2 * c->alloc : c->cap;
  struct di_ctime_rec *u = realloc(c->up, sizeof *u * na);
  if (!u) return 0;
  c->up = u;
  struct di_ctime_rec *d = realloc(c->dn, sizeof *d * na);
  if (!d) return 0;
  c->dn = d;
  c->alloc = na;
  return 1;
}

void di_ctime_free(struct di_ctime *c)
{
  free(c->up);
  free(c->dn);
  c->up = c->dn = NULL;
}

/* Keep the first and the last entry and every other one between. */
static void thin_up(struct di_ctime *c)
{
  struct di_ctime_rec *u = c->up + c->up_lo;
  size_t n = c->up_hi - c->up_lo, k = 1;
  for (size_t j = 2; j + 1 < n; j += 2) u[k++] = u[j];
  c->thinned += n - 1 - k;
  u[k++] = u[n - 1];
  memmove(c->up, u, k * sizeof *u);
  c->up_lo = 0;
  c->up_hi = k;
}

/* The same for the stack; a kept entry remembers the largest force thinned just below it. */
static void thin_dn(struct di_ctime *c)
{
  struct di_ctime_rec *d = c->dn;
  size_t n = c->dn_n, k = 1;
  for (size_t j = 1; j + 1 < n; j++) {
    if (j % 2 == 0) { d[k++] = d[j]; continue; }
    /* d[j] is dropped: the next kept entry is d[j + 1] (j + 1 even or the top) */
    double g = d[j].f > d[j].m ? d[j].f : d[j].m;
    if (g > d[j + 1].m) d[j + 1].m = g;
    c->thinned++;
  }
  d[k++] = d[n - 1];
  c->dn_n = k;
}

int di_ctime_push(struct di_ctime *c, double t, double f)
{
  const size_t i = c->n;
  if (i > 0 && f > c->peak) c->peak = f;   /* the first sample does not count for the peak (impact.c) */
  const double lim = c->frac * c->peak;
  /* up: drop records that can no longer be the first up-crossing */
  while (c->up_lo < c->up_hi && c->up[c->up_lo].f < lim) {
    c->up_anchor = c->up[c->up_lo++];
    c->up_anchored = 1;
  }
  if (i == 0 || f > c->fmax) {
    if (c->up_hi == c->alloc) {
      if (c->up_lo > 0) {   /* compact first: the pruned bottom is free room */
        memmove(c->up, c->up + c->up_lo, (c->up_hi - c->up_lo) * sizeof *c->up);
        c->up_hi -= c->up_lo;
        c->up_lo = 0;
      } else if (!grow(c)) {
        thin_up(c);
      }
    }
    c->up[c->up_hi++] = (struct di_ctime_rec){ .t = t, .f = f, .tn = c->t_prev, .fn = c->f_prev,
                                                 .m = c->fmax, .i = i, .has_nb = i > 0 };
  }
  /* down: the previous sample's entry learns its successor; pop what f outlasts */
  if (c->dn_n > 0 && c->dn[c->dn_n - 1].i + 1 == i) {
    c->dn[c->dn_n - 1].tn = t;
    c->dn[c->dn_n - 1].fn = f;
    c->dn[c->dn_n - 1].has_nb = 1;
  }
  /* popped entries hand on the largest force thinned below them when it outlasts f */
  double carry = -INFINITY;
  while (c->dn_n > 0 && c->dn[c->dn_n - 1].f <= f) {
    if (c->dn[c->dn_n - 1].m > carry) carry = c->dn[c->dn_n - 1].m;
    c->dn_n--;
  }
  if (!(carry > f)) carry = -INFINITY;
  if (!(f < lim) || carry > f) {
    if (c->dn_n == c->alloc && !grow(c)) thin_dn(c);
    c->dn[c->dn_n++] = (struct di_ctime_rec){ .t = t, .f = f, .m = carry, .i = i };
  }
  if (i == 0 || f > c->fmax) c->fmax = f;
  if (c->up_hi - c->up_lo > c->up_max) c->up_max = c->up_hi - c->up_lo;
  if (c->dn_n > c->dn_max) c->dn_max = c->dn_n;
  c->t_prev = t;
  c->f_prev = f;
  c->n++;
  return DI_OK;
}

double di_ctime_span(const struct di_ctime *c)
{
  const double thr = c->frac * c->peak;
  /* i0: the first kept record with f >= thr */
  size_t r = c->up_lo;
  while (r < c->up_hi && !(c->up[r].f >= thr)) r++;
  if (r == c->up_hi) return 0.0;
  const struct di_ctime_rec *u = &c->up[r];
  double ta = u->t;
  if (u->has_nb) {
    if (thr > u->m) {   /* every earlier sample is below thr: u is i0, as in the full history */
      double f0 = u->fn, f1 = u->f;
      ta = u->tn + (thr - f0) / (f1 - f0) * (u->t - u->tn);
    } else {            /* i0 was thinned away: interpolate between the kept neighbours */
      const struct di_ctime_rec *q = r > c->up_lo ? &c->up[r - 1] : c->up_anchored ? &c->up_anchor : NULL;
      if (q && q->f < thr) ta = q->t + (thr - q->f) / (u->f - q->f) * (u->t - q->t);
    }
  }
  /* i1: the topmost stack entry with f >= thr */
  size_t k = c->dn_n;
  while (k > 0 && !(c->dn[k - 1].f >= thr)) k--;
  if (k == 0) return 0.0;
  const struct di_ctime_rec *d = &c->dn[k - 1], *a = k < c->dn_n ? &c->dn[k] : NULL;
  double tb = d->t;
  if (a && !(thr > a->m)) {   /* a thinned entry above d reached thr: interpolate between d and a */
    tb = d->t + (d->f - thr) / (d->f - a->f) * (a->t - d->t);
  } else if (d->has_nb) {
    double f0 = d->f, f1 = d->fn;
    tb = d->t + (f0 - thr) / (f0 - f1) * (d->tn - d->t);
  }
  return tb - ta;
}
