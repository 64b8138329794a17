/*
 * sliding_sine.c: the sliding law of the seed study (MODEL.md section 1),
 * a travelling sine wave
 *
 *     L_n(t) = A sin(2 pi t + phi_n),   phi_n = (n - 1) dphi,
 *     dL_n/dt = 2 pi A cos(2 pi t + phi_n)       (t in T, lengths in h),
 *
 * A = alpha L_r, dphi = 2 pi N_lambda / (N - 1): the wave travels towards
 * rod 1 (-e'_z). One harmonic, so L_n(t + T/2) = -L_n(t): it declares the
 * half-period antisymmetry.
 */
#include <math.h>

#include "model/sliding.h"

static const double PI = 3.14159265358979323846;

static void sine_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    const double A = self->amplitude;
    for (int n = 0; n < self->interfaces; n++) {
        double ph = 2.0 * PI * t + n * self->dphi;
        if (L)
            L[n] = A * sin(ph);
        if (dL)
            dL[n] = A * 2.0 * PI * cos(ph);
    }
}

extern const bac_sliding_kind bac_sliding_sine; /* named by the registry, kinds.c */

const bac_sliding_kind bac_sliding_sine = {
    .name = "sine",
    .help = "travelling sine wave L_n = A sin(2 pi t + (n - 1) dphi) (the seed study)",
    .flags = BAC_SLIDING_HALF_ANTISYMMETRIC,
    .eval = sine_eval,
    .symmetric_instants = bac_sliding_travelling_instants,
};
