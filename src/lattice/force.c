/* Model A dynamics: spring + wall forces, energy, and the model vtable.
 *
 * Springs (docs/models.md §2, sign of eq. "modelA" corrected, §3.4): energy
 * (kappa/2)(|r_i - r_j| - d0)^2, so a stretched spring pulls its ends
 * together.  Wall: V0 exp(-a0 y) on every point (or on rim points only),
 * V0 = m c^2 a0 d0 / 2.  Internal units d0 = m = kappa = c = 1. */
#include "diskimpact/lattice.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/clock.h"
#include "diskimpact/integrate.h"
#include "diskimpact/rng.h"

/* a * b + c as GCC contracts it (-ffp-contract=fast, the gnu11 default) when the
 * target has FMA: written out so the result does not depend on what else the
 * loop computes (the wall force total is live in one caller and dead in another). */
#ifdef __FMA__
#define FMA(a, b, c) fma(a, b, c)
#else
#define FMA(a, b, c) ((a) * (b) + (c))
#endif
/* GCC/clang vector extensions: 8 lanes on any target (AVX-512: one register, else pairs or quads). */
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8l __attribute__((vector_size(64)));
/* Points per chunk of the a1-bond pass (scratch 2 x 8 KB). */
#define DI_CHUNK 512

static const struct di_lattice *LAT(const struct di_body *b) { return (const struct di_lattice *)b; }

/* work = a1 scratch, row-pair scratch, then DI_OBS doubles of force-pass by-products */
static size_t obs_offset(const struct di_lattice *L) { return 2 * (size_t)DI_CHUNK + 5 + 4 * ((size_t)L->maxrp + 2) + 8; }
enum { OBS_E, OBS_F, OBS_YCOM, OBS_YMIN, DI_OBS };

/* Disks with at least this many points spread one force evaluation over the
 * OpenMP threads (R >= 55 d0); smaller ones are faster on one. */
#define DI_PAR_POINTS 10000
/* At most this many threads (slabs) inside one force evaluation. */
#define DI_MAX_INNER 8
static size_t par_work(const struct di_lattice *L);
static size_t par_offset(const struct di_lattice *L) { return obs_offset(L) + DI_OBS + 8; }
/* After the threads' scratch: a team step's slots, one cache line (8 doubles) per thread, and
 * one more for thread 0's COM lanes and the <= 7 heights of its last partial block. */
static size_t team_offset(const struct di_lattice *L) { return par_offset(L) + par_work(L); }
#define DI_TEAM_SLOTS (8 * (DI_MAX_INNER + 2))
static size_t lat_work_size(const struct di_body *b)
{
  const struct di_lattice *L = LAT(b);
  return L->npoints >= DI_PAR_POINTS ? team_offset(L) + DI_TEAM_SLOTS + 8 : obs_offset(L) + DI_OBS;
}

/* The two bond loops of spring_forces.  c = kappa (1 - d0/r) needs 1/r:
 * with AVX-512 it comes from the 14-bit estimate vrsqrt14pd and two Newton
 * steps y <- y (3/2 - r^2 y^2 / 2) (relative error 1.5 eps^2 per step, so
 * 2^-14 -> 2^-27 -> below 1 ulp), about 3x cheaper than sqrt + divide; the
 * portable loops below compute sqrt and divide.  The AVX-512 loops are
 * compiled for AVX-512 whatever the build's -march (GCC/clang target
 * attribute) and chosen at run time when the CPU has it, so a generic x86-64
 * build runs them too, with the same bits as a -march=native build; the
 * portable loops get an AVX2 clone (target_clones; sqrt and divide are exact,
 * so both clones give the same bits).  Both kernels are deterministic and
 * independent of the thread count; they differ from each other in the last
 * bits only (tests compare at 1e-7 and looser).
 *
 * bonds_rp_gen with fxa == NULL only stores the bond forces (a slab's pair
 * below its first row, whose a-end belongs to the slab below). */
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(DI_NO_INTRINSICS)
#define DI_HAVE_AVX512_KERNEL 1
#include <immintrin.h>
/* no contraction: every FMA of these loops is written out */
#if defined(__clang__)   /* clang contracts only within one expression: none here */
#define DI_T512 __attribute__((target("avx512f,fma")))
#else
#define DI_T512 __attribute__((target("avx512f,fma"), optimize("fp-contract=off")))
#endif

static inline DI_T512 __m512d bond_coef(__m512d dx, __m512d dy, __m512d k, __mmask8 live)
{
  const __m512d half = _mm512_set1_pd(0.5), three_half = _mm512_set1_pd(1.5), one = _mm512_set1_pd(1.0);
  __m512d r2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
  __mmask8 m = _mm512_mask_cmp_pd_mask(live, k, _mm512_setzero_pd(), _CMP_NEQ_OQ);
  r2 = _mm512_mask_blend_pd(m, one, r2);          /* dead lanes: r2 = 1, no inf/NaN */
  __m512d hr = _mm512_mul_pd(half, r2);
  __m512d y = _mm512_rsqrt14_pd(r2);
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(hr, _mm512_mul_pd(y, y), three_half));
  /* second Newton step fused into 1 - 1/r (the FMA GCC used to contract it into) */
  __m512d one_minus = _mm512_fnmadd_pd(y, _mm512_fnmadd_pd(hr, _mm512_mul_pd(y, y), three_half), one);
  return _mm512_maskz_mul_pd(m, k, one_minus);
}

static inline __mmask8 tail_mask(int left) { return left >= 8 ? (__mmask8)0xFF : (__mmask8)((1u << left) - 1u); }

/* Lanes lo <= u < hi of a block (bounds clamped to 0 .. 8). */
static inline __mmask8 lane_range(int lo, int hi)
{
  lo = lo < 0 ? 0 : lo > 8 ? 8 : lo;
  hi = hi < 0 ? 0 : hi > 8 ? 8 : hi;
  return hi <= lo ? (__mmask8)0 : (__mmask8)(((1u << hi) - 1u) & ~((1u << lo) - 1u));
}

