/*
 * frame.c: the mean frame and the drift integrals, see frame.h.
 */
#include "model/frame.h"

#include <math.h>
#include <stdlib.h>

static const double PI = 3.14159265358979323846;

/* Discrete Fourier coefficients G_m = (1/K) sum_k g_k e^{-2 pi i m k / K}
 * for m = -M .. M, M = K/2 (index m + M); for even K the Nyquist
 * coefficient is split equally between -M and M so that the interpolant
 * is real for real g and interpolates the samples. Phases exact by
 * reducing m k mod K. */
static void dft(int K, const double *gre, const double *gim, double *Gre, double *Gim)
{
    int M = K / 2;
    for (int m = -M; m <= M; m++) {
        double sr = 0.0, si = 0.0;
        for (int k = 0; k < K; k++) {
            long q = (((long)m * k) % K + K) % K;
            double ph = 2.0 * PI * (double)q / K, c = cos(ph), s = sin(ph);
            double im = gim ? gim[k] : 0.0;
            /* (gre + i gim) (c - i s) */
            sr += gre[k] * c + im * s;
            si += im * c - gre[k] * s;
        }
        double scale = 1.0 / K;
        if (K % 2 == 0 && (m == M || m == -M))
            scale *= 0.5;
        Gre[m + M] = sr * scale;
        Gim[m + M] = si * scale;
    }
}

/* (e^{i w t} - 1) / (i w), w = 2 pi m - nu, written to keep its accuracy
 * as w -> 0 (then t). */
static void kernel(double w, double t, double *re, double *im)
{
    if (fabs(w * t) < 1e-300) {
        *re = t;
        *im = 0.0;
        return;
    }
    double s = sin(w * t), h = sin(0.5 * w * t);
    /* (cos wt - 1 + i sin wt) / (i w) = (sin wt - i (cos wt - 1)) / w */
    *re = s / w;
    *im = 2.0 * h * h / w;
}

static bac_status integrate_at(int K, const double *gre, const double *gim, double nu,
                               int nt, const double *ts, double *Fre, double *Fim, bac_err *err)
{
    int M = K / 2;
    double *G = malloc(2 * (size_t)(2 * M + 1) * sizeof *G);
    if (!G)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    double *Gi = G + 2 * M + 1;
    dft(K, gre, gim, G, Gi);
    for (int j = 0; j < nt; j++) {
        double sr = 0.0, si = 0.0;
        for (int m = -M; m <= M; m++) {
            double kr, ki;
            kernel(2.0 * PI * m - nu, ts[j], &kr, &ki);
            sr += G[m + M] * kr - Gi[m + M] * ki;
            si += G[m + M] * ki + Gi[m + M] * kr;
        }
        Fre[j] = sr;
        Fim[j] = si;
    }
    free(G);
    return BAC_OK;
}

bac_status bac_drift_mean(int K, const double *gre, const double *gim, double nu,
                          double out[2], bac_err *err)
{
    const double one = 1.0;
    return integrate_at(K, gre, gim, nu, 1, &one, &out[0], &out[1], err);
}

bac_status bac_drift_integrate(int K, const double *gre, const double *gim, double nu,
                               double *Fre, double *Fim, bac_err *err)
{
    double *ts = malloc((size_t)K * sizeof *ts);
    if (!ts)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    for (int k = 0; k < K; k++)
        ts[k] = (double)k / K;
    bac_status st = integrate_at(K, gre, gim, nu, K, ts, Fre, Fim, err);
    free(ts);
    return st;
}

void bac_mean_frame(int K, const double *theta, double dtheta, double ez[2])
{
    double m[2] = {0.0, 0.0};
    if (dtheta == 0.0) {
        for (int k = 0; k < K; k++) {
            m[0] += sin(theta[k]) / K;
            m[1] += cos(theta[k]) / K;
        }
    } else {
        /* e'_z in the lab is i e^{-i theta}: mean of e^{-i theta_p} under the drift. */
        double *g = malloc(2 * (size_t)K * sizeof *g);
        double r[2] = {0.0, 0.0};
        if (g) {
            for (int k = 0; k < K; k++) {
                double tp = theta[k] - dtheta * k / K;
                g[k] = cos(tp);
                g[K + k] = -sin(tp);
            }
            if (bac_drift_mean(K, g, g + K, dtheta, r, NULL) == BAC_OK) {
                m[0] = -r[1]; /* i (r0 + i r1) = -r1 + i r0 */
                m[1] = r[0];
            }
            free(g);
        }
    }
    double n = hypot(m[0], m[1]);
    ez[0] = m[0] / n;
    ez[1] = m[1] / n;
}
