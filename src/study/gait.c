/*
 * gait.c: families of sliding laws and their objective, see gait.h.
 */
#include "study/gait.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/kinds.h"

static const double PI = 3.14159265358979323846;

int bac_gait_nparams(const bac_gait *g, int nrods)
{
    switch (g->family) {
    case BAC_GAIT_STEP: return 1;
    case BAC_GAIT_PHASES: return nrods - 2 > 0 ? nrods - 2 : 0;
    case BAC_GAIT_HARMONICS: return 2 * (g->harmonics > 1 ? g->harmonics : 1) - 1;
    case BAC_GAIT_INTERFACES:
        return nrods > 1 ? 2 * (g->harmonics > 1 ? g->harmonics : 1) * (nrods - 1) - 1 : 0;
    }
    return 0;
}

static int kmax(const bac_gait *g)
{
    return (g->family == BAC_GAIT_HARMONICS || g->family == BAC_GAIT_INTERFACES) &&
                   g->harmonics > 1
               ? g->harmonics
               : 1;
}

/* The interfaces family's layout (gait.h): where interface n's numbers are. */
static double ifc_peak(const double *x, int n) { return x[n]; }
static double ifc_phase(const double *x, int I, int n) { return n ? x[I + n - 1] : 0.0; }
static const double *ifc_harm(const bac_gait *g, const double *x, int I, int n)
{
    return x + 2 * I - 1 + (size_t)n * 2 * (kmax(g) - 1); /* c_n2, p_n2, ... */
}

void bac_gait_bounds(const bac_gait *g, int nrods, double dphi, double *lo, double *hi,
                     double *x0)
{
    const int n = bac_gait_nparams(g, nrods), I = nrods - 1;
    for (int i = 0; i < n; i++) {
        lo[i] = -2 * PI;
        hi[i] = 2 * PI;
        x0[i] = g->family == BAC_GAIT_PHASES ? remainder((i + 1) * dphi, 2 * PI) : dphi;
    }
    if (g->family == BAC_GAIT_HARMONICS)
        for (int k = 2; k <= g->harmonics; k++) {
            lo[2 * k - 3] = -1.0; /* relative amplitude */
            hi[2 * k - 3] = 1.0;
            x0[2 * k - 3] = 0.0;
            lo[2 * k - 2] = -PI; /* phase */
            hi[2 * k - 2] = PI;
            x0[2 * k - 2] = 0.0;
        }
    if (g->family == BAC_GAIT_INTERFACES) {
        for (int m = 0; m < I; m++) {
            lo[m] = 0.05; /* the peak, a fraction of alpha L_r */
            hi[m] = 1.0;
            x0[m] = 1.0;
            if (m)
                x0[I + m - 1] = remainder(m * dphi, 2 * PI);
        }
        for (int i = 2 * I - 1; i < n; i += 2) {
            lo[i] = -1.0;
            hi[i] = 1.0;
            x0[i] = 0.0;
            lo[i + 1] = -PI;
            hi[i + 1] = PI;
            x0[i + 1] = 0.0;
        }
    }
    for (int i = 0; i < n; i++) /* a start inside the box */
        x0[i] = fmin(hi[i], fmax(lo[i], x0[i]));
}

/* A waveform at phase s (in periods), unscaled: sin(2 pi s + phase) +
 * sum_{k=2..K} c_k sin(2 pi k s + p_k), cp = c_2, p_2, ... */
static double wave(double s, double phase, const double *cp, int K)
{
    double v = sin(2 * PI * s + phase);
    for (int k = 2; k <= K; k++)
        v += cp[2 * k - 4] * sin(2 * PI * k * s + cp[2 * k - 3]);
    return v;
}

/* Its peak max_s |w(s)|: a sine's is 1; else every local maximum of |w| on
 * 4096 phases refined by golden section in the cells either side, the
 * largest (to round-off). The grid alone falls short by up to
 * (pi K / 4096)^2 / 2, and two near-equal maxima can swap on it, so
 * refining only the grid's best can miss the peak (measured: 6.4e-7 over
 * alpha L_r at K = 4); there are at most 4 K local maxima. */
static double golden_max(double a, double b, double phase, const double *cp, int K)
{
    const double gr = 0.6180339887498949;
    for (int it = 0; it < 60; it++) {
        double c = b - gr * (b - a), d = a + gr * (b - a);
        if (fabs(wave(c, phase, cp, K)) > fabs(wave(d, phase, cp, K)))
            b = d;
        else
            a = c;
    }
    return fabs(wave(0.5 * (a + b), phase, cp, K));
}