/* The a1 bonds with the update folded in: f[s] = t[s] - t[s-1] for
 * s0 <= s < s1, t[s] = bond force of (s, s+1), from this block's bonds and
 * lane 7 of the previous block's (valignq shifts them by one lane).  t[s0-1]
 * comes from the block just before the range (t[-1] = 0 at s0 = 0; a slab of
 * the threaded pass starts at s0 >= 8): every lane computes its bond from its
 * two points only, so the bits do not depend on where the blocks start. */
static DI_T512 void bonds_a1_fused_512(int s0, int s1, const double *x, const double *y, const double *k1, double *fx, double *fy)
{
  __m512d px = _mm512_setzero_pd(), py = _mm512_setzero_pd();
  if (s0 >= 8) {
    const int s = s0 - 8;
    __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(x + s + 1), _mm512_loadu_pd(x + s));
    __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(y + s + 1), _mm512_loadu_pd(y + s));
    __m512d c = bond_coef(dx, dy, _mm512_loadu_pd(k1 + s), (__mmask8)0xFF);
    px = _mm512_mul_pd(c, dx);
    py = _mm512_mul_pd(c, dy);
  }
  for (int s = s0; s < s1; s += 8) {
    __mmask8 m = tail_mask(s1 - s);
    __m512d x0 = _mm512_maskz_loadu_pd(m, x + s), x1 = _mm512_maskz_loadu_pd(m, x + s + 1);
    __m512d y0 = _mm512_maskz_loadu_pd(m, y + s), y1 = _mm512_maskz_loadu_pd(m, y + s + 1);
    __m512d dx = _mm512_sub_pd(x1, x0), dy = _mm512_sub_pd(y1, y0);
    __m512d c = bond_coef(dx, dy, _mm512_maskz_loadu_pd(m, k1 + s), m);
    __m512d tx = _mm512_mul_pd(c, dx), ty = _mm512_mul_pd(c, dy);
    __m512d sx = _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(tx), _mm512_castpd_si512(px), 7));
    __m512d sy = _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(ty), _mm512_castpd_si512(py), 7));
    _mm512_mask_storeu_pd(fx + s, m, _mm512_sub_pd(tx, sx));
    _mm512_mask_storeu_pd(fy + s, m, _mm512_sub_pd(ty, sy));
    px = tx;
    py = ty;
  }
}

/* a2 bond (a+k, b+k) and a2 - a1 bond (a+k, b+k-1) of every site k < len,
 * both ends updated in the same pass: the a-end fxa[k] += (a2 + a2-a1 bond of
 * site k) (skipped when fxa == NULL), and partner b + j, j = k-1 .. k+6, less
 * lane j-k+1 of [previous block's a2 bond lane 7, this block's a2 bonds 0..6]
 * plus this block's a2 - a1 bonds (skipped when fxb == NULL; only
 * jlo <= j < jhi), so the bond forces never go through scratch.  Every point
 * gets the terms of the portable loops in the same order, except that the
 * a-row's last site may get its a-end sum after the (exactly zero) term of
 * the b-end's j = -1, which moves no bit. */
static DI_T512 void bonds_rp_fused_512(int len, const double *xa, const double *ya, const double *xb, const double *yb,
                                       const double *k2, const double *k3, double *fxa, double *fya, double *fxb, double *fyb,
                                       int jlo, int jhi)
{
  const int clip = jlo > -1 || jhi < len;
  __m512d p2x = _mm512_setzero_pd(), p2y = _mm512_setzero_pd();
  for (int k = 0; k < len; k += 8) {
    __mmask8 m = tail_mask(len - k), mb = tail_mask(len - k + 1);
    __m512d xak = _mm512_maskz_loadu_pd(m, xa + k), yak = _mm512_maskz_loadu_pd(m, ya + k);
    __m512d dx2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, xb + k), xak);
    __m512d dy2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, yb + k), yak);
    __m512d dx3 = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, xb + k - 1), xak);
    __m512d dy3 = _mm512_sub_pd(_mm512_maskz_loadu_pd(m, yb + k - 1), yak);
    __m512d c2 = bond_coef(dx2, dy2, _mm512_maskz_loadu_pd(m, k2 + k), m);
    __m512d c3 = bond_coef(dx3, dy3, _mm512_maskz_loadu_pd(m, k3 + k), m);
    __m512d fx2 = _mm512_mul_pd(c2, dx2), fy2 = _mm512_mul_pd(c2, dy2);
    __m512d fx3 = _mm512_mul_pd(c3, dx3), fy3 = _mm512_mul_pd(c3, dy3);
    if (fxa) {
      _mm512_mask_storeu_pd(fxa + k, m, _mm512_add_pd(_mm512_maskz_loadu_pd(m, fxa + k), _mm512_add_pd(fx2, fx3)));
      _mm512_mask_storeu_pd(fya + k, m, _mm512_add_pd(_mm512_maskz_loadu_pd(m, fya + k), _mm512_add_pd(fy2, fy3)));
    }
    if (fxb) {
      if (clip) mb &= lane_range(jlo - (k - 1), jhi - (k - 1));
      __m512d sx = _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(fx2), _mm512_castpd_si512(p2x), 7));
      __m512d sy = _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(fy2), _mm512_castpd_si512(p2y), 7));
      double *bx = fxb + k - 1, *by = fyb + k - 1;
      _mm512_mask_storeu_pd(bx, mb, _mm512_sub_pd(_mm512_maskz_loadu_pd(mb, bx), _mm512_add_pd(sx, fx3)));
      _mm512_mask_storeu_pd(by, mb, _mm512_sub_pd(_mm512_maskz_loadu_pd(mb, by), _mm512_add_pd(sy, fy3)));
    }
    p2x = fx2;
    p2y = fy2;
  }
  if (fxb && len > 0 && len % 8 == 0 && len - 1 >= jlo && len - 1 < jhi) {
    /* j = len - 1: its a2 bond is lane 7 of the last block, t3[len] = 0 */
    double t[8], u[8];
    _mm512_storeu_pd(t, p2x);
    _mm512_storeu_pd(u, p2y);
    fxb[len - 1] -= t[7] + 0.0;
    fyb[len - 1] -= u[7] + 0.0;
  }
}
#endif

#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
#define DI_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DI_CLONES
#endif

