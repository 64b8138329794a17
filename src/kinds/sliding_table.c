/*
 * sliding_table.c: the sliding law "table", data interpolated periodically
 * (sliding_table.h).
 *
 * Uniform times: the trigonometric interpolant of the rows (real Fourier
 * coefficients by a direct DFT, the Nyquist term halved so the series
 * passes through the samples), exact for a sampled trigonometric
 * polynomial of degree < rows / 2: a sine sampled at 24 rows is the sine
 * law again (tests/test_sliding_file.c). Non-uniform times: a periodic
 * cubic spline through the rows (C^2, the cyclic tridiagonal system solved
 * by the Sherman-Morrison correction of two Thomas sweeps). Either way the
 * rate is the derivative of the same interpolant.
 *
 * Symmetry: declared when the interpolant itself has L_n(t + 1/2) =
 * -L_n(t) to 1e-12 of its largest |L| (checked on 16 instants here; the
 * common check in sliding.c then runs as for every law). Memory: the
 * coefficients, in self->data, freed by release.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/sliding.h"
#include "kinds/sliding_table.h"

static const double PI = BAC_SLIDING_PI;

typedef struct {
    const bac_sliding_data *tab;
    int uniform, M;  /* M = rows / 2 (trigonometric) */
    double *a, *b;   /* trigonometric: (M + 1) x interfaces each */
    double *d2;      /* spline: second derivatives, rows x interfaces */
    int symmetric;
} table_data;

int bac_sliding_data_uniform(const bac_sliding_data *tab)
{
    double step = 1.0 / tab->rows;
    for (int j = 0; j < tab->rows; j++)
        if (fabs(tab->t[j] - tab->t[0] - j * step) > 1e-9 * step)
            return 0;
    return 1;
}

static void trig_fit(table_data *d)
{
    const bac_sliding_data *tab = d->tab;
    const int K = tab->rows, I = tab->interfaces, M = K / 2;
    for (int n = 0; n < I; n++)
        for (int m = 0; m <= M; m++) {
            double sa = 0.0, sb = 0.0;
            for (int j = 0; j < K; j++) {
                double ph = 2.0 * PI * m * (tab->t[j] - tab->t[0]);
                sa += tab->L[(size_t)j * I + n] * cos(ph);
                sb += tab->L[(size_t)j * I + n] * sin(ph);
            }
            double scale = (m == 0 || 2 * m == K) ? 1.0 / K : 2.0 / K;
            d->a[(size_t)m * I + n] = sa * scale;
            d->b[(size_t)m * I + n] = 2 * m == K ? 0.0 : sb * scale;
        }
}

/* Periodic cubic spline second derivatives of one column: the cyclic
 * system h_{j-1} m_{j-1} + 2 (h_{j-1} + h_j) m_j + h_j m_{j+1} = 6 (s_j -
 * s_{j-1}), s_j the slope of interval j, by Sherman-Morrison. */