static double wave_peak(double phase, const double *cp, int K)
{
    if (K <= 1)
        return 1.0;
    enum { M = 4096 };
    double v[M], peak = 0.0;
    for (int i = 0; i < M; i++)
        v[i] = fabs(wave((double)i / M, phase, cp, K));
    for (int i = 0; i < M; i++) {
        double l = v[(i + M - 1) % M], r = v[(i + 1) % M];
        if (v[i] >= l && v[i] >= r) /* a local maximum of the grid */
            peak = fmax(peak, fmax(v[i], golden_max((i - 1.0) / M, (i + 1.0) / M, phase, cp, K)));
    }
    return peak;
}

bac_status bac_gait_embed(const bac_gait *from, const double *xf, const bac_gait *to,
                          int nrods, double *xt, bac_err *err)
{
    const int I = nrods - 1, kf = kmax(from), kt = kmax(to), nt = bac_gait_nparams(to, nrods);
    const bac_gait_family f = from->family, t = to->family;
    int ok = f == BAC_GAIT_STEP || f == t ||
             (f == BAC_GAIT_PHASES && t == BAC_GAIT_INTERFACES) ||
             (f == BAC_GAIT_HARMONICS && t == BAC_GAIT_INTERFACES);
    char wf[16], wt[16];
    bac_choice_word(BAC_GAIT_FAMILIES, (int)f, wf, sizeof wf);
    bac_choice_word(BAC_GAIT_FAMILIES, (int)t, wt, sizeof wt);
    if (!ok)
        return bac_fail(err, BAC_EINPUT, "gait: the family %s does not hold the members of %s",
                        wt, wf);
    if (kf > kt)
        return bac_fail(err, BAC_EINPUT, "gait: %d harmonics cannot hold the %d of a member of %s",
                        kt, kf, wf);
    for (int i = 0; i < nt; i++)
        xt[i] = 0.0;
    /* every interface's phase and harmonics in from's terms */
    double dphi = f == BAC_GAIT_STEP || f == BAC_GAIT_HARMONICS ? xf[0] : 0.0;
    if (t == BAC_GAIT_STEP) {
        xt[0] = xf[0];
    } else if (t == BAC_GAIT_PHASES) {
        for (int m = 1; m < I; m++)
            xt[m - 1] = f == BAC_GAIT_PHASES ? xf[m - 1] : remainder(m * dphi, 2 * PI);
    } else if (t == BAC_GAIT_HARMONICS) {
        xt[0] = xf[0];
        for (int i = 1; i < 2 * kf - 1; i++)
            xt[i] = xf[i];
    } else if (f == BAC_GAIT_INTERFACES) { /* interfaces to interfaces: pad the harmonics */
        for (int i = 0; i < 2 * I - 1; i++)
            xt[i] = xf[i];
        for (int m = 0; m < I; m++)
            for (int i = 0; i < 2 * (kf - 1); i++)
                ((double *)ifc_harm(to, xt, I, m))[i] = ifc_harm(from, xf, I, m)[i];
    } else { /* step, phases or harmonics as interfaces */
        for (int m = 0; m < I; m++) {
            xt[m] = 1.0;
            if (m)
                xt[I + m - 1] = f == BAC_GAIT_PHASES ? xf[m - 1] : remainder(m * dphi, 2 * PI);
            if (f != BAC_GAIT_HARMONICS)
                continue;
            double *h = (double *)ifc_harm(to, xt, I, m);
            for (int k = 2; k <= kf; k++) { /* sin(2 pi k (t + m dphi / 2 pi) + p_k) */
                h[2 * k - 4] = xf[2 * k - 3];
                h[2 * k - 3] = remainder(xf[2 * k - 2] + k * m * dphi, 2 * PI);
            }
        }
    }
    return BAC_OK;
}

void bac_gait_table_free(bac_sliding_data *tab)
{
    if (!tab)
        return;
    free(tab->t);
    free(tab->L);
    tab->t = tab->L = NULL;
}

