/*
 * bac_clock.c: see bac_clock.h.
 */
#include "core/bac_clock.h"

#include <time.h>

double bac_clock_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