static DI_CLONES void bonds_a1_gen(int n, const double *restrict xs, const double *restrict ys, const double *restrict k1,
                                   double *restrict t1x, double *restrict t1y)
{
  for (int s = 0; s < n; s++) {
    double dx = xs[s + 1] - xs[s], dy = ys[s + 1] - ys[s];
    double r = sqrt(dx * dx + dy * dy);
    double c = k1[s] != 0.0 ? k1[s] * (1.0 - 1.0 / r) : 0.0;   /* kappa (r - d0) / r */
    t1x[s] = c * dx;
    t1y[s] = c * dy;
  }
}

static DI_CLONES void bonds_rp_gen(int len, const double *restrict xa, const double *restrict ya, const double *restrict xb,
                                   const double *restrict yb, const double *restrict k2, const double *restrict k3,
                                   double *restrict t2x, double *restrict t2y, double *restrict t3x, double *restrict t3y,
                                   double *restrict fxa, double *restrict fya)
{
  for (int k = 0; k < len; k++) {
    double dx2 = xb[k] - xa[k], dy2 = yb[k] - ya[k];
    double dx3 = xb[k - 1] - xa[k], dy3 = yb[k - 1] - ya[k];
    double r2 = sqrt(dx2 * dx2 + dy2 * dy2), r3 = sqrt(dx3 * dx3 + dy3 * dy3);
    double c2 = k2[k] != 0.0 ? k2[k] * (1.0 - 1.0 / r2) : 0.0;
    double c3 = k3[k] != 0.0 ? k3[k] * (1.0 - 1.0 / r3) : 0.0;
    t2x[k] = c2 * dx2;
    t2y[k] = c2 * dy2;
    t3x[k] = c3 * dx3;
    t3y[k] = c3 * dy3;
  }
  if (fxa)   /* from the stored values: the same sums as the threaded pass */
    for (int k = 0; k < len; k++) {
      fxa[k] += t2x[k] + t3x[k];
      fya[k] += t2y[k] + t3y[k];
    }
}

typedef void (*a1_fn)(int, const double *, const double *, const double *, double *, double *);
typedef void (*rp_fn)(int, const double *, const double *, const double *, const double *, const double *,
                      const double *, double *, double *, double *, double *, double *, double *);
typedef void (*rpf_fn)(int, const double *, const double *, const double *, const double *, const double *,
                       const double *, double *, double *, double *, double *, int, int);
typedef void (*a1f_fn)(int, int, const double *, const double *, const double *, double *, double *);
/* a1f, rpf: the fused loops (AVX-512); NULL = a1 / rp into scratch, then the update loops */
struct kernel { a1_fn a1; rp_fn rp; rpf_fn rpf; a1f_fn a1f; };

/* DI_KERNEL=generic forces the portable loops (tests of that path on AVX-512 machines). */
static struct kernel kernel_pick(void)
{
  static int generic = -1;
  if (generic < 0) {
    const char *e = getenv("DI_KERNEL");
    generic = e && strcmp(e, "generic") == 0;
  }
#ifdef DI_HAVE_AVX512_KERNEL
  if (!generic && __builtin_cpu_supports("avx512f")) return (struct kernel){ NULL, NULL, bonds_rp_fused_512, bonds_a1_fused_512 };
#endif
  return (struct kernel){ bonds_a1_gen, bonds_rp_gen, NULL, NULL };
}

/* Spring forces on the points s0 <= s < s1 (the whole disk: 0, N) into f
 * (overwritten there); work = 2 DI_CHUNK + 4 maxrp + 13 doubles of scratch.
 * Layout (lattice.h): points row by row, so every a1 bond is (s, s+1) and all
 * of them form one loop (masked by kdir = 0 at row ends); the a2 and a2 - a1
 * bonds of a pair of rows share one loop over the lower row.  Every point
 * receives its terms in one fixed order: its a1 sum, then pair by pair
 * upwards (the b-end of the pair below its row, the a-end of the pair above).
 * A slab (the threaded pass) starts and ends at row starts; the pair straddling
 * a slab boundary is computed by both slabs, each applying only its own end
 * (one row pair of bond forces twice per boundary), so every point gets the
 * same terms in the same order on any thread count, no point is written by two
 * threads, and no barrier is needed.  The b-end's spill lanes outside its row
 * (j = -1, j = len - 1 where the partner site does not exist) carry exactly
 * +0 (no bond: t2[-1] = 0 + a masked bond), so clipping them to the slab moves
 * no bit.  Masked lanes read valid memory (arrays are padded, model.h) and are
 * removed by a select, never by multiplying (their r may be 0). */
static void spring_slab(const struct di_lattice *L, struct kernel K, const double *restrict q, double *restrict f,
                        double *restrict work, int s0, int s1)
{
  const int N = L->npoints;
  const double *restrict x = q, *restrict y = q + N;
  double *restrict fx = f, *restrict fy = f + N;
  if (K.a1f) K.a1f(s0, s1, x, y, L->kdir, fx, fy);
  else {
    /* a1 bonds in chunks of DI_CHUNK points, so the scratch stays in L1 for
     * large disks; t[-1] carries the last bond of the previous chunk. */
    double *restrict t1x = work + 1, *restrict t1y = work + DI_CHUNK + 3;
    t1x[-1] = t1y[-1] = 0.0;
    if (s0 > 0) K.a1(1, x + s0 - 1, y + s0 - 1, L->kdir + s0 - 1, t1x - 1, t1y - 1);
    for (int c0 = s0; c0 < s1; c0 += DI_CHUNK) {
      const int n = s1 - c0 < DI_CHUNK ? s1 - c0 : DI_CHUNK;
      K.a1(n, x + c0, y + c0, L->kdir + c0, t1x, t1y);
      double *restrict fxs = fx + c0, *restrict fys = fy + c0;
      for (int s = 0; s < n; s++) {
        fxs[s] = t1x[s] - t1x[s - 1];
        fys[s] = t1y[s] - t1y[s - 1];
      }
      t1x[-1] = t1x[n - 1];
      t1y[-1] = t1y[n - 1];
    }
  }
  const int m = L->maxrp + 2;
  double *restrict t2x = work + 2 * DI_CHUNK + 5, *restrict t2y = t2x + m, *restrict t3x = t2y + m, *restrict t3y = t3x + m;
  t2x[-1] = t2y[-1] = 0.0;
  for (int ip = 0; ip < L->nrp; ip++) {
    const int a = L->rp[ip].a, b = L->rp[ip].b, len = L->rp[ip].len;
    if (a >= s1) break;   /* pairs ascend */
    const int doa = a >= s0, dob = b >= s0 && b < s1;
    if (!doa && !dob) continue;
    /* b-end sites b + j, j = -1 .. len - 1, inside the slab */
    const int jlo = s0 - b > -1 ? s0 - b : -1, jhi = s1 - b < len ? s1 - b : len;
    const double *restrict xa = x + a, *restrict ya = y + a, *restrict xb = x + b, *restrict yb = y + b;
    const double *restrict k2 = L->kdir + N + a, *restrict k3 = L->kdir + 2 * N + a;
    if (K.rpf) {
      K.rpf(len, xa, ya, xb, yb, k2, k3, doa ? fx + a : NULL, fy + a, dob ? fx + b : NULL, fy + b, jlo, jhi);
      continue;
    }
    K.rp(len, xa, ya, xb, yb, k2, k3, t2x, t2y, t3x, t3y, doa ? fx + a : NULL, fy + a);
    if (!dob) continue;
    t3x[len] = t3y[len] = 0.0;
    /* partner b + j receives the a2 bond of site j and the a2 - a1 bond of site j + 1 */
    double *restrict fxb = fx + b, *restrict fyb = fy + b;
    for (int j = jlo; j < jhi; j++) {
      fxb[j] -= t2x[j] + t3x[j + 1];
      fyb[j] -= t2y[j] + t3y[j + 1];
    }
  }
}

