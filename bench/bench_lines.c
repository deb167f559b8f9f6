/* The kick-drift loop of a team step (p += hk f, q += hd p, element-wise) without the rest of the
 * model, to show what the placement of the arrays costs (bench/README.md "Session 7: thr3"):
 * q, p, f of 2N doubles each (x then y, as model A's state), thread t of 2 updating its half of
 * the points of x and of y, a spinning barrier after every pass, us per pass (median of 5 runs of
 * 2000 passes).  Variants: one thread on all points; two threads on halves of shared arrays, the
 * arrays' starts 16 bytes past a cache line (calloc: before this session) or on one (di_state_alloc
 * now); and with a gap of 64 doubles between one thread's run of entries and the other's (no
 * prefetch of the neighbour's lines: a layout model A's state does not have, the bound).
 * usage: bench_lines [N]   (default 13056, the points of R = 60 rounded to 8) */
#include <omp.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/clock.h"

/* compiled as the library's (force.c): AVX-512, AVX2 or generic clone picked at run time */
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif
__attribute__((noinline)) static void kick_drift(size_t n, double hk, const double *restrict f,
                                                                          double hd, double *restrict q, double *restrict p)
{
  for (size_t i = 0; i < n; i++) {
    const double pi = p[i] + hk * f[i];
    p[i] = pi;
    q[i] += hd * pi;
  }
}

static struct { _Alignas(64) _Atomic int count; _Atomic int gen; } bar;

static void barrier2(void)
{
  const int g = atomic_load_explicit(&bar.gen, memory_order_acquire);
  if (atomic_fetch_add_explicit(&bar.count, 1, memory_order_acq_rel) == 1) {
    atomic_store_explicit(&bar.count, 0, memory_order_relaxed);
    atomic_store_explicit(&bar.gen, g + 1, memory_order_release);
  } else {
    while (atomic_load_explicit(&bar.gen, memory_order_acquire) == g) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
  }
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* us per pass: nt threads, arrays starting 'shift' doubles past a line, 'gap' doubles between runs */
static double pass_us(int N, int nt, int shift, int gap)
{
  const size_t h = (size_t)N / 2 & ~(size_t)7, len[2] = { h, (size_t)N - h };
  size_t off[3][2][2], o = (size_t)shift;   /* array (q, p, f), coordinate (x, y), thread */
  for (int a = 0; a < 3; a++) {
    for (int c = 0; c < 2; c++)
      for (int t = 0; t < 2; t++) {
        off[a][c][t] = o;
        o += len[t] + (size_t)gap;
      }
    o = ((o + 16 + 7) & ~(size_t)7) + (size_t)shift;   /* DI_PAD, the next array on a line (+ shift) */
  }
  double *m = aligned_alloc(64, (o * sizeof(double) + 63) & ~(size_t)63);
  if (!m) exit(1);
  for (size_t i = 0; i < o; i++) m[i] = 1e-3 * (double)(i % 977);
  double t[5];
  for (int r = 0; r < 5; r++) {
    double us = 0.0;
#pragma omp parallel num_threads(nt)
    {
      const int id = omp_get_thread_num();
      if (nt > 1) barrier2();
      const double t0 = di_clock_seconds();
      for (int k = 0; k < 2000; k++) {
        for (int tt = id; tt < 2; tt += nt)
          for (int c = 0; c < 2; c++) kick_drift(len[tt], 1e-9, m + off[2][c][tt], 1e-9, m + off[0][c][tt], m + off[1][c][tt]);
        if (nt > 1) barrier2();
      }
      if (id == 0) us = 1e6 * (di_clock_seconds() - t0) / 2000;
    }
    t[r] = us;
  }
  free(m);
  qsort(t, 5, sizeof(double), cmp);
  return t[2];
}

int main(int argc, char **argv)
{
  const int N = argc > 1 ? atoi(argv[1]) : 13056;
  if (N < 64) { fprintf(stderr, "usage: bench_lines [N >= 64]\n"); return 2; }
  double la = -1.0;
  getloadavg(&la, 1);
  printf("# load average (1 min) at start: %.2f; N = %d points, us per kick-drift pass (median of 5)\n", la, N);
  printf("variant,arrays 16 B past a line,arrays on a line\n");
  printf("1 thread all points,%.2f,%.2f\n", pass_us(N, 1, 2, 0), pass_us(N, 1, 0, 0));
  printf("2 threads halves,%.2f,%.2f\n", pass_us(N, 2, 2, 0), pass_us(N, 2, 0, 0));
  printf("2 threads halves + 64-double gaps,%.2f,%.2f\n", pass_us(N, 2, 2, 64), pass_us(N, 2, 0, 64));
  return 0;
}
