/*
 * frame.h: the mean frame of a period and integrals over a period of a
 * colony that turns (docs/model.md sections 5 and 9).
 *
 * Lab vectors in the (x, z) plane are written as complex numbers x + i z;
 * the body frame turned by theta about e_y maps a body vector b to
 * e^{-i theta} b (R(theta) of period.h).
 *
 * Mean frame: e_z = normalised (1/T) int_0^T e'_z(t) dt, e_x likewise
 * (then e_x = (e_z,z, -e_z,x)). From K uniform samples of theta over one
 * period: with no net rotation (dtheta = 0) the integrand is periodic and
 * the sample mean is spectrally accurate; otherwise theta(t) = dtheta t +
 * a periodic part, and the mean is integrated exactly for the
 * trigonometric interpolant of the periodic part (bac_drift_mean).
 *
 * Drift integrals: for f(t) = e^{-i nu t} g(t), g periodic and known at K
 * uniform samples, int_0^t f is sum_m G_m (e^{i (2 pi m - nu) t} - 1) /
 * (i (2 pi m - nu)) with G_m the discrete Fourier coefficients of g
 * (m = -K/2 .. K/2, the Nyquist term split between +-K/2): exact for
 * trigonometric polynomials of degree < K/2, like bac_spectral_integrate,
 * which it equals for nu = 0. O(K^2), as the rest of the period analysis.
 *
 * T = 1 here. Nothing allocates except transient workspace; nothing prints.
 */
#ifndef BAC_FRAME_H
#define BAC_FRAME_H

#include "core/bac_err.h"

/* e_z (2: x, z components), unit length, of K samples theta[k] = theta(k/K)
 * over a period with net rotation dtheta. */
void bac_mean_frame(int K, const double *theta, double dtheta, double ez[2]);

/* (1/T) int_0^T e^{-i nu t} g(t) dt for g given by K uniform samples
 * (gre + i gim); the result in out[0] + i out[1]. */
bac_status bac_drift_mean(int K, const double *gre, const double *gim, double nu,
                          double out[2], bac_err *err);

/* F_k = int_0^{t_k} e^{-i nu t} g(t) dt at the samples t_k = k/K. */
bac_status bac_drift_integrate(int K, const double *gre, const double *gim, double nu,
                               double *Fre, double *Fim, bac_err *err);

#endif