static void spring_forces(const struct di_lattice *L, struct kernel K, const double *restrict q,
                          double *restrict f, double *restrict work)
{
  spring_slab(L, K, q, f, work, 0, L->npoints);
}

/* Threads inside one force evaluation (and the kicks and drifts of the step):
 * DI_INNER_THREADS=1 uses them always, =0 never, unset or =auto (the default
 * since session 5) except for 5 s after a team barrier waited more than 2 ms
 * (di_team_stall_until): a barrier waits for descheduled threads on busy cores,
 * which is measured where it happens.  (A 1-minute load-average test was dropped:
 * the load counts the impact's own threads, so a second impact started within a
 * minute of a 2-thread one ran serially on free cores.)  Callers also require a
 * body above their size threshold, more than one OpenMP thread and no enclosing
 * active parallel region, so the impacts of a sweep or of task-parallel figures
 * (already on every core) stay on one thread each.  Results are bitwise the same
 * either way (bench/README.md, "Session 5: threads inside one impact"). */
int di_inner_threads_ok(void)
{
  static int mode = -2;
  if (mode == -2) {
    const char *e = getenv("DI_INNER_THREADS");
    mode = e && strcmp(e, "1") == 0 ? 1 : e && strcmp(e, "0") == 0 ? 0 : -1;
  }
  if (mode >= 0) return mode;
  return !(di_clock_seconds() < di_team_stall_until());   /* a team barrier waited for a descheduled thread */
}

/* Slab t of nt: the row start nearest below point N t / nt (0 and N at the ends); in a team
 * step below point N di_team_cut(pass, t, nt), the split of that pass that follows the threads'
 * measured speeds (scheme.c): DI_TEAM_FORCE for the springs and the wall (row starts: see
 * spring_slab), DI_TEAM_SHARE for the kicks and drifts (lat_share; element-wise). */
static int slab_cut(const struct di_lattice *L, int t, int nt, int pass)
{
  if (t <= 0) return 0;
  if (t >= nt) return L->npoints;
  const double cut = di_team_cut(pass, t, nt);
  if (cut >= 0.0 && pass == DI_TEAM_SHARE) {   /* element-wise passes: any point, a multiple of 8 (whole lines
                                                * of di_state_alloc's aligned x), no search for a row start, */
    const int p = (int)(L->npoints * cut) & ~7, p1 = slab_cut(L, 1, nt, DI_TEAM_FORCE);
    return p > p1 ? p : p1;   /* but never below thread 1's slab (thread 0's law may still write there) */
  }
  int p = cut >= 0.0 ? (int)(L->npoints * cut) : (int)((long)L->npoints * t / nt);
  if (p >= L->npoints) p = L->npoints - 1;
  const int j = L->aj[p];
  while (p > 0 && L->aj[p - 1] == j) p--;
  return p;
}

/* The force pass's slab bound. */
static int slab_bound(const struct di_lattice *L, int t, int nt) { return slab_cut(L, t, nt, DI_TEAM_FORCE); }

/* The threaded pass: one slab of rows per thread, each the fused single pass of
 * spring_slab over its rows (bitwise equal to spring_forces, see there). */
static size_t par_work(const struct di_lattice *L) { return DI_MAX_INNER * obs_offset(L); }

static void spring_forces_par(const struct di_lattice *L, struct kernel K, const double *restrict q,
                              double *restrict f, double *restrict pw, int nt)
{
#pragma omp parallel num_threads(nt)
  {
    const int nth = omp_get_num_threads(), id = omp_get_thread_num();
    spring_slab(L, K, q, f, pw + (size_t)id * obs_offset(L), slab_bound(L, id, nth), slab_bound(L, id + 1, nth));
  }
}
/* The lanes of lane_sum over the whole blocks of 8 in [k0, n) (k0 a multiple of 8): l[u] += a[k + u];
 * returns the first index after them. */
static int lane_blocks(const double *restrict a, int k0, int n, double *restrict l)
{
  int k = k0;
  for (; k + 8 <= n; k += 8)
    for (int u = 0; u < 8; u++) l[u] += a[k + u];
  return k;
}

/* lane_sum's end: the tail a[k..n) in order, then the 8 lanes. */
static double lane_end(const double *restrict a, int k, int n, const double *restrict l)
{
  double s = 0.0;
  for (; k < n; k++) s += a[k];
  for (int u = 0; u < 8; u++) s += l[u];
  return s;
}

/* Sum in 8 fixed lanes: vectorises without -ffast-math and is deterministic. */
static double lane_sum(const double *restrict a, int n)
{
  double l[8] = { 0 };
  return lane_end(a, lane_blocks(a, 0, n, l), n, l);
}

