/*
 * sliding_wave.c: the travelling wave of the seed study (docs/model.md sections
 * 1 and 9), of any waveform:
 *
 *     L_n(t) = A g(t + (n - 1) dphi / (2 pi)),
 *     g(s) = sum_j c_j sin(2 pi k_j s + p_j)        (the scene's --waveform),
 *     dL_n/dt = A g'(...)                            (t in T, lengths in h),
 *
 * A = alpha L_r, dphi = 2 pi N_lambda / (N - 1): the wave travels towards
 * rod 1 (-e'_z). The default waveform "1:1:0" is the pure sine
 * L_n = A sin(2 pi t + (n - 1) dphi), computed exactly as the seed study's
 * law was. It has the half-period antisymmetry L_n(t + T/2) = -L_n(t)
 * exactly when every harmonic is odd (sliding.c checks it).
 */
#include "model/sliding.h"

static void wave_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    const double A = self->amplitude;
    for (int n = 0; n < self->interfaces; n++) {
        double g, dg;
        bac_sliding_waveform(self, 2.0 * BAC_SLIDING_PI * t + n * self->dphi, &g, &dg);
        if (L)
            L[n] = A * g;
        if (dL)
            dL[n] = A * 2.0 * BAC_SLIDING_PI * dg;
    }
}

static double wave_peak(const bac_sliding *self)
{
    return self->amplitude * bac_sliding_waveform_peak(self);
}

extern const bac_sliding_kind bac_sliding_wave; /* named by the registry, kinds.c */
const bac_sliding_kind bac_sliding_wave = {
    .name = "wave",
    .own = bac_travelling_rows,
    .own_size = sizeof(bac_travelling_own),
    .help = "travelling wave L_n = A g(t + (n - 1) dphi / (2 pi)), g the waveform (default the "
            "pure sine of the seed study)",
    .eval = wave_eval,
    .antisymmetric = bac_sliding_waveform_odd,
    .peak = wave_peak,
    .symmetric_instants = bac_sliding_travelling_instants,
};
