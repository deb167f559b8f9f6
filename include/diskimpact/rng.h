/* diskimpact/rng.h — counter-based random streams (Philox4x32-10,
 * Salmon et al., SC'11 "Parallel random numbers: as easy as 1, 2, 3").
 *
 * A stream is keyed by (base seed, task index): every sample of a sweep gets
 * its own independent stream whatever thread or rank runs it, so results do
 * not depend on the thread or process count. Never seeded from the clock. */
#ifndef DISKIMPACT_RNG_H
#define DISKIMPACT_RNG_H

#include <stdint.h>

struct di_rng {
  uint32_t key[2];      /* from the base seed */
  uint32_t ctr[4];      /* ctr[2..3] = task index, ctr[0..1] = block counter */
  uint32_t out[4];      /* current block of 4 outputs */
  int used;             /* outputs of out[] consumed (4 = block exhausted) */
  int has_spare;        /* Box-Muller spare normal available */
  double spare;
};

/* Stream for (seed, task). */
void di_rng_init(struct di_rng *r, uint64_t seed, uint64_t task);
uint32_t di_rng_u32(struct di_rng *r);
/* Uniform on the open interval (0, 1), 53 random bits. */
double di_rng_uniform(struct di_rng *r);
/* Standard normal N(0, 1) (Box-Muller, deterministic given the stream). */
double di_rng_normal(struct di_rng *r);

#endif
