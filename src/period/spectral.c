/*
 * spectral.c: trigonometric series of K uniform samples over period 1,
 * see spectral.h.
 */
#include "period/spectral.h"

#include <math.h>
#include <stdlib.h>

static const double PI = 3.14159265358979323846;

/* ---- trigonometric series of K uniform samples over period 1 ---------- */

/* Real Fourier coefficients: f = a[0] + sum_{m=1}^{K/2} a[m] cos(2 pi m t)
 * + b[m] sin(2 pi m t), with the Nyquist term (K even) halved so that the
 * series interpolates the samples. The phases e^{2 pi i m k / K} come from a
 * complex recurrence reseeded exactly every 32 steps (error ~32 eps). */
static void trig_coeffs(int K, const double *f, double *a, double *b)
{
    int M = K / 2;
    for (int m = 0; m <= M; m++) {
        double sa = 0.0, sb = 0.0, c = 1.0, s = 0.0;
        double dc = cos(2.0 * PI * m / K), ds = sin(2.0 * PI * m / K);
        for (int k = 0; k < K; k++) {
            if (k % 32 == 0) {
                double ph = 2.0 * PI * (double)(((long)m * k) % K) / K;
                c = cos(ph);
                s = sin(ph);
            }
            sa += f[k] * c;
            sb += f[k] * s;
            double cn = c * dc - s * ds;
            s = s * dc + c * ds;
            c = cn;
        }
        double scale = (m == 0 || (2 * m == K)) ? 1.0 / K : 2.0 / K;
        a[m] = sa * scale;
        b[m] = (2 * m == K) ? 0.0 : sb * scale;
    }
}

static double trig_eval(int K, const double *a, const double *b, double t)
{
    int M = K / 2;
    double v = a[0];
    double dc = cos(2.0 * PI * t), ds = sin(2.0 * PI * t), c = 1.0, s = 0.0;
    for (int m = 1; m <= M; m++) {
        if (m % 32 == 0) {
            c = cos(2.0 * PI * m * t);
            s = sin(2.0 * PI * m * t);
        } else {
            double cn = c * dc - s * ds;
            s = s * dc + c * ds;
            c = cn;
        }
        v += a[m] * c + b[m] * s;
    }
    return v;
}

bac_status bac_trig_prepare(bac_trig *tr, int K, const double *f, bac_err *err)
{
    int M = K / 2;
    tr->K = K;
    tr->a = malloc(2 * (size_t)(M + 1) * sizeof *tr->a);
    if (!tr->a)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for an interpolant of %d", K);
    tr->b = tr->a + M + 1;
    trig_coeffs(K, f, tr->a, tr->b);
    return BAC_OK;
}

double bac_trig_eval(const bac_trig *tr, double t)
{
    return trig_eval(tr->K, tr->a, tr->b, t - floor(t));
}

void bac_trig_free(bac_trig *tr)
{
    if (!tr)
        return;
    free(tr->a);
    tr->a = tr->b = NULL;
}

double bac_trig_interp(int K, const double *f, double t)
{
    int M = K / 2;
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) { /* nearest sample */
        long k = lround((t - floor(t)) * K) % K;
        return f[k];
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    double v = trig_eval(K, a, b, t - floor(t));
    free(a);
    return v;
}

void bac_spectral_integrate(int K, double T, const double *f, double *F)
{
    int M = K / 2;
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) { /* fall back to the trapezoidal rule, second order */
        F[0] = 0.0;
        for (int k = 1; k < K; k++)
            F[k] = F[k - 1] + 0.5 * (f[k - 1] + f[k]) * T / K;
        return;
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    /* int_0^t: a0 t + sum a_m sin(w t)/w + b_m (1 - cos(w t))/w, w = 2 pi m.
     * The Nyquist cosine integrates to sin(pi K t_k) = 0 at the samples.
     * Phases by recurrence in m, reseeded exactly every 32 steps. */
    int top = (K % 2 == 0) ? M - 1 : M;
    for (int k = 0; k < K; k++) {
        double t = (double)k / K, v = a[0] * t;
        double dc = cos(2.0 * PI * t), ds = sin(2.0 * PI * t), c = 1.0, s = 0.0;
        for (int m = 1; m <= top; m++) {
            if (m % 32 == 0) {
                double ph = 2.0 * PI * (double)(((long)m * k) % K) / K;
                c = cos(ph);
                s = sin(ph);
            } else {
                double cn = c * dc - s * ds;
                s = s * dc + c * ds;
                c = cn;
            }
            v += (a[m] * s + b[m] * (1.0 - c)) / (2.0 * PI * m);
        }
        F[k] = v * T;
    }
    free(a);
}

/* Golden-section search for the maximum of |f| on [lo, hi]. */
static double refine_max(int K, const double *a, const double *b, double lo, double hi,
                         double *tbest)
{
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
    double f1 = fabs(trig_eval(K, a, b, x1)), f2 = fabs(trig_eval(K, a, b, x2));
    for (int it = 0; it < 80 && hi - lo > 1e-15; it++) {
        if (f1 > f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - gr * (hi - lo);
            f1 = fabs(trig_eval(K, a, b, x1));
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + gr * (hi - lo);
            f2 = fabs(trig_eval(K, a, b, x2));
        }
    }
    *tbest = 0.5 * (lo + hi);
    return fabs(trig_eval(K, a, b, *tbest));
}

double bac_trig_absmax(int K, const double *f, double *tmax)
{
    int M = K / 2;
    double best = 0.0, tb = 0.0;
    for (int k = 0; k < K; k++)
        if (fabs(f[k]) > best) {
            best = fabs(f[k]);
            tb = (double)k / K;
        }
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) {
        if (tmax)
            *tmax = tb;
        return best;
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    /* The interpolant's maximum lies within a sample interval of a local
     * maximum of the samples (the series is resolved: that is what the
     * samples rule is for). Refine around the four largest local maxima:
     * 16 points per neighbouring interval, then golden section. Cost
     * O(K) per evaluation, a few hundred evaluations. */
    int cand[4] = {-1, -1, -1, -1};
    for (int k = 0; k < K; k++) {
        double v = fabs(f[k]);
        if (v < fabs(f[(k + K - 1) % K]) || v < fabs(f[(k + 1) % K]))
            continue;
        for (int c = 0; c < 4; c++)
            if (cand[c] < 0 || v > fabs(f[cand[c]])) {
                for (int d = 3; d > c; d--)
                    cand[d] = cand[d - 1];
                cand[c] = k;
                break;
            }
    }
    for (int c = 0; c < 4 && cand[c] >= 0; c++) {
        double tc = (double)cand[c] / K, h = 1.0 / K, gbest = -1.0, tg = tc;
        for (int g = -16; g <= 16; g++) {
            double t = tc + g * h / 16.0, v = fabs(trig_eval(K, a, b, t));
            if (v > gbest) {
                gbest = v;
                tg = t;
            }
        }
        double tr, vr = refine_max(K, a, b, tg - h / 16.0, tg + h / 16.0, &tr);
        if (gbest > best) {
            best = gbest;
            tb = tg;
        }
        if (vr > best) {
            best = vr;
            tb = tr;
        }
    }
    free(a);
    if (tmax)
        *tmax = tb - floor(tb);
    return best;
}
