/* diskimpact/compress.h — the disk pressed onto the wall by a uniform field
 * (paper Fig. 4, section 4.1): V += M g y_com, start at rest just touching
 * the wall: the undeformed disk placed where its wall force is touch x M g
 * (touch = 1, the default: the rigid-disk equilibrium, so every later motion
 * comes from the disk's own elasticity and its thermal state; touch < 1
 * starts higher and adds a fall), internal state at rest or thermal; record
 * the COM height.
 *
 * Independent estimates of the oscillation period:
 *  - rigid disk on the exponential wall: the wall energy of a rigid body is
 *    W(y) = W(0) exp(-a0 y) for either model, so at equilibrium (a0 W = M g) the
 *    stiffness is k = a0 M g and omega_rigid = sqrt(a0 g) (exact for a0 -> 0);
 *  - in series with the quasi-static 2D Hertz compliance dh/dF at F = M g
 *    (theory.h, C = 1 + sigma): 1/k = 1/(a0 M g) + dh/dF.
 * All quantities in the model's internal units unless the name says otherwise. 
 * README units through di_body_units (units.h). */
#ifndef DISKIMPACT_COMPRESS_H
#define DISKIMPACT_COMPRESS_H

#include <stdint.h>

#include "diskimpact/integrate.h"
#include "diskimpact/model.h"

struct di_compress_opts {
  const struct di_scheme *scheme; /* integrator */
  double dt;              /* time step (> 0) */
  double g;               /* field, an acceleration toward the wall (> 0) */
  double temperature;     /* internal units; 0 = internal state at rest */
  int keep_drift;         /* model A, T > 0: keep the sample's COM drift */
  uint64_t seed;          /* sample k uses the stream (seed, k) */
  int samples;            /* >= 1 */
  double tmax;            /* run length (> 0) */
  double t_sample;        /* record the COM height every t_sample (rounded to whole steps) */
  double touch;           /* start: wall force of the undeformed disk = touch x M g (default 1) */
  double energy_tol;      /* |E - E0| / |E0| above this is a numerical failure (default 1e-2) */
  int threads;            /* OpenMP threads over samples; 0 = default */
};

/* Oscillation analysis of one trace y(t). */
struct di_osc {
  double y_eq;            /* mean of y over the second half */
  int ncross;             /* upward crossings of y_eq used */
  double period, period_err;   /* mean crossing interval and its standard error */
  double amp_first, amp_last;  /* half peak-to-peak of the first and last full cycles */
  double decay, decay_err;     /* fit ln amp = c - decay t over the cycles (gsl_fit_linear); 0 = undamped */
  double decay_per_period;     /* decay x period: relative amplitude loss per cycle */
};

struct di_compress_result {
  int nt;                 /* recorded points */
  int samples;
  double *t;              /* nt times */
  double *y;              /* samples x nt COM heights, row per sample */
  double *ymean;          /* nt ensemble means */
  double *energy_error;   /* per sample, max relative error */
  double y_start;         /* initial COM height of sample 0 */
  struct di_osc mean;     /* analysis of the ensemble-mean trace */
  double period_rigid;    /* 2 pi / sqrt(a0 g) */
  double elapsed_s;
};

void di_compress_opts_default(struct di_compress_opts *o);
/* Runs the samples; sets b->g = o->g for the duration and restores it. */
int di_compress_run(struct di_body *b, const struct di_compress_opts *o, struct di_compress_result *r,
                    struct di_error *err);
void di_compress_result_free(struct di_compress_result *r);
/* Oscillation analysis of y[0..n-1] at times t (DI_ENUMERIC if fewer than 3 crossings). */
int di_osc_analyse(const double *t, const double *y, int n, struct di_osc *o, struct di_error *err);

#endif
