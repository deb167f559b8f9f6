/* Philox4x32-10 counter-based generator (Salmon, Moraes, Dror, Shaw, SC'11). */
#include "diskimpact/rng.h"

#include <math.h>

#define PHILOX_M0 0xD2511F53u
#define PHILOX_M1 0xCD9E8D57u
#define PHILOX_W0 0x9E3779B9u
#define PHILOX_W1 0xBB67AE85u

static void philox_block(const uint32_t key_in[2], const uint32_t ctr_in[4], uint32_t out[4])
{
  uint32_t k0 = key_in[0], k1 = key_in[1];
  uint32_t c0 = ctr_in[0], c1 = ctr_in[1], c2 = ctr_in[2], c3 = ctr_in[3];
  for (int round = 0; round < 10; round++) {
    uint64_t p0 = (uint64_t)PHILOX_M0 * c0;
    uint64_t p1 = (uint64_t)PHILOX_M1 * c2;
    uint32_t hi0 = (uint32_t)(p0 >> 32), lo0 = (uint32_t)p0;
    uint32_t hi1 = (uint32_t)(p1 >> 32), lo1 = (uint32_t)p1;
    c0 = hi1 ^ c1 ^ k0;
    c1 = lo1;
    c2 = hi0 ^ c3 ^ k1;
    c3 = lo0;
    k0 += PHILOX_W0;
    k1 += PHILOX_W1;
  }
  out[0] = c0; out[1] = c1; out[2] = c2; out[3] = c3;
}

void di_rng_init(struct di_rng *r, uint64_t seed, uint64_t task)
{
  r->key[0] = (uint32_t)seed;
  r->key[1] = (uint32_t)(seed >> 32);
  r->ctr[0] = 0;
  r->ctr[1] = 0;
  r->ctr[2] = (uint32_t)task;
  r->ctr[3] = (uint32_t)(task >> 32);
  r->used = 4;
  r->has_spare = 0;
  r->spare = 0.0;
}

uint32_t di_rng_u32(struct di_rng *r)
{
  if (r->used == 4) {
    philox_block(r->key, r->ctr, r->out);
    if (++r->ctr[0] == 0) ++r->ctr[1];
    r->used = 0;
  }
  return r->out[r->used++];
}

double di_rng_uniform(struct di_rng *r)
{
  uint64_t a = di_rng_u32(r) >> 5;   /* 27 bits */
  uint64_t b = di_rng_u32(r) >> 6;   /* 26 bits */
  /* (a*2^26 + b + 0.5) / 2^53: never exactly 0 or 1 */
  return ((double)(a * 67108864u + b) + 0.5) * (1.0 / 9007199254740992.0);
}

double di_rng_normal(struct di_rng *r)
{
  if (r->has_spare) {
    r->has_spare = 0;
    return r->spare;
  }
  double u1 = di_rng_uniform(r), u2 = di_rng_uniform(r);
  double rad = sqrt(-2.0 * log(u1));
  double ang = 6.283185307179586476925 * u2;
  r->spare = rad * sin(ang);
  r->has_spare = 1;
  return rad * cos(ang);
}
