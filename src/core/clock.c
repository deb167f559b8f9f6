/* Monotonic seconds (diskimpact/clock.h). */
#include "diskimpact/clock.h"

#include <time.h>

double di_clock_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