bac_status bac_gait_table(const bac_gait *g, const bac_scene *scene, const double *x, int rows,
                          bac_sliding_data *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    const int I = scene->nrods - 1, km = kmax(g);
    if (rows <= 0) /* the fewest that hold it exactly: the solver's samples stay the
                      colony's rule (the table's rule asks 4 a row) */
        rows = 2 * km + 1 > 4 ? 2 * km + 1 : 4; /* the table law takes 4 rows at least */
    if (rows < 2 * km + 1)
        return bac_fail(err, BAC_EINPUT, "gait: %d rows cannot hold harmonic %d", rows, km);
    out->rows = rows;
    out->interfaces = I;
    out->t = malloc((size_t)rows * sizeof *out->t);
    out->L = malloc((size_t)rows * (size_t)I * sizeof *out->L);
    if (!out->t || !out->L) {
        bac_gait_table_free(out);
        return bac_fail(err, BAC_ENOMEM, "gait: out of memory for a table");
    }
    snprintf(out->source, sizeof out->source, "gait");
    const double A = bac_sliding_of(scene)->amplitude * bac_rods_of(scene)->aspect;
    /* the scale of every interface: max |L_n| = A (r_n A for interfaces) */
    double *scale = malloc((size_t)I * sizeof *scale);
    if (!scale) {
        bac_gait_table_free(out);
        return bac_fail(err, BAC_ENOMEM, "gait: out of memory for a table");
    }
    for (int n = 0; n < I; n++) {
        if (g->family == BAC_GAIT_STEP || g->family == BAC_GAIT_PHASES)
            scale[n] = 1.0;
        else if (g->family == BAC_GAIT_HARMONICS) /* one waveform for all */
            scale[n] = n ? scale[0] : wave_peak(0.0, x + 1, km);
        else
            scale[n] = wave_peak(ifc_phase(x, I, n), ifc_harm(g, x, I, n), km) / ifc_peak(x, n);
        if (!(scale[n] > 0.0) || !isfinite(scale[n])) {
            free(scale);
            bac_gait_table_free(out);
            return bac_fail(err, BAC_EINPUT, "gait: interface %d's waveform is zero everywhere",
                            n + 1);
        }
    }
    for (int j = 0; j < rows; j++) {
        double t = (double)j / rows;
        out->t[j] = t;
        for (int n = 0; n < I; n++) {
            double v;
            if (g->family == BAC_GAIT_STEP)
                v = sin(2 * PI * t + n * x[0]);
            else if (g->family == BAC_GAIT_PHASES)
                v = sin(2 * PI * t + (n ? x[n - 1] : 0.0));
            else if (g->family == BAC_GAIT_HARMONICS)
                v = wave(t + n * x[0] / (2 * PI), 0.0, x + 1, km) / scale[n];
            else
                v = wave(t, ifc_phase(x, I, n), ifc_harm(g, x, I, n), km) / scale[n];
            out->L[(size_t)j * I + n] = A * v;
        }
    }
    free(scale);
    return BAC_OK;
}

double bac_gait_objective_of(const bac_gait *g, const bac_period *p)
{
    switch (g->objective) {
    case BAC_GAIT_ETA: return p->eta;
    case BAC_GAIT_SPEED:
        return p->P_swim > 0 ? fabs(p->U_swim) * sqrt(g->p_ref / p->P_swim) : 0.0;
    case BAC_GAIT_TURN: return fabs(p->dtheta);
    case BAC_GAIT_PUMPING: return fabs(p->Q_mean);
    case BAC_GAIT_EPSILON: return p->epsilon;
    }
    return 0.0;
}

bac_status bac_gait_value(const bac_gait *g, const bac_scene *scene, const double *x,
                          double *value, bac_period *p, bac_err *err)
{
    bac_sliding_data tab;
    bac_status st = bac_gait_table(g, scene, x, 0, &tab, err);
    if (st)
        return st;
    bac_scene sc = *scene;
    bac_sliding_of(&sc)->sliding_table = &tab;
    bac_sliding_of(&sc)->sliding_law = bac_sliding_kind_for_data(-1); /* the gait's own data */
    bac_period local, *out = p ? p : &local;
    st = bac_period_compute(&sc, NULL, out, err);
    bac_gait_table_free(&tab);
    if (st)
        return st;
    /* the table is gone; the period keeps its numbers */
    bac_sliding_of(&out->scene)->sliding_table = NULL;
    *value = bac_gait_objective_of(g, out);
    if (!p)
        bac_period_free(&local);
    return isfinite(*value) ? BAC_OK
                            : bac_fail(err, BAC_ENUM, "gait: the objective is not finite");
}
