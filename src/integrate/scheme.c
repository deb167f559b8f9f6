/* Fixed-step integrators: splitting schemes as coefficient tables plus
 * classical RK4 (see diskimpact/integrate.h for the step convention). */
#include "diskimpact/integrate.h"

#include "diskimpact/clock.h"

#include <math.h>
#include <omp.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Forest & Ruth 1990 / Yoshida 1990 triple jump: w1 = 1/(2 - 2^(1/3)), w0 = 1 - 2 w1. */
#define FR_W1 1.3512071919596576340476878
#define FR_W0 (-1.7024143839193152680953757)

/* McLachlan 1995 (SIAM J. Sci. Comput. 16, 151), RKN order 4 with 5 force
 * evaluations ("SB3A"): valid when H0 is quadratic in p only (model A). */
#define ML_A1 0.40518861839525227722
#define ML_A2 (-0.28714404081652408900)
#define ML_A3 (0.5 - (ML_A1 + ML_A2))
#define ML_B1 (-3.0 / 73.0)
#define ML_B2 (17.0 / 59.0)
#define ML_B3 (1.0 - 2.0 * (ML_B1 + ML_B2))

/* Blanes & Moan 2002 (J. Comput. Appl. Math. 142, 313), PRK S6: general
 * separable order 4, 6 force evaluations, 7 flows of H0. */
#define BM_A1 0.0792036964311957
#define BM_A2 0.353172906049774
#define BM_A3 (-0.0420650803577195)
#define BM_A4 (1.0 - 2.0 * (BM_A1 + BM_A2 + BM_A3))
#define BM_B1 0.209515106613362
#define BM_B2 (-0.143851773179818)
#define BM_B3 (0.5 - (BM_B1 + BM_B2))

const struct di_scheme di_schemes[] = {
  { .name = "verlet", .doc = "velocity Verlet (kick-drift-kick), order 2, 1 force/step",
    .order = 2, .symplectic = 1, .stages = 1,
    .a = { 1.0 }, .b = { 0.5, 0.5 },
    .dt_default = 5e-3 },
  { .name = "sym4", .doc = "Forest-Ruth/Yoshida 1990 triple jump, order 4, 3 forces/step",
    .order = 4, .symplectic = 1, .stages = 3,
    .a = { FR_W1, FR_W0, FR_W1 },
    .b = { 0.5 * FR_W1, 0.5 * (FR_W0 + FR_W1), 0.5 * (FR_W0 + FR_W1), 0.5 * FR_W1 },
    .dt_default = 5e-3 },
  { .name = "rkn4", .doc = "McLachlan 1995 SB3A Runge-Kutta-Nystrom, order 4 for H0 = p^2/2m, 5 forces/step",
    .order = 4, .symplectic = 1, .stages = 6,
    .a = { ML_A1, ML_A2, ML_A3, ML_A3, ML_A2, ML_A1 },
    .b = { 0.0, ML_B1, ML_B2, ML_B3, ML_B2, ML_B1, 0.0 },
    .dt_default = 5e-3 },
  { .name = "bm4", .doc = "Blanes-Moan 2002 PRK S6, order 4, 6 forces/step",
    .order = 4, .symplectic = 1, .stages = 7,
    .a = { BM_A1, BM_A2, BM_A3, BM_A4, BM_A3, BM_A2, BM_A1 },
    .b = { 0.0, BM_B1, BM_B2, BM_B3, BM_B3, BM_B2, BM_B1, 0.0 },
    .dt_default = 5e-3 },
  { .name = "rk4", .doc = "classical Runge-Kutta, order 4, 4 forces/step (not symplectic)",
    .order = 4, .symplectic = 0, .stages = 0,
    .dt_default = 1.6e-3 },
  { .name = NULL },
};

const struct di_scheme *di_scheme_find(const char *name)
{
  for (const struct di_scheme *s = di_schemes; s->name; s++)
    if (strcmp(s->name, name) == 0) return s;
  return NULL;
}

static char scheme_names[128];

static void names_build(void)
{
  size_t len = 0;
  for (const struct di_scheme *s = di_schemes; s->name && len < sizeof scheme_names; s++)
    len += (size_t)snprintf(scheme_names + len, sizeof scheme_names - len, "%s%s", len ? "|" : "", s->name);
}

/* Built once from di_schemes[] (thread-safe). */
const char *di_scheme_names(void)
{
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, names_build);
  return scheme_names;
}

