/* diskimpact/clock.h — monotonic wall-clock seconds for timings (elapsed_s,
 * progress, benchmarks). Timings never enter result tables. */
#ifndef DISKIMPACT_CLOCK_H
#define DISKIMPACT_CLOCK_H

double di_clock_seconds(void);

#endif
