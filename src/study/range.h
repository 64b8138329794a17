/*
 * range.h: parameter ranges for sweeps: "start:stop:step" (stop included)
 * and lists, combined with commas, e.g. "10,16,20:60:10" is 10 16 20 30 40
 * 50 60. Nothing prints; errors name the flag and the offending text.
 */
#ifndef BAC_RANGE_H
#define BAC_RANGE_H

#include "core/bac_err.h"

#define BAC_RANGE_MAX 100000

/* Parse text into *values (malloc'd, caller frees) and *n. name names the
 * flag in messages: "--nlambda: step must be > 0 in '0:2:0'",
 * "--nlambda: stop 0 is below start 2 in '2:0:0.1'", "--nrods: not a
 * number: 'a'", "--aspect: empty list". A stop within 1e-9 steps of the
 * grid is included (0:2:0.025 ends at 2 exactly). */
bac_status bac_range_parse(const char *text, const char *name, double **values, int *n,
                           bac_err *err);

#endif