int di_scheme_check_nonkinetic_h0(const struct di_scheme *sc, const char *what, struct di_error *err)
{
  /* rkn4 (McLachlan SB3A) is order 4 only when H0 = p^2/2m is a pure drift */
  if (strcmp(sc->name, "rkn4") == 0)
    return DI_FAIL(err, DI_EINVAL, "integrator rkn4 is valid only for model A (lattice): it assumes H0 = p^2/2m, "
                   "and %s's H0 holds the mode springs; use sym4, bm4, verlet or rk4", what);
  return DI_OK;
}

int di_stepper_init(struct di_stepper *st, const struct di_scheme *sc,
                    const struct di_body *b, struct di_error *err)
{
  st->scheme = sc;
  st->w = NULL;
  if (!sc->symplectic) {
    st->w = calloc(6 * (b->n + DI_PAD), sizeof(double));
    if (!st->w) return DI_FAIL(err, DI_ENOMEM, "out of memory for the RK4 workspace (%zu doubles)", 6 * b->n);
  }
  return DI_OK;
}

void di_stepper_free(struct di_stepper *st)
{
  free(st->w);
  st->w = NULL;
}

/* y += h x, element-wise.  The generic x86-64 build compiles it for SSE2;
 * the AVX2 and AVX-512 clones (picked at run time) do the same multiply and add
 * per element, never contracted into an FMA (fp-contract=off), so every clone
 * gives the same bits.  perf, R = 20 model A, sym4: kicks 11% of a step in the
 * SSE2 build against 4% compiled for AVX-512 (bench/README.md). */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
static void axpy(size_t n, double h, double *restrict y, const double *restrict x)
{
  size_t i = 0;
  for (const size_t head = di_to_line(y); i < n && i < head; i++) y[i] += h * x[i];   /* then whole lines of y */
  for (; i < n; i++) y[i] += h * x[i];
}

/* p += h f on thread id's coordinates of nt: the model's share (model.h), else share
 * id/nt .. (id+1)/nt of each half of the coordinates. */
static void kick_share(const struct di_body *b, int id, int nt, double h, double *restrict p, const double *restrict f)
{
  if (b->model->share) {
    struct di_share sh;
    b->model->share(b, id, nt, &sh);
    for (int k = 0; k < sh.nblk; k++) axpy(sh.hi - sh.lo, h, p + k * sh.stride + sh.lo, f + k * sh.stride + sh.lo);
    return;
  }
  const size_t n = b->n, half = n / 2, t = (size_t)id, m = (size_t)nt;
  const size_t a = half * t / m, e = half * (t + 1) / m, c = half + (n - half) * t / m, d = half + (n - half) * (t + 1) / m;
  axpy(e - a, h, p + a, f + a);
  axpy(d - c, h, p + c, f + c);
}

/* p += h f over the threads of a large body, each on the coordinates of its force
 * slab (kick_share), so they stay in its cache.  Element-wise: bitwise the same on
 * any thread count. */
static void kick_par(const struct di_body *b, double h, double *restrict p, const double *restrict f)
{
#pragma omp parallel
  kick_share(b, omp_get_thread_num(), omp_get_num_threads(), h, p, f);
}

/* One splitting step inside one parallel region (the model's team hook): every
 * thread runs the stage loop; force() and flow0() do their shares with the
 * barriers inside (model A: the force begins with a barrier, so every drift is
 * done, and ends with one after the wall pass), and the kick gives thread t the
 * coordinates of its share (kick_share: the model's share hook), the same the drift
 * gives it, so a kick and the drift after it need no barrier.  One fork/join per step instead of one per
 * force, kick and drift (10 for sym4); the same operations on the same values
 * as step_split's serial loop, so the same bits. */
static _Thread_local int team_active;   /* 1 in a team step, 2 during its last force */
int di_team_active(void) { return team_active; }

/* The team's barrier: a counter and a generation (sense reversal) in C11 atomics, the
 * waiters spinning, then yielding the core after DI_TEAM_SPIN rounds (a descheduled
 * partner).  libgomp's barrier wakes its waiters with a futex call every time, which
 * costs 1.5 us on this VM against 0.25 us for the spinning one (bench/README.md,
 * session 5), on every one of a 2D sym4 step's 6 barriers.  Release/acquire: every
 * write before the barrier is visible after it on every thread. */