static int spline_column(int K, const double *t, const double *y, int stride, double *m,
                         double *work)
{
    double *h = work, *diag = h + K, *rhs = diag + K, *u = rhs + K, *z = u + K, *cp = z + K;
    for (int j = 0; j < K; j++) {
        double tn = j + 1 < K ? t[j + 1] : t[0] + 1.0;
        h[j] = tn - t[j];
        if (!(h[j] > 0.0))
            return 1;
    }
    for (int j = 0; j < K; j++) {
        int jm = (j + K - 1) % K, jp = (j + 1) % K;
        double sj = (y[(size_t)jp * stride] - y[(size_t)j * stride]) / h[j];
        double sm = (y[(size_t)j * stride] - y[(size_t)jm * stride]) / h[jm];
        diag[j] = 2.0 * (h[jm] + h[j]);
        rhs[j] = 6.0 * (sj - sm);
    }
    /* A = T + u v^T with corners: a_{0,K-1} = h[K-1], a_{K-1,0} = h[K-1]. */
    double gamma = -diag[0], alpha = h[K - 1], beta = h[K - 1];
    for (int pass = 0; pass < 2; pass++) {
        double *x = pass ? z : m, *r = pass ? u : rhs;
        if (pass) {
            for (int j = 0; j < K; j++)
                u[j] = 0.0;
            u[0] = gamma;
            u[K - 1] = alpha;
        }
        /* Thomas on T: diag with diag[0] - gamma, diag[K-1] - alpha beta / gamma */
        double b0 = diag[0] - gamma;
        cp[0] = h[0] / b0;
        x[0] = r[0] / b0;
        for (int j = 1; j < K; j++) {
            double bj = diag[j] - (j == K - 1 ? alpha * beta / gamma : 0.0);
            double sub = h[j - 1], den = bj - sub * cp[j - 1];
            cp[j] = j < K - 1 ? h[j] / den : 0.0;
            x[j] = (r[j] - sub * x[j - 1]) / den;
        }
        for (int j = K - 2; j >= 0; j--)
            x[j] -= cp[j] * x[j + 1];
    }
    double vy = m[0] + beta / gamma * m[K - 1], vz = z[0] + beta / gamma * z[K - 1];
    double f = vy / (1.0 + vz);
    for (int j = 0; j < K; j++)
        m[j] -= f * z[j];
    return 0;
}

static void eval_one(const table_data *d, int n, double t, double *L, double *dL)
{
    const bac_sliding_data *tab = d->tab;
    const int K = tab->rows, I = tab->interfaces;
    if (d->uniform) {
        double s = t - tab->t[0], v = 0.0, dv = 0.0;
        for (int m = 0; m <= d->M; m++) {
            double w = 2.0 * PI * m, c = cos(w * s), sn = sin(w * s);
            double a = d->a[(size_t)m * I + n], b = d->b[(size_t)m * I + n];
            v += a * c + b * sn;
            dv += w * (b * c - a * sn);
        }
        *L = v;
        *dL = dv;
        return;
    }
    double x = t - floor(t);
    if (x < tab->t[0])
        x += 1.0;
    int j = 0;
    while (j + 1 < K && tab->t[j + 1] <= x)
        j++;
    int jp = (j + 1) % K;
    double t0 = tab->t[j], t1 = j + 1 < K ? tab->t[j + 1] : tab->t[0] + 1.0, h = t1 - t0;
    double y0 = tab->L[(size_t)j * I + n], y1 = tab->L[(size_t)jp * I + n];
    double m0 = d->d2[(size_t)j * I + n], m1 = d->d2[(size_t)jp * I + n];
    double A = (t1 - x) / h, B = (x - t0) / h;
    *L = A * y0 + B * y1 + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
    *dL = (y1 - y0) / h + ((1.0 - 3.0 * A * A) * m0 + (3.0 * B * B - 1.0) * m1) * h / 6.0;
}

static void table_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    const table_data *d = self->data;
    for (int n = 0; n < self->interfaces; n++) {
        double v, dv;
        eval_one(d, n, t, &v, &dv);
        if (L)
            L[n] = v;
        if (dL)
            dL[n] = dv;
    }
}

static void table_release(bac_sliding *self)
{
    table_data *d = self->data;
    if (d) {
        free(d->a);
        free(d->d2);
        free(d);
    }
}

