/*
 * spectral.h: trigonometric series of K uniform periodic samples over
 * period 1 (docs/model.md section 7): the interpolant at any t, prepared
 * once for many, its maximum, and the spectral integral. What a period's
 * time series are read with (period.c, period_held.c, instant.c, the
 * pictures); it knows nothing of bodies.
 */
#ifndef BAC_SPECTRAL_H
#define BAC_SPECTRAL_H

#include "core/bac_err.h"

/* Spectral integral F_k = int_0^{t_k} f dt of K uniform periodic samples
 * over period T (exact for trigonometric polynomials of degree < K/2). */
void bac_spectral_integrate(int K, double T, const double *f, double *F);

/* The trigonometric interpolant of K uniform periodic samples over period 1
 * at any t (O(K^2): for a few values per frame). */
double bac_trig_interp(int K, const double *f, double t);

/* The same interpolant prepared once (its coefficients, O(K^2)) for many
 * t (O(K) each), with the values of bac_trig_interp to the last bit. */
typedef struct {
    int K;
    double *a, *b;
} bac_trig;
bac_status bac_trig_prepare(bac_trig *tr, int K, const double *f, bac_err *err);
double bac_trig_eval(const bac_trig *tr, double t); /* t in T, any: periodic */
void bac_trig_free(bac_trig *tr);                     /* NULL or freed: a no-op */

/* Maximum of |f(t)| of the trigonometric interpolant of K uniform periodic
 * samples over period 1; the location in *tmax (may be NULL). */
double bac_trig_absmax(int K, const double *f, double *tmax);

#endif
