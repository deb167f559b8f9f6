/* diskimpact/contact_time.h — the contact time of one impact from its wall-force
 * history, in bounded memory.
 *
 * Definition (impact.h): with thr = frac * peak (peak = the largest force of
 * every sample but the first), the span from the first up-crossing of thr to
 * the last down-crossing, each interpolated linearly between the two samples
 * around it: i0 = first sample with f >= thr, i1 = last one.
 *
 * Only two kinds of sample can be i0 or i1, so only they are kept:
 *  - i0 is a strict record (f above every earlier sample); records with
 *    f < frac * (peak so far) can never be it and are dropped;
 *  - i1 is a strict suffix record (f above every later sample): a stack,
 *    popped by every sample at least as large; samples with
 *    f < frac * (peak so far) are never pushed.
 * Both lists hold only the samples of the rise (resp. the decay) between 1%
 * of the peak and the peak.  While they fit in `cap` entries the result is
 * bitwise the full-history one.  Beyond, every other entry is dropped
 * ("thinned", counted in `thinned`) and a crossing that falls into a thinned
 * gap is interpolated linearly in the force between the two kept neighbours
 * (the crossing time as a function of the level is smooth there; error
 * ~ (gap)^2 f''/f').  Measured on R = 20, 0.01c, RK4 (129168 steps): exact with
 * the default cap, 1.2e-6 R/c off with cap 16384 (one or two halvings), 1.9e-3
 * R/c with cap 4096 (several). */
#ifndef DISKIMPACT_CONTACT_TIME_H
#define DISKIMPACT_CONTACT_TIME_H

#include <stddef.h>

struct di_ctime_rec {
  double t, f;        /* the sample */
  double tn, fn;      /* up: the sample before it; down: the one after it (valid iff has_nb) */
  double m;           /* up: max f of every earlier sample; down: max f of thinned entries just above */
  size_t i;           /* sample index */
  int has_nb;
};

struct di_ctime {
  double frac, peak;
  size_t n;                         /* samples pushed */
  double t_prev, f_prev, fmax;      /* previous sample, max over all samples */
  struct di_ctime_rec *up, *dn;   /* up: deque [up_lo, up_hi); dn: stack [0, dn_n) */
  size_t up_lo, up_hi, dn_n, cap, alloc;
  struct di_ctime_rec up_anchor;  /* last record dropped from the bottom of up (valid iff up_anchored) */
  int up_anchored;
  size_t thinned;                   /* entries dropped by thinning (0: result exact) */
  size_t up_max, dn_max;            /* the longest the two lists have been */
};

/* cap = entries per list (>= 8); 0 = default (65536, at most 2 x 3 MB; the lists
 * start at 1024 entries and grow; measured: a ringing contact keeps 1-2% of its steps,
 * e.g. 323/420 entries for 26879 sym4 steps at R = 20, 0.1c; a smooth slow one
 * up to ~37%: 47783/44879 for 129168 RK4 steps at 0.01c). 0 or DI_ENOMEM. */
int di_ctime_init(struct di_ctime *c, double frac, size_t cap);
void di_ctime_free(struct di_ctime *c);
/* Append the sample (t, f); t increasing. 0 or DI_ENOMEM (never after init). */
int di_ctime_push(struct di_ctime *c, double t, double f);
/* The contact time with thr = frac * peak; 0 if no sample reaches thr. */
double di_ctime_span(const struct di_ctime *c);

#endif