#define DI_TEAM_SPIN 20000
#define DI_TEAM_MAX 8   /* threads of a team step (team_threads) */
struct team_bar {
  _Alignas(64) _Atomic int count;   /* the barrier's line, written at every barrier */
  _Atomic int gen;
  int n;
  /* read by every share and slab bound, on a line of their own (no miss after each barrier) */
  _Alignas(64) double cut[DI_TEAM_PASSES][DI_TEAM_MAX + 1];   /* thread t's share of a pass starts at cut[pass][t] of the body */
  _Alignas(64) double busy[DI_TEAM_MAX][8];   /* each thread's busy seconds per pass in the step, one cache line each */
};
static _Thread_local struct team_bar *team_bar;
static _Thread_local double team_wait;   /* this thread's seconds waiting in di_team_barrier this step */

/* A wait of more than DI_TEAM_STALL_S at a team barrier means a descheduled thread (another
 * process wants the core): gang-scheduled steps then cost a time slice per barrier (measured:
 * a 24307-point sphere 2.7 s on one thread, 118 s on two beside one busy process of the same
 * priority), so in auto mode two stalls within DI_TEAM_REPEAT_S pause the inner threads for
 * DI_TEAM_PAUSE_S (di_inner_threads_ok). */
#define DI_TEAM_STALL_S 2e-3
#define DI_TEAM_PAUSE_S 5.0
#define DI_TEAM_REPEAT_S 0.5   /* a second stall this soon after the last: the cores are busy */
static _Atomic long long stall_until_us, stall_last_us;
double di_team_stall_until(void) { return 1e-6 * (double)atomic_load_explicit(&stall_until_us, memory_order_relaxed); }
/* One stall alone pauses nothing: on idle cores of this VM a barrier waits > 2 ms about once
 * in 7 s (the hypervisor or the kernel takes the vCPU), and a 5 s pause per such event cost
 * a 1e5-point sphere impact most of its 2-thread gain (auto 13.7-15.6 s against 8.6-10.3 s
 * forced on). Beside a busy process every step stalls, so the second stall comes within ms. */
static void team_stalled(void)
{
  const long long now = (long long)(1e6 * di_clock_seconds());
  const long long last = atomic_exchange_explicit(&stall_last_us, now, memory_order_relaxed);
  if (now - last < (long long)(1e6 * DI_TEAM_REPEAT_S))
    atomic_store_explicit(&stall_until_us, now + (long long)(1e6 * DI_TEAM_PAUSE_S), memory_order_relaxed);
}

int di_team_arrive(void)
{
  struct team_bar *tb = team_bar;
  const int g = atomic_load_explicit(&tb->gen, memory_order_acquire);
  if (atomic_fetch_add_explicit(&tb->count, 1, memory_order_acq_rel) == tb->n - 1) {
    atomic_store_explicit(&tb->count, 0, memory_order_relaxed);
    atomic_store_explicit(&tb->gen, g + 1, memory_order_release);
  }
  return g;
}

void di_team_wait(int g)
{
  struct team_bar *tb = team_bar;
  if (atomic_load_explicit(&tb->gen, memory_order_acquire) != g) return;   /* every thread arrived already */
  double t0 = 0.0;
  const double w0 = di_clock_seconds();
  for (int i = 0; atomic_load_explicit(&tb->gen, memory_order_acquire) == g; i++) {
    if (i < DI_TEAM_SPIN) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
      continue;
    }
    if (i == DI_TEAM_SPIN) t0 = di_clock_seconds();
    else if (t0 > 0.0 && di_clock_seconds() - t0 > DI_TEAM_STALL_S) {
      team_stalled();
      t0 = 0.0;
    }
    sched_yield();
  }
  team_wait += di_clock_seconds() - w0;
}

void di_team_barrier(void) { di_team_wait(di_team_arrive()); }

/* The split of a team step's points over its threads.  Thread 1 of 2 runs the same loops on
 * the same number of points 20-30% slower than thread 0 on this VM when both are busy (its vCPU
 * takes the other processes' interrupts; bench/README.md, session 5), and thread 0 alone runs
 * the wall law, so an even split leaves one thread waiting at every barrier.  So each thread's
 * share follows its measured speed, separately for the force pass (model A: springs, then the
 * wall law on thread 0 while the others check their points are out of reach) and for the
 * element-wise passes (kicks and drifts), whose speeds differ between the threads in different
 * ways (thread 0's law) and which are separated by barriers, so each must be balanced by itself:
 * after a step the master thread takes every thread's busy time in each pass (its waits in
 * di_team_barrier excluded) over the fraction of the body that pass gave it, smooths these
 * seconds per body (an average over ~8 steps; a step more than 4x off the average is skipped: a
 * descheduled thread; 16 such in a row restart the average), and gives the next step's thread t a share of the pass proportional to
 * 1 / its seconds, within 1/2 .. 3/2 of the even share.  At the fixed point the busy times are
 * equal whatever the model's rounding of the cuts to its units (model A: row starts).  Any split
 * gives the same bits (every point gets its terms in the serial order; tests/test_force_threads.c
 * runs fixed uneven splits). */