static double rim_min(const struct di_lattice *L, const double *y)
{
  double ymin = INFINITY;
  for (int r = 0; r < L->nrim; r++)
    if (y[L->rim[r]] < ymin) ymin = y[L->rim[r]];
  return ymin;
}

/* Add wall forces (f may be NULL); returns the wall energy.  The wall is the
 * body's contact law (contact.h) acting on its surface (lat_surface: every point,
 * or the rim points).  With obs, also the by-products the impact loop reads
 * every step (DI_OBS doubles: energy, force, COM height, lowest rim point), the
 * COM sum riding on the law's block scan in the lanes of lane_sum, so every
 * value is bitwise what lat_wall/lat_com give. */
static double wall_add(const struct di_lattice *L, const double *q, double *f, double *force_tot, double *obs)
{
  const int N = L->npoints;
  const double *y = q + N;
  struct di_contact own;
  const struct di_contact *c = di_body_contact(&L->body, &own);
  const int rim = L->par.wall == DI_WALL_RIM;
  const struct di_surface s = { .n = rim ? L->nrim : N, .x = q, .y = y, .idx = rim ? L->rim : NULL };
  struct di_contact_sum a = { .want_ysum = obs && !rim };
  c->law->points(c, &s, NULL, f ? f + N : NULL, &a);
  if (force_tot) *force_tot = a.f;
  if (obs) {
    obs[OBS_E] = a.e;
    obs[OBS_F] = a.f;
    obs[OBS_YCOM] = (rim ? lane_sum(y, N) : a.ysum) / N;
    obs[OBS_YMIN] = rim_min(L, y);
  }
  return a.e;
}

/* The surface the wall acts on (par.wall): every point, or the rim points. */
static void lat_surface(const struct di_body *b, const double *q, double reach, struct di_surface *s, double *work)
{
  (void)reach;
  (void)work;
  const struct di_lattice *L = LAT(b);
  const int rim = L->par.wall == DI_WALL_RIM;
  *s = (struct di_surface){ .n = rim ? L->nrim : L->npoints, .x = q, .y = q + L->npoints, .idx = rim ? L->rim : NULL };
}

/* The force pass's wall term (wall_add, unchanged) compiled for AVX-512 as
 * well and picked at run time with the spring kernel: in the generic x86-64
 * build GCC lowers wall_add's 8-lane block scan to SSE2 with stack spills, 34%
 * (R = 20) to 40% (R = 20-80) of a model-A step by perf, against 8% when it is
 * compiled for AVX-512 (bench/README.md).  fp-contract=off (DI_T512) and no
 * -ffast-math: the same operations in the same order, so the same bits.  GCC
 * only: clang would contract wall_add's FMA(a, b, c) = a * b + c (one
 * expression) under the fma target. */
#if defined(DI_HAVE_AVX512_KERNEL) && !defined(__clang__)
#define DI_WALL512 1
static DI_T512 __attribute__((flatten)) double wall_add_512(const struct di_lattice *L, const double *q, double *f, double *obs)
{
  return wall_add(L, q, f, NULL, obs);
}
#endif

static void wall_pass(const struct di_lattice *L, struct kernel K, const double *q, double *f, double *obs)
{
#ifdef DI_WALL512
  if (K.rpf == bonds_rp_fused_512) {
    wall_add_512(L, q, f, obs);
    return;
  }
#endif
  (void)K;
  wall_add(L, q, f, NULL, obs);
}

/* lat_force called by every thread of a team (step_team, scheme.c): a barrier (every
 * drift done), this thread's slab of spring_slab, a barrier, the wall's terms and
 * ordered sums and the field on thread 0 (as on one thread: the contact law's
 * points(), AVX-512 clone) while the last thread sums the COM height in the lanes
 * the law would have used (lane_sum) and finds the lowest rim point, a barrier.
 * Bitwise the serial force and by-products (tests/test_force_threads.c).  The barriers are
 * di_team_barrier's (spinning; its waits are what the measured split subtracts, scheme.c). */
static void lat_force_team(const struct di_lattice *L, struct kernel K, const double *q, double *f, double *work)
{
  const int nth = omp_get_num_threads(), id = omp_get_thread_num();
  di_team_barrier();
  spring_slab(L, K, q, f, work + par_offset(L) + (size_t)id * obs_offset(L), slab_bound(L, id, nth), slab_bound(L, id + 1, nth));
  di_team_barrier();
  double *obs = work + obs_offset(L);
  if (id == 0) {   /* the wall's terms and sums, without the COM lanes */
    struct di_contact own;
    const struct di_contact *c = di_body_contact(&L->body, &own);
    struct di_surface sf;
    lat_surface(&L->body, q, 0.0, &sf, NULL);
    struct di_contact_sum a = { .want_ysum = 0 };
    c->law->points(c, &sf, NULL, f + L->npoints, &a);
    obs[OBS_E] = a.e;
    obs[OBS_F] = a.f;
    if (L->body.g != 0.0)
      for (int k = 0; k < L->npoints; k++) f[L->npoints + k] -= L->body.g;
  }
  if (id == nth - 1 && di_team_active() == 2) {   /* meanwhile, for the step's last force only (the one whose
                                                   * by-products the loop reads): the COM height in the law's
                                                   * lanes (lane_sum) and the lowest rim point */
    obs[OBS_YCOM] = lane_sum(q + L->npoints, L->npoints) / L->npoints;
    obs[OBS_YMIN] = rim_min(L, q + L->npoints);
  }
  di_team_barrier();
}

/* Lowest rim point among the points [lo, hi) (a min: the same in any order). */
static double rim_min_range(const struct di_lattice *L, const double *y, int lo, int hi)
{
  double ymin = INFINITY;
  for (int r = 0; r < L->nrim; r++)
    if (L->rim[r] >= lo && L->rim[r] < hi && y[L->rim[r]] < ymin) ymin = y[L->rim[r]];
  return ymin;
}

/* Before the team force's second barrier, thread id > 0 of a split wall pass: slot[0] = 1 when a
 * point of its share [lo, hi) may be within the law's reach (a0 y < cut, with a margin: y < 2 cut/a0),
 * else 0 and its field terms (no wall term can precede them). */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static int any_below(const double *restrict y, int n, double lim)
{
  long any = 0;
  for (int k = 0; k < n; k++) any |= !(y[k] > lim);   /* NaN counts as below */
  return any != 0;
}

