/*
 * period_held.h: the period of a held body, the colony anchored above the
 * wall (docs/model.md section 10; period_held.c): what it pumps and what
 * its anchor holds, from the samples of period_samples.h.
 */
#ifndef BAC_PERIOD_HELD_H
#define BAC_PERIOD_HELD_H

#include "period/period_samples.h"

/* Q(t) of one held sample in output units, L_c^3/T, with L = L_c in h:
 * (1/pi) sum_b z_b lambda_b,x / L^3 (period_held.c; bac_live's Q(t) at
 * each sample is this one). */
double bac_sample_flux(const bac_sample *s, double L);

/* Finish a held body's period (period_held.c; bac_period_finish_samples
 * calls it for a body whose constraint has no rigid motion); on failure
 * the caller frees out. */
bac_status bac_period_finish_held(const bac_body *body, int K, const bac_sample *raw,
                                  const double *loads, bac_period *out, bac_err *err);

#endif