#define DI_TEAM_SMOOTH 0.125
static _Thread_local struct {
  const struct di_body *b;
  int nt, nstep[DI_TEAM_PASSES], nskip[DI_TEAM_PASSES];
  double rate[DI_TEAM_PASSES][DI_TEAM_MAX];   /* smoothed seconds per whole body, per pass and thread */
  double frac[DI_TEAM_PASSES][DI_TEAM_MAX], busy[DI_TEAM_PASSES][DI_TEAM_MAX];   /* the last step's (di_team_last) */
} bal;
static double fix_w[DI_TEAM_MAX];   /* di_team_split_fix's weights; fix_nt = 0: measured */
static int fix_nt;

void di_team_split_fix(const double *w, int nt)
{
  fix_nt = w && nt > 0 && nt <= DI_TEAM_MAX ? nt : 0;
  for (int t = 0; t < fix_nt; t++) fix_w[t] = w[t];
}

double di_team_cut(int pass, int t, int nt)
{
  const struct team_bar *tb = team_bar;
  if (!tb || tb->n != nt || t < 0 || t > nt || pass < 0 || pass >= DI_TEAM_PASSES) return -1.0;
  return tb->cut[pass][t];
}

int di_team_last(int pass, double *frac, double *busy)
{
  if (pass < 0 || pass >= DI_TEAM_PASSES) return 0;
  for (int t = 0; t < bal.nt; t++) {
    if (frac) frac[t] = bal.frac[pass][t];
    if (busy) busy[t] = bal.busy[pass][t];
  }
  return bal.nt;
}

/* cut[pass][0..nt] for the next team step of b on nt threads: fixed weights, else the measured ones. */
static void team_cuts(const struct di_body *b, int nt, double cut[][DI_TEAM_MAX + 1])
{
  if (bal.b != b || bal.nt != nt) {   /* a new body or team: start even */
    bal.b = b;
    bal.nt = nt;
    for (int p = 0; p < DI_TEAM_PASSES; p++) {
      bal.nstep[p] = bal.nskip[p] = 0;
      for (int t = 0; t < nt; t++) bal.rate[p][t] = 1.0;
    }
  }
  for (int p = 0; p < DI_TEAM_PASSES; p++) {
    double w[DI_TEAM_MAX], sum = 0.0;
    for (int t = 0; t < nt; t++) w[t] = fix_nt == nt ? fix_w[t] : 1.0 / bal.rate[p][t];
    for (int t = 0; t < nt; t++) sum += w[t];
    if (fix_nt != nt)   /* each share within 1/2 .. 3/2 of the even share */
      for (int t = 0; t < nt; t++) {
        const double lo = 0.5 * sum / nt, hi = 1.5 * sum / nt;
        w[t] = w[t] < lo ? lo : w[t] > hi ? hi : w[t];
      }
    sum = 0.0;
    for (int t = 0; t < nt; t++) sum += w[t];
    cut[p][0] = 0.0;
    for (int t = 0; t < nt; t++) cut[p][t + 1] = cut[p][t] + w[t] / sum;
    cut[p][nt] = 1.0;
  }
}

/* After a team step: its shares and busy times (di_team_last), and unless the split is fixed every
 * thread's seconds per body into the smoothed rates of each pass. */
static void team_measured(const struct team_bar *tb)
{
  const int nt = tb->n;
  if (nt != bal.nt) return;
  for (int p = 0; p < DI_TEAM_PASSES; p++) {
    double r[DI_TEAM_MAX];
    int ok = 1;
    for (int t = 0; t < nt; t++) {
      bal.frac[p][t] = tb->cut[p][t + 1] - tb->cut[p][t];
      bal.busy[p][t] = tb->busy[t][p];
      r[t] = bal.frac[p][t] > 0.0 ? bal.busy[p][t] / bal.frac[p][t] : 0.0;
      if (!(r[t] > 0.0) || (bal.nstep[p] > 0 && r[t] > 4.0 * bal.rate[p][t])) ok = 0;
    }
    if (fix_nt == nt) continue;
    if (!ok) {
      if (++bal.nskip[p] >= 16) bal.nstep[p] = 0;   /* not an outlier: the speeds changed; start again */
      continue;
    }
    bal.nskip[p] = 0;
    for (int t = 0; t < nt; t++)
      bal.rate[p][t] = bal.nstep[p] == 0 ? r[t] : bal.rate[p][t] + DI_TEAM_SMOOTH * (r[t] - bal.rate[p][t]);
    bal.nstep[p]++;
  }
}

