/*
 * sliding_tapered.c: a travelling sine wave whose amplitude tapers towards
 * the ends of the colony,
 *
 *     L_n(t) = A_n sin(2 pi t + phi_n),   A_n = A sin(pi n / N),
 *
 * n = 1..N-1, phi_n and A as for the sine law (sliding_sine.c). The middle
 * interfaces slide with the full amplitude A, the end cells less (as a
 * colony whose end cells grip less); every |L_n| <= A, so neighbours keep
 * overlapping whenever they do under the sine law, and N = 2 is the sine
 * law exactly (A_1 = A sin(pi / 2) = A). One harmonic: it declares the
 * half-period antisymmetry.
 *
 * It is the example of issue 10 that a law is one file and one registry
 * line: this file and its line in kinds.c are all it took.
 */
#include <math.h>

#include "model/sliding.h"

static const double PI = 3.14159265358979323846;

static void tapered_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    const int N = self->interfaces + 1;
    for (int n = 0; n < self->interfaces; n++) {
        double An = self->amplitude * sin(PI * (n + 1) / N);
        double ph = 2.0 * PI * t + n * self->dphi;
        if (L)
            L[n] = An * sin(ph);
        if (dL)
            dL[n] = An * 2.0 * PI * cos(ph);
    }
}

extern const bac_sliding_kind bac_sliding_tapered; /* named by the registry, kinds.c */

const bac_sliding_kind bac_sliding_tapered = {
    .name = "tapered",
    .help = "sine wave with amplitude A sin(pi n / N) at interface n (smaller at the ends)",
    .flags = BAC_SLIDING_HALF_ANTISYMMETRIC,
    .eval = tapered_eval,
    .symmetric_instants = bac_sliding_travelling_instants,
};