static void split_scan(const struct di_lattice *L, const struct di_contact *c, const double *y, double *fy, int lo,
                       int hi, double *slot)
{
  const double ycut = c->cut / c->a0;
  slot[0] = any_below(y + lo, hi - lo, ycut + fabs(ycut));
  if (slot[0] == 0.0 && L->body.g != 0.0)
    for (int k = lo; k < hi; k++) fy[k] -= L->body.g;
}

/* The team force with the wall split by points (exponential wall on every point): thread t
 * runs its slab of springs, then thread 0 the law on its own points [0, p1) while every other
 * thread checks that none of its points is within reach (split_scan); the law adds a term for
 * every point within reach, in point order, so on [0, p1) it gives the serial sums whenever
 * the rest has no such point, and otherwise thread 0 continues it on [p1, N) from them after a
 * barrier (rare: the disk's far side on the wall).  Thread 0 arrives at the second barrier before
 * its law (split barrier: the others do not wait for the law), so its law writes f on [0, p1) after
 * the others may have left: their kicks and drifts stay above p1 (lat_share); every other f is
 * written before the barrier, and no q is read after it but by thread 0's law (its own points)
 * and the last thread's heights in the last force, which no kick writes.  For the step's last force the COM lanes run on [0, p1) on thread 0 and
 * continue on the last thread (the heights of thread 0's partial block copied before the
 * barrier, 3+ threads add a barrier), the lowest rim point from per-thread minima: bitwise the
 * serial by-products (tests/test_force_threads.c). */
static void lat_force_team_split(const struct di_lattice *L, struct kernel K, const struct di_contact *c,
                                 const double *q, double *f, double *work)
{
  const int N = L->npoints, nth = omp_get_num_threads(), id = omp_get_thread_num(), last = di_team_active() == 2;
  const int lo = slab_bound(L, id, nth), hi = slab_bound(L, id + 1, nth), p1 = slab_bound(L, 1, nth), p8 = p1 & ~7;
  const double *y = q + N;
  double *fy = f + N, *team = work + team_offset(L), *slot = team + 8 * id, *lanes = team + 8 * DI_MAX_INNER;
  double *obs = work + obs_offset(L);
  di_team_barrier();
  spring_slab(L, K, q, f, work + par_offset(L) + (size_t)id * obs_offset(L), lo, hi);
  struct di_contact_sum a = { .want_ysum = 0 };
  /* thread 0 arrives at the second barrier once its springs are done (it reads no other point
   * after them), unless the last thread needs its COM lanes: the others wait there for its
   * springs (which read their first rows) and for each other's slots, never for its law */
  int token = id == 0 && !last ? di_team_arrive() : 0;
  if (id == 0) {
    const struct di_surface s0 = { .n = p1, .x = q, .y = y };
    c->law->points(c, &s0, NULL, fy, &a);
    if (L->body.g != 0.0)
      for (int k = 0; k < p1; k++) fy[k] -= L->body.g;
    if (last) {
      for (int u = 0; u < 8; u++) lanes[u] = 0.0;
      lane_blocks(y, 0, p8, lanes);
      for (int k = p8; k < p1; k++) lanes[8 + k - p8] = y[k];
    }
  } else {
    split_scan(L, c, y, fy, lo, hi, slot);
  }
  if (last) slot[1] = rim_min_range(L, y, lo, hi);
  if (id != 0 || last) token = di_team_arrive();
  di_team_wait(token);
  int any = 0;
  for (int t = 1; t < nth; t++) any |= team[8 * t] != 0.0;
  if (any) {   /* the same branch on every thread (the slots are read after the barrier) */
    if (id == 0) {
      const struct di_surface s1 = { .n = N - p1, .x = q + p1, .y = y + p1 };
      c->law->points(c, &s1, NULL, fy + p1, &a);
      if (L->body.g != 0.0)   /* the field after the law, on the slabs that left it for now */
        for (int t = 1; t < nth; t++)
          if (team[8 * t] != 0.0)
            for (int k = slab_bound(L, t, nth); k < slab_bound(L, t + 1, nth); k++) fy[k] -= L->body.g;
    }
    di_team_barrier();   /* every f done: the kicks read any share of it */
  }
  if (id == 0) {
    obs[OBS_E] = a.e;
    obs[OBS_F] = a.f;
  }
  if (last && id == nth - 1) {   /* continue thread 0's lanes: its partial block from the copy, then this */
    double l[8], m = INFINITY, yb[8];
    for (int u = 0; u < 8; u++) l[u] = lanes[u];
    for (int k = p8; k < p8 + 8 && k < N; k++) yb[k - p8] = k < p1 ? lanes[8 + k - p8] : y[k];
    int k = p8;
    if (p8 + 8 <= N) {
      for (int u = 0; u < 8; u++) l[u] += yb[u];
      k = lane_blocks(y, p8 + 8, N, l);
    }
    obs[OBS_YCOM] = (k == p8 ? lane_end(yb, 0, N - p8, l) : lane_end(y, k, N, l)) / N;
    for (int t = 0; t < nth; t++) m = team[8 * t + 1] < m ? team[8 * t + 1] : m;
    obs[OBS_YMIN] = m;
  }
  if (last && nth > 2) di_team_barrier();   /* the last thread read the middle threads' heights */
}

/* Team steps for disks of >= DI_PAR_POINTS points with the nonlinear springs. */
static int lat_team(const struct di_body *b)
{
  const struct di_lattice *L = LAT(b);
  return L->npoints >= DI_PAR_POINTS && L->par.springs != DI_SPRINGS_LINEAR;
}