/* Seconds since *mark on this thread less its barrier waits since then (*wmark); both advanced. */
static double busy_since(double *mark, double *wmark)
{
  const double now = di_clock_seconds(), d = now - *mark - (team_wait - *wmark);
  *mark = now;
  *wmark = team_wait;
  return d;
}

static void step_team(const struct di_scheme *sc, const struct di_body *b, struct di_state *s, double dt, int nt)
{
  int valid = s->f_valid == 1, evals = 0;
  struct team_bar tb = { .n = 0 };
  if (nt > DI_TEAM_MAX) nt = DI_TEAM_MAX;
  team_cuts(b, nt, tb.cut);
  tb.n = nt;   /* set before the fork: no barrier needed for it unless the team is smaller */
  /* judged only right after a team step (the pool's threads still spinning): the first
   * step after a serial stretch wakes sleeping threads or creates them, which takes ms */
  static _Thread_local double last_end = -1.0;
  const double t_fork = di_clock_seconds();
  const int judge = t_fork - last_end < 1e-3;
#pragma omp parallel num_threads(nt) firstprivate(valid)
  {
    const int nth = omp_get_num_threads(), id = omp_get_thread_num();
    if (judge && di_clock_seconds() - t_fork > DI_TEAM_STALL_S) team_stalled();   /* a thread woke late */
    if (nth != nt) {   /* fewer threads than asked (the same branch on every thread of the team) */
#pragma omp single
      {
        tb.n = nth;   /* its implicit barrier: every thread sees n and the cuts before the first di_team_barrier */
        for (int p = 0; p < DI_TEAM_PASSES; p++)
          for (int t = 0; t <= nth; t++) tb.cut[p][t] = (double)t / nth;
      }
    }
    team_bar = &tb;
    team_active = nth > 1;
    team_wait = 0.0;
    double mark = di_clock_seconds(), wmark = 0.0, busy[DI_TEAM_PASSES] = { 0.0, 0.0 };
    for (int k = 0; k <= sc->stages; k++) {
      const double bk = sc->b[k];
      if (bk != 0.0) {
        if (!valid) {
          busy[DI_TEAM_SHARE] += busy_since(&mark, &wmark);
          team_active = nth < 2 ? 0 : k == sc->stages ? 2 : 1;   /* 2: the step's last force (its observables are read) */
          b->model->force(b, s->q, s->f, s->work);
          team_active = nth > 1;
          busy[DI_TEAM_FORCE] += busy_since(&mark, &wmark);
          valid = 1;
          if (id == 0) evals++;
        }
        if (k < sc->stages && sc->a[k] != 0.0 && b->model->kick_flow0) {   /* the kick and the drift after it in one pass */
          b->model->kick_flow0(b, bk * dt, s->f, sc->a[k] * dt, s->q, s->p);
          valid = 0;
          continue;
        }
        kick_share(b, id, nth, bk * dt, s->p, s->f);
      }
      if (k < sc->stages && sc->a[k] != 0.0) {
        b->model->flow0(b, sc->a[k] * dt, s->q, s->p);
        valid = 0;
      }
    }
    busy[DI_TEAM_SHARE] += busy_since(&mark, &wmark);
    if (id == 0) s->f_valid = valid;
    for (int p = 0; p < DI_TEAM_PASSES; p++) tb.busy[id][p] = busy[p];
    team_active = 0;
    team_bar = NULL;
  }
  last_end = di_clock_seconds();
  team_measured(&tb);
  s->force_evals += (size_t)evals;
  s->t += dt;
}

/* Threads of a team step: 1 (serial step) unless inner threads are on (di_inner_threads_ok), the
 * body is large and its model has the team hook; DI_TEAM_STEP=0 keeps the per-loop parallel
 * regions of the serial step instead (the benchmark's comparison, bench/README.md). */