static bac_status table_init(bac_sliding *self, const bac_scene *scene, bac_err *err)
{
    const bac_sliding_data *tab = bac_sliding_of(scene)->sliding_table;
    if (!tab)
        return bac_fail(err, BAC_EINPUT, "sliding-law table needs sliding data (--sliding FILE)");
    if (tab->interfaces != self->interfaces)
        return bac_fail(err, BAC_EINPUT,
                        "sliding data %s: %d interfaces (L1..L%d), but nrods %d has %d",
                        tab->source, tab->interfaces, tab->interfaces, scene->nrods,
                        self->interfaces);
    if (tab->rows < 4)
        return bac_fail(err, BAC_EINPUT, "sliding data %s: %d rows, need at least 4",
                        tab->source, tab->rows);
    table_data *d = calloc(1, sizeof *d);
    if (!d)
        return bac_fail(err, BAC_ENOMEM, "sliding: out of memory");
    self->data = d;
    d->tab = tab;
    d->uniform = bac_sliding_data_uniform(tab);
    const int K = tab->rows, I = tab->interfaces;
    if (d->uniform) {
        d->M = K / 2;
        d->a = malloc(2 * (size_t)(d->M + 1) * I * sizeof *d->a);
        if (!d->a)
            return bac_fail(err, BAC_ENOMEM, "sliding: out of memory");
        d->b = d->a + (size_t)(d->M + 1) * I;
        trig_fit(d);
    } else {
        d->d2 = malloc((size_t)K * I * sizeof *d->d2);
        double *work = malloc(6 * (size_t)K * sizeof *work), *col = malloc((size_t)K * sizeof *col);
        if (!d->d2 || !work || !col) {
            free(work);
            free(col);
            return bac_fail(err, BAC_ENOMEM, "sliding: out of memory");
        }
        for (int n = 0; n < I; n++) {
            spline_column(K, tab->t, tab->L + n, I, col, work);
            for (int j = 0; j < K; j++)
                d->d2[(size_t)j * I + n] = col[j];
        }
        free(work);
        free(col);
    }
    /* the amplitude scale for the checks: the largest |L| of the data */
    double big = 0.0;
    for (size_t i = 0; i < (size_t)K * I; i++)
        big = fmax(big, fabs(tab->L[i]));
    self->amplitude = big;
    d->symmetric = 1;
    for (int c = 0; c < 16 && d->symmetric; c++)
        for (int n = 0; n < I && d->symmetric; n++) {
            double v0, v1, r0, r1;
            eval_one(d, n, c / 32.0 + 0.013, &v0, &r0);
            eval_one(d, n, c / 32.0 + 0.513, &v1, &r1);
            if (fabs(v0 + v1) > 1e-12 * big || fabs(r0 + r1) > 2.0 * PI * 1e-12 * big)
                d->symmetric = 0;
        }
    return BAC_OK;
}

static int table_antisymmetric(const bac_sliding *self)
{
    const table_data *d = self->data;
    return d && d->symmetric;
}

static double table_peak(const bac_sliding *self)
{
    double m = 0.0, L[1000];
    for (int i = 0; i < 1024; i++) {
        table_eval(self, i / 1024.0, L, NULL);
        for (int n = 0; n < self->interfaces; n++)
            m = fmax(m, fabs(L[n]));
    }
    return m;
}

/* Sliding data resolve features down to their row spacing: at least 4
 * samples a row (colony.c's samples rule gives the measurement). */
static int table_samples(const bac_scene *scene)
{
    const bac_sliding_data *d = bac_scene_sliding_data(scene);
    return d ? 4 * d->rows : 0;
}

static int table_describe(const bac_scene *scene, char *buf, size_t cap)
{
    const bac_sliding_data *d = bac_scene_sliding_data(scene);
    if (!d)
        return 0;
    snprintf(buf, cap, "sliding data %s (%d rows)", d->source, d->rows);
    return 1;
}

extern const bac_sliding_kind bac_sliding_table; /* named by the registry, kinds.c */
const bac_sliding_kind bac_sliding_table = {
    .name = "table",
    .flags = BAC_SLIDING_DATA,
    .help = "sliding data (--sliding FILE), interpolated periodically (trigonometric for "
            "uniform times, a periodic cubic spline otherwise)",
    .init = table_init,
    .eval = table_eval,
    .release = table_release,
    .antisymmetric = table_antisymmetric,
    .peak = table_peak,
    .samples = table_samples,
    .describe = table_describe,
};