static void lat_force(const struct di_body *b, const double *q, double *f, double *work)
{
  const struct di_lattice *L = LAT(b);
  if (di_team_active()) {   /* inside step_team's region (scheme.c) */
    struct di_contact own;
    const struct di_contact *c = di_body_contact(b, &own);
    if (c->law == &di_contact_law_wall_exp && L->par.wall == DI_WALL_ALL)
      lat_force_team_split(L, kernel_pick(), c, q, f, work);
    else
      lat_force_team(L, kernel_pick(), q, f, work);
    return;
  }
  /* the spring kernel: the dispatch point for other spring laws */
  const struct kernel K = kernel_pick();
  int nt = L->npoints >= DI_PAR_POINTS && !omp_in_parallel() && omp_get_max_threads() > 1 && di_inner_threads_ok()
               ? omp_get_max_threads() : 1;
  if (nt > DI_MAX_INNER) nt = DI_MAX_INNER;
  if (L->par.springs == DI_SPRINGS_LINEAR)   /* linearised springs (force_linear.c) */
    di_lattice_linear_forces(L, q, f);
  else if (nt > 1)
    spring_forces_par(L, K, q, f, work + par_offset(L), nt);
  else
    spring_forces(L, K, q, f, work);
  wall_pass(L, K, q, f, work + obs_offset(L));
  if (b->g != 0.0)   /* field: V += m g sum_k y_k (m = 1) */
    for (int k = 0; k < L->npoints; k++) f[L->npoints + k] -= b->g;
}

/* q += h p (m = 1), element-wise: clones as scheme.c's kick (AVX-512, AVX2,
 * generic; no FMA contraction, so the same bits in every clone). */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
static void drift(size_t n, double h, double *restrict q, const double *restrict p)
{
  size_t i = 0;
  for (const size_t head = di_to_line(q); i < n && i < head; i++) q[i] += h * p[i];   /* then whole lines of q */
  for (; i < n; i++) q[i] += h * p[i];
}

/* The points thread id of nt kicks and drifts, x and y: its force slab's outside team steps (the
 * per-loop regions), in a team step a slab of rows of the element-wise passes' own split
 * (slab_cut: the force's slabs and the kicks are separated by barriers, so each pass is balanced
 * by itself; every kick reads f after the force's last barrier). */
static void lat_share(const struct di_body *b, int id, int nt, struct di_share *sh)
{
  const struct di_lattice *L = LAT(b);
  *sh = (struct di_share){ .lo = (size_t)slab_cut(L, id, nt, DI_TEAM_SHARE), .hi = (size_t)slab_cut(L, id + 1, nt, DI_TEAM_SHARE),
                           .stride = (size_t)L->npoints, .nblk = 2 };
}

/* p += hk f, then q += hd p, element by element: the operations of scheme.c's kick (axpy) and of
 * drift() in the same order on the same values (clones as theirs, no FMA contraction), so the
 * same bits, with one pass over p instead of two. */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
static void kick_drift(size_t n, double hk, const double *restrict f, double hd, double *restrict q, double *restrict p)
{
  size_t i = 0;
  for (const size_t head = di_to_line(q); i < n && i < head; i++) {   /* then whole lines of q */
    const double pi = p[i] + hk * f[i];
    p[i] = pi;
    q[i] += hd * pi;
  }
  for (; i < n; i++) {
    const double pi = p[i] + hk * f[i];
    p[i] = pi;
    q[i] += hd * pi;
  }
}

/* The kick and the drift after it (model hook kick_flow0): this thread's share in a team step,
 * else every coordinate (scheme.c calls it on one thread only). */
static void lat_kick_flow0(const struct di_body *b, double hk, const double *f, double hd, double *q, double *p)
{
  if (!di_team_active()) {
    kick_drift(b->n, hk, f, hd, q, p);
    return;
  }
  struct di_share sh;
  lat_share(b, omp_get_thread_num(), omp_get_num_threads(), &sh);
  for (int k = 0; k < sh.nblk; k++) {
    const size_t o = (size_t)k * sh.stride + sh.lo;
    kick_drift(sh.hi - sh.lo, hk, f + o, hd, q + o, p + o);
  }
}

static void drift_share(const struct di_body *b, double h, double *restrict q, double *restrict p)
{
  struct di_share sh;
  lat_share(b, omp_get_thread_num(), omp_get_num_threads(), &sh);
  drift(sh.hi - sh.lo, h, q + sh.lo, p + sh.lo);
  drift(sh.hi - sh.lo, h, q + sh.stride + sh.lo, p + sh.stride + sh.lo);
}

static void lat_flow0(const struct di_body *b, double h, double *restrict q, double *restrict p)
{
  const size_t n = b->n;
  if (di_team_active()) {   /* inside step_team's region: this thread's share */
    drift_share(b, h, q, p);
  } else if (n >= DI_PAR_COORDS && omp_get_max_threads() > 1 && !omp_in_parallel() && di_inner_threads_ok()) {
#pragma omp parallel
    drift_share(b, h, q, p);
  } else {
    drift(n, h, q, p);
  }
}

static void lat_deriv(const struct di_body *b, const double *q, const double *p,
                      double *dq, double *dp, double *work)
{
  memcpy(dq, p, sizeof(double) * b->n);
  lat_force(b, q, dp, work);
}

double di_lattice_spring_energy(const struct di_lattice *L, const double *q)
{
  if (L->par.springs == DI_SPRINGS_LINEAR) return di_lattice_linear_energy(L, q);
  const int N = L->npoints;
  const double *x = q, *y = q + N;
  const double *kb = L->kbond;
  double E = 0.0;
  for (int s = 0; s < L->nseg; s++) {
    const int a = L->seg[s].a, b = L->seg[s].b, len = L->seg[s].len;
    for (int k = 0; k < len; k++) {
      double dx = x[b + k] - x[a + k], dy = y[b + k] - y[a + k];
      double d = sqrt(dx * dx + dy * dy) - 1.0;
      E += 0.5 * (kb ? kb[k] : 1.0) * d * d;
    }
    if (kb) kb += len;
  }
  return E;
}

static double lat_energy(const struct di_body *b, const double *q, const double *p, double *work)
{
  (void)work;
  const struct di_lattice *L = LAT(b);
  double K = 0.0;
  for (size_t i = 0; i < b->n; i++) K += 0.5 * p[i] * p[i];
  double G = 0.0;
  if (b->g != 0.0) G = b->g * lane_sum(q + L->npoints, L->npoints);   /* field energy m g sum y */
  return K + di_lattice_spring_energy(L, q) + wall_add(L, q, NULL, NULL, NULL) + G;
}

static void lat_wall(const struct di_body *b, const double *q, struct di_wall *w)
{
  const struct di_lattice *L = LAT(b);
  w->energy = wall_add(L, q, NULL, &w->force, NULL);
  w->ymin = rim_min(L, q + L->npoints);
}