static int team_threads(const struct di_body *b)
{
  static int off = -1;
  if (off < 0) {
    const char *e = getenv("DI_TEAM_STEP");
    off = e && strcmp(e, "0") == 0;
  }
  if (off || !b->model->team || omp_in_parallel() || omp_get_max_threads() < 2 || b->n < DI_PAR_COORDS) return 1;
  if (!di_inner_threads_ok() || !b->model->team(b)) return 1;
  return omp_get_max_threads() < 8 ? omp_get_max_threads() : 8;
}

static void step_split(const struct di_scheme *sc, const struct di_body *b,
                       struct di_state *s, double dt)
{
  const size_t n = b->n;
  const int nt = team_threads(b);
  if (nt > 1) {
    step_team(sc, b, s, dt, nt);
    return;
  }
  for (int k = 0; k <= sc->stages; k++) {
    double bk = sc->b[k];
    if (bk != 0.0) {
      di_state_force(b, s);
      const double h = bk * dt;
      double *restrict p = s->p;
      const double *restrict f = s->f;
      /* large bodies: the kick over the threads too (element-wise, bitwise the same);
       * a plain loop otherwise (an inactive OpenMP region still costs its call) */
      if (n >= DI_PAR_COORDS && omp_get_max_threads() > 1 && !omp_in_parallel() && di_inner_threads_ok()) {
        kick_par(b, h, p, f);
      } else if (k < sc->stages && sc->a[k] != 0.0 && b->model->kick_flow0) {   /* the drift in the same pass */
        b->model->kick_flow0(b, h, f, sc->a[k] * dt, s->q, s->p);
        s->f_valid = 0;
        continue;
      } else {
        axpy(n, h, p, f);
      }
    }
    if (k < sc->stages && sc->a[k] != 0.0) {
      b->model->flow0(b, sc->a[k] * dt, s->q, s->p);
      s->f_valid = 0;
    }
  }
  s->t += dt;
}

/* Classical RK4 on (q, p): y' = X(y), 4 vector-field evaluations.  Its
 * element-wise loops get the clones of axpy (same bits in every clone).
 * First-same-as-last: the step ends by evaluating X at the new state into the
 * stage-0 slots (kq, kp) and leaves s->f_valid = 2 (model.h: the model's last
 * force pass, e.g. the wall observables of observed(), is at s->q, s->f is not
 * the force); the next step's stage 0 takes that X instead of evaluating it
 * again (the same function of the same state: the same bits).  So the impact
 * loop reads the wall and the COM from that pass, no second sweep; still 4
 * evaluations per step (force_evals counts each when a stage uses it: the last
 * step's look-ahead is not counted).  Anyone who changes q or p between steps
 * sets f_valid = 0 (as for any cached force). */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && !defined(DI_NO_INTRINSICS)
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
static void step_rk4(double *w, const struct di_body *b, struct di_state *s, double dt)
{
  const size_t n = b->n, m = n + DI_PAD;  /* arrays padded (model.h) */
  double *kq = w, *kp = w + m;            /* stage derivative */
  double *aq = w + 2 * m, *ap = w + 3 * m; /* accumulated increment */
  double *yq = w + 4 * m, *yp = w + 5 * m; /* stage point */
  const double c[4] = { 0.0, 0.5, 0.5, 1.0 };
  const double wgt[4] = { 1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0 };
  for (int st = 0; st < 4; st++) {
    const double *q = s->q, *p = s->p;
    if (st > 0) {
      const double h = c[st] * dt;
      for (size_t i = 0; i < n; i++) {
        yq[i] = s->q[i] + h * kq[i];
        yp[i] = s->p[i] + h * kp[i];
      }
      q = yq;
      p = yp;
    }
    if (st > 0 || s->f_valid != 2) b->model->deriv(b, q, p, kq, kp, s->work);
    s->force_evals++;
    const double h = wgt[st] * dt;
    if (st == 0)
      for (size_t i = 0; i < n; i++) { aq[i] = h * kq[i]; ap[i] = h * kp[i]; }
    else
      for (size_t i = 0; i < n; i++) { aq[i] += h * kq[i]; ap[i] += h * kp[i]; }
  }
  for (size_t i = 0; i < n; i++) {
    s->q[i] += aq[i];
    s->p[i] += ap[i];
  }
  b->model->deriv(b, s->q, s->p, kq, kp, s->work);   /* the next step's stage 0 */
  s->f_valid = 2;
  s->t += dt;
}

void di_step(const struct di_stepper *st, const struct di_body *b, struct di_state *s, double dt)
{
  if (st->scheme->symplectic)
    step_split(st->scheme, b, s, dt);
  else
    step_rk4(st->w, b, s, dt);
}
