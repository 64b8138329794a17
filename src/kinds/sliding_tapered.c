/*
 * sliding_tapered.c: the travelling wave of sliding_wave.c with an
 * amplitude that tapers towards the ends of the colony,
 *
 *     L_n(t) = A_n g(t + (n - 1) dphi / (2 pi)),   A_n = A sin(pi n / N),
 *
 * n = 1..N-1, g the waveform (the pure sine by default). The middle
 * interfaces slide with the full amplitude A, the end cells less (as a
 * colony whose end cells grip less); |A_n| <= A, so neighbours keep
 * overlapping whenever they do under the wave law, and N = 2 is the wave
 * law exactly (A_1 = A sin(pi / 2) = A). Antisymmetric over half a period
 * when the waveform is (odd harmonics only).
 *
 * It is the example of issue 10 that a law is one file and one registry
 * line: this file and its word in kinds.c are all it took.
 */
#include <math.h>

#include "model/sliding.h"

static void tapered_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    const int N = self->interfaces + 1;
    for (int n = 0; n < self->interfaces; n++) {
        double An = self->amplitude * sin(BAC_SLIDING_PI * (n + 1) / N);
        double g, dg;
        bac_sliding_waveform(self, 2.0 * BAC_SLIDING_PI * t + n * self->dphi, &g, &dg);
        if (L)
            L[n] = An * g;
        if (dL)
            dL[n] = An * 2.0 * BAC_SLIDING_PI * dg;
    }
}

static double tapered_peak(const bac_sliding *self)
{
    const int N = self->interfaces + 1;
    double m = 0.0;
    for (int n = 0; n < self->interfaces; n++)
        m = fmax(m, sin(BAC_SLIDING_PI * (n + 1) / N));
    return self->amplitude * m * bac_sliding_waveform_peak(self);
}

extern const bac_sliding_kind bac_sliding_tapered; /* named by the registry, kinds.c */
const bac_sliding_kind bac_sliding_tapered = {
    .name = "tapered",
    .own = bac_travelling_rows,
    .own_size = sizeof(bac_travelling_own),
    .help = "the travelling wave with amplitude A sin(pi n / N) at interface n (smaller at the "
            "ends)",
    .eval = tapered_eval,
    .antisymmetric = bac_sliding_waveform_odd,
    .peak = tapered_peak,
    .symmetric_instants = bac_sliding_travelling_instants,
};