/* The wall observables and the COM height at s->q: from the last force pass
 * when it is at s->q (f_valid 1: verlet, sym4; 2: RK4's look-ahead), else
 * (rkn4, bm4: their last kick is zero, so no force is evaluated at the end of
 * a step) one sweep of the force pass's wall term alone (AVX-512 where the
 * spring kernel is, the COM sum on its block scan): the same bits as
 * lat_wall() + lat_com() in one pass over the points instead of two. */
static int lat_observed(const struct di_body *b, const struct di_state *s, struct di_wall *w, double *ycom)
{
  const struct di_lattice *L = LAT(b);
  double own[DI_OBS];
  const double *obs = s->work + obs_offset(L);
  if (!s->f_valid) {
    wall_pass(L, kernel_pick(), s->q, NULL, own);
    obs = own;
  }
  w->energy = obs[OBS_E];
  w->force = obs[OBS_F];
  w->ymin = obs[OBS_YMIN];
  *ycom = obs[OBS_YCOM];
  return 1;
}

static void lat_com(const struct di_body *b, const double *q, const double *p, double *y, double *vy)
{
  const struct di_lattice *L = LAT(b);
  const int N = L->npoints;
  *y = lane_sum(q + N, N) / N;
  *vy = lane_sum(p + N, N) / N;
}

/* p += omega e_z x (r - r_com) (m = 1): a rigid rotation about the COM. */
static void lat_spin(const struct di_lattice *L, double omega, const double *q, double *p)
{
  const int N = L->npoints;
  const double xc = lane_sum(q, N) / N, yc = lane_sum(q + N, N) / N;
  for (int k = 0; k < N; k++) {
    p[k] -= omega * (q[N + k] - yc);
    p[N + k] += omega * (q[k] - xc);
  }
}

/* Node forces of the surface are point forces: f += (fx, fy) at every surface point. */
static void lat_surface_force(const struct di_body *b, const struct di_surface *s, const double *fx, const double *fy,
                              double *f, double *work)
{
  (void)work;
  const int N = LAT(b)->npoints;
  for (int i = 0; i < s->n; i++) {
    const int k = s->idx ? s->idx[i] : i;
    if (fx) f[k] += fx[k];
    f[N + k] += fy[k];
  }
}

/* COM, its velocity, the angular momentum about it and the inertia (m = 1). */
static void lat_motion(const struct di_body *b, const double *q, const double *p, struct di_motion *mo)
{
  const struct di_lattice *L = LAT(b);
  const int N = L->npoints;
  mo->x = lane_sum(q, N) / N;
  mo->y = lane_sum(q + N, N) / N;
  mo->vx = lane_sum(p, N) / N;
  mo->vy = lane_sum(p + N, N) / N;
  double Lz = 0.0, I = 0.0;
  for (int k = 0; k < N; k++) {
    const double dx = q[k] - mo->x, dy = q[N + k] - mo->y;
    Lz += dx * (p[N + k] - mo->vy) - dy * (p[k] - mo->vx);
    I += dx * dx + dy * dy;
  }
  mo->L = Lz;
  mo->inertia = I;
  mo->omega = I > 0.0 ? Lz / I : 0.0;
  mo->has_spin = 1;
}

static int lat_init_state(const struct di_body *b, const struct di_init *ini,
                          struct di_state *s, struct di_rng *rng, struct di_error *err)
{
  const struct di_lattice *L = LAT(b);
  const int N = L->npoints;
  if (ini->temperature > 0.0 && !rng)
    return DI_FAIL(err, DI_EINVAL, "a temperature > 0 needs a random stream");
  double ymin = INFINITY;
  for (int k = 0; k < N; k++) if (L->y0[k] < ymin) ymin = L->y0[k];
  for (int k = 0; k < N; k++) {
    s->q[k] = L->x0[k];
    s->q[N + k] = L->y0[k] - ymin + ini->y_gap;
    s->p[k] = ini->vx;
    s->p[N + k] = -ini->v;
  }
  if (ini->x != 0.0)
    for (int k = 0; k < N; k++) s->q[k] += ini->x;
  if (ini->omega != 0.0) lat_spin(L, ini->omega, s->q, s->p);
  if (ini->temperature > 0.0) {
    /* Maxwellian, variance T/m per component (m = 1). */
    const double sd = sqrt(ini->temperature);
    double mx = 0.0, my = 0.0;
    for (int k = 0; k < N; k++) {
      double ux = sd * di_rng_normal(rng), uy = sd * di_rng_normal(rng);
      s->p[k] += ux;
      s->p[N + k] += uy;
      mx += ux;
      my += uy;
    }
    if (!ini->keep_drift) {
      mx /= N;
      my /= N;
      for (int k = 0; k < N; k++) { s->p[k] -= mx; s->p[N + k] -= my; }
    }
  }
  s->t = 0.0;
  s->f_valid = 0;
  s->force_evals = 0;
  return DI_OK;
}

static int lat_defects(const struct di_body *b, const double *q) { return di_lattice_flipped(LAT(b), q); }

static int lat_size(const struct di_body *b) { return LAT(b)->npoints; }

static void lat_free(struct di_body *b) { di_lattice_free((struct di_lattice *)b); }

#include "params.h"   /* DI_LATTICE_DESCRIPTOR_PARAMS */

const struct di_model di_model_lattice = {
  .name = "lattice",
  .doc = "model A: triangular lattice of mass points with nearest-neighbour springs",
  .size_name = "points",
  .size_key = "n_points",
  .length_unit = "d0",
  .time_unit = "sqrt(m/kappa)",
  .energy_unit = "m c^2",
  .default_scheme = "rk4",
  DI_LATTICE_DESCRIPTOR_PARAMS,
  .size = lat_size,
  .work_size = lat_work_size,
  .free = lat_free,
  .init_state = lat_init_state,
  .flow0 = lat_flow0,
  .force = lat_force,
  .deriv = lat_deriv,
  .energy = lat_energy,
  .wall = lat_wall,
  .com = lat_com,
  .observed = lat_observed,
  .team = lat_team,
  .share = lat_share,
  .kick_flow0 = lat_kick_flow0,
  .defects = lat_defects,
  .motion = lat_motion,
  .surface = lat_surface,
  .surface_force = lat_surface_force,
};
