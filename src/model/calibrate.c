/*
 * calibrate.c: cylinder references and the blob-line fit, see calibrate.h.
 */
#include "model/calibrate.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "core/solver.h"
#include "model/rod.h"

static const double PI = 3.14159265358979323846;

bac_friction bac_cylinder_friction(double p)
{
    double L = p, lp = log(p);
    double nu_par = -0.207 + 0.980 / p - 0.133 / (p * p);
    double nu_perp = 0.839 + 0.185 / p + 0.233 / (p * p);
    double d_perp = -0.662 + 0.917 / p - 0.050 / (p * p);
    bac_friction f = {
        .par = 2.0 * PI * L / (lp + nu_par),
        .perp = 4.0 * PI * L / (lp + nu_perp),
        .rot = PI * L * L * L / (3.0 * (lp + d_perp)),
    };
    return f;
}

bac_status bac_rod_friction(const bac_layout *layout, bac_friction *f, bac_err *err)
{
    int nb = layout->blobs_per_rod;
    if (nb < 1 || !(layout->blob_radius > 0.0))
        return bac_fail(err, BAC_EINPUT, "calibrate: need blobs >= 1 and radius > 0");
    double *pos = calloc(6 * (size_t)nb, sizeof *pos);
    if (!pos)
        return bac_fail(err, BAC_ENOMEM, "calibrate: out of memory");
    double *w = pos + 3 * nb; /* zero: a rigid rod */
    for (int i = 0; i < nb; i++)
        bac_rod_blob(layout, i, pos + 3 * i);
    bac_solver *s = bac_solver_new((size_t)nb, layout->blob_radius, 1.0, err);
    bac_status st = s ? BAC_OK : BAC_ENOMEM;
    if (s) {
        bac_rigid r;
        st = bac_solver_solve(s, (size_t)nb, pos, w, &r, err);
        if (!st) {
            /* (Ux, Uz, Omy) entries: the planar path computes just these */
            f->par = r.R[0 * 6 + 0];
            f->perp = r.R[2 * 6 + 2];
            f->rot = r.R[4 * 6 + 4];
        }
    }
    bac_solver_free(s);
    free(pos);
    return st;
}

bac_status bac_line_friction(const bac_layout *layout, bac_friction *f, bac_err *err)
{
    bac_layout l = *layout;
    l.model = BAC_ROD_LINE;
    return bac_rod_friction(&l, f, err);
}

/* What a fit varies: ln a, ln s and, for rings, ln R, with n (blobs or
 * rings) and m (blobs per ring) fixed. */
typedef struct {
    double p;
    int n, m;
    bac_rod_model model;
    int k; /* parameters: 2 (line) or 3 (rings) */
    bac_friction ref;
} fit_ctx;

static void make_layout(const fit_ctx *c, const double *x, bac_layout *l)
{
    memset(l, 0, sizeof *l);
    l->model = c->model;
    l->blob_radius = exp(x[0]);
    l->blob_spacing = exp(x[1]);
    l->rings = c->n;
    if (c->model == BAC_ROD_RINGS) {
        /* x[0] is ln R: blobs touch their neighbours around a ring */
        l->ring_blobs = c->m;
        l->ring_radius = exp(x[0]);
        l->blob_radius = l->ring_radius * sin(PI / c->m);
        l->blobs_per_rod = c->n * c->m + 2;
    } else {
        l->ring_blobs = 1;
        l->blobs_per_rod = c->n;
    }
}

/* Residuals ln(f_blob / f_cyl). */
static bac_status residuals(const fit_ctx *c, const double *x, double r[3], bac_err *err)
{
    bac_layout l;
    make_layout(c, x, &l);
    bac_friction f;
    bac_status st = bac_rod_friction(&l, &f, err);
    if (st)
        return st;
    r[0] = log(f.par / c->ref.par);
    r[1] = log(f.perp / c->ref.perp);
    r[2] = log(f.rot / c->ref.rot);
    return BAC_OK;
}

static double sumsq(const double r[3]) { return r[0] * r[0] + r[1] * r[1] + r[2] * r[2]; }

/* Keep the stations inside the rod: (n - 1) s <= p. */
static void clamp(const fit_ctx *c, double *x)
{
    if ((c->n - 1) * exp(x[1]) > c->p)
        x[1] = log(c->p / (c->n - 1));
}

/* Solve the k x k system A d = b (k <= 3) by Gaussian elimination. */
static int small_solve(int k, double A[3][3], double b[3], double d[3])
{
    for (int i = 0; i < k; i++) {
        int piv = i;
        for (int r = i + 1; r < k; r++)
            if (fabs(A[r][i]) > fabs(A[piv][i]))
                piv = r;
        if (fabs(A[piv][i]) < 1e-300)
            return -1;
        for (int c = 0; c < k; c++) {
            double t = A[i][c];
            A[i][c] = A[piv][c];
            A[piv][c] = t;
        }
        double t = b[i];
        b[i] = b[piv];
        b[piv] = t;
        for (int r = i + 1; r < k; r++) {
            double f = A[r][i] / A[i][i];
            for (int c = i; c < k; c++)
                A[r][c] -= f * A[i][c];
            b[r] -= f * b[i];
        }
    }
    for (int i = k - 1; i >= 0; i--) {
        double v = b[i];
        for (int c = i + 1; c < k; c++)
            v -= A[i][c] * d[c];
        d[i] = v / A[i][i];
    }
    return 0;
}

/* Levenberg-Marquardt on the log parameters x (k of them), from x. */
static bac_status fit(const fit_ctx *c, double *x, double r[3], int *iterations, bac_err *err)
{
    const int k = c->k;
    bac_status st = residuals(c, x, r, err);
    if (st)
        return st;
    double lambda = 1e-3, cost = sumsq(r);
    int it = 0, done = 0;
    for (; it < 100 && !done; it++) {
        /* Jacobian by central differences in log space. */
        double J[3][3] = {{0}}, h = 1e-6;
        for (int j = 0; j < k; j++) {
            double xp[3], xm[3], rp[3], rm[3];
            memcpy(xp, x, 3 * sizeof *x);
            memcpy(xm, x, 3 * sizeof *x);
            xp[j] += h;
            xm[j] -= h;
            if ((st = residuals(c, xp, rp, err)) || (st = residuals(c, xm, rm, err)))
                return st;
            for (int i = 0; i < 3; i++)
                J[i][j] = (rp[i] - rm[i]) / (2 * h);
        }
        double g[3] = {0}, H[3][3] = {{0}};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < k; j++) {
                g[j] += J[i][j] * r[i];
                for (int l = 0; l < k; l++)
                    H[j][l] += J[i][j] * J[i][l];
            }
        int improved = 0;
        for (int tries = 0; tries < 30 && !improved; tries++) {
            double A[3][3], b[3], d[3] = {0};
            for (int i = 0; i < k; i++) {
                for (int j = 0; j < k; j++)
                    A[i][j] = H[i][j] * (i == j ? 1 + lambda : 1.0);
                b[i] = -g[i];
            }
            if (small_solve(k, A, b, d)) {
                lambda *= 10;
                continue;
            }
            /* keep steps moderate */
            double big = 0.0;
            for (int i = 0; i < k; i++)
                big = fmax(big, fabs(d[i]));
            double sc = big > 0.5 ? 0.5 / big : 1.0;
            double xn[3] = {x[0], x[1], x[2]}, rn[3];
            for (int i = 0; i < k; i++)
                xn[i] += sc * d[i];
            clamp(c, xn);
            if ((st = residuals(c, xn, rn, err)))
                return st;
            double cn = sumsq(rn);
            if (cn < cost) {
                improved = 1;
                /* converged when a near-Gauss-Newton step (small damping) in
                 * ln(parameter) is below 1e-12: the fit is then reproducible to
                 * the round-off of the frictions, not to where damping stalled */
                done = sc * big < 1e-12 && lambda <= 1e-6;
                memcpy(x, xn, 3 * sizeof *x);
                memcpy(r, rn, sizeof rn);
                cost = cn;
                lambda = fmax(lambda / 10, 1e-12);
            } else {
                lambda *= 10;
            }
        }
        if (!improved)
            break;
    }
    *iterations = it;
    for (int i = 0; i < k; i++)
        if (!isfinite(x[i]))
            return bac_fail(err, BAC_ENUM, "calibrate: the fit diverged (aspect %g)", c->p);
    if (!isfinite(cost))
        return bac_fail(err, BAC_ENUM, "calibrate: the fit diverged (aspect %g)", c->p);
    return BAC_OK;
}

static void fill_calib(const fit_ctx *c, const double *x, const double r[3], int it,
                       bac_calib *out)
{
    out->aspect = c->p;
    make_layout(c, x, &out->layout);
    out->err_par = expm1(r[0]);
    out->err_perp = expm1(r[1]);
    out->err_rot = expm1(r[2]);
    out->iterations = it;
}

bac_status bac_calibrate_line(double p, int nb, const bac_layout *guess, bac_calib *out,
                              bac_err *err)
{
    if (!(p > 0.0) || nb < 2)
        return bac_fail(err, BAC_EINPUT,
                        "calibrate: need aspect > 0 and at least 2 blobs (one blob cannot "
                        "resist rotation), got %g, %d",
                        p, nb);
    fit_ctx c = {.p = p, .n = nb, .m = 1, .model = BAC_ROD_LINE, .k = 2,
                 .ref = bac_cylinder_friction(p)};
    double a0 = 0.4, s0 = (p - 0.8) / (nb - 1);
    if (s0 <= 0.0)
        s0 = p / nb;
    if (guess && guess->blob_radius > 0 && guess->blob_spacing > 0) {
        a0 = guess->blob_radius;
        s0 = guess->blob_spacing;
    }
    double x[3] = {log(a0), log(s0), 0.0}, r[3];
    int it = 0;
    bac_status st = fit(&c, x, r, &it, err);
    if (st)
        return st;
    fill_calib(&c, x, r, it, out);
    return BAC_OK;
}

bac_status bac_calibrate_rings(double p, int m, int rings, bac_calib *out, bac_err *err)
{
    if (!(p > 0.0) || m < 3 || rings < 2)
        return bac_fail(err, BAC_EINPUT,
                        "calibrate: rings need aspect > 0, at least 3 blobs a ring and 2 "
                        "rings, got %g, %d, %d",
                        p, m, rings);
    fit_ctx c = {.p = p, .n = rings, .m = m, .model = BAC_ROD_RINGS, .k = 2,
                 .ref = bac_cylinder_friction(p)};
    /* Guess: blobs touching around a ring of outer radius h/2. */
    double R0 = 0.5 / (1.0 + sin(PI / m)), a0 = R0 * sin(PI / m);
    double s0 = (p - 2.0 * a0) / (rings - 1);
    if (s0 <= 0.0)
        s0 = p / rings;
    double x[3] = {log(R0), log(s0), 0.0}, r[3];
    int it = 0;
    bac_status st = fit(&c, x, r, &it, err);
    if (st)
        return st;
    fill_calib(&c, x, r, it, out);
    return BAC_OK;
}

int bac_rings_default_count(double p, int m)
{
    /* ring spacing about the arc spacing between a ring's blobs */
    double R0 = 0.5 / (1.0 + sin(PI / m)), arc = 2.0 * PI * R0 / m;
    int n = (int)ceil(p / arc - 1e-9) + 1;
    return n < 2 ? 2 : n;
}

double bac_calib_max_error(const bac_calib *c)
{
    return fmax(fabs(c->err_par), fmax(fabs(c->err_perp), fabs(c->err_rot)));
}

bac_status bac_calibrate_default(double p, bac_calib *out, bac_err *err)
{
    return bac_calibrate_spaced(p, BAC_CALIB_SPACING, out, err);
}

static bac_status calibrate_spaced(double p, double spacing, bac_calib *out, bac_err *err)
{
    if (!(p >= BAC_CALIB_P_MIN && p <= BAC_CALIB_P_MAX))
        return bac_fail(err, BAC_EINPUT,
                        "calibrate: aspect %g outside %g..%g, the range of the cylinder "
                        "reference (Tirado et al. 1984)",
                        p, BAC_CALIB_P_MIN, BAC_CALIB_P_MAX);
    int dense = (int)ceil(p / spacing - 1e-9);
    if (dense < 2)
        dense = 2;
    bac_status st = bac_calibrate_line(p, dense, NULL, out, err);
    if (st || bac_calib_max_error(out) <= 0.02)
        return st;
    for (int nb = 2; nb < dense; nb++) {
        bac_calib c;
        if ((st = bac_calibrate_line(p, nb, NULL, &c, err)))
            return st;
        if (bac_calib_max_error(&c) < bac_calib_max_error(out))
            *out = c;
    }
    return BAC_OK;
}

/* Remembered fits: the fit is deterministic, so a cached result is the
 * result. A colony rod's fit is about 1 ms, but the flagellum's line at a
 * quarter of the spacing costs more than its period (a whole `run` at
 * L = 50 h: 0.22 s at standard, 219 blobs fitted at L/h = 30; 0.99 s at
 * fine), and a sweep over N_lambda would redo the same fit every row. A
 * fixed round-robin table behind a mutex (layouts are resolved from
 * OpenMP threads and from the explorer's worker thread), never freed
 * (static storage). */
#define CALIB_CACHE 16
bac_status bac_calibrate_spaced(double p, double spacing, bac_calib *out, bac_err *err)
{
    static struct {
        double p, spacing;
        bac_calib c;
    } cache[CALIB_CACHE];
    static int used = 0, next = 0;
    static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    int hit = 0;
    pthread_mutex_lock(&lock);
    for (int i = 0; i < used && !hit; i++)
        if (cache[i].p == p && cache[i].spacing == spacing) {
            *out = cache[i].c;
            hit = 1;
        }
    pthread_mutex_unlock(&lock);
    if (hit)
        return BAC_OK;
    bac_status st = calibrate_spaced(p, spacing, out, err);
    if (st)
        return st;
    pthread_mutex_lock(&lock);
    cache[next].p = p;
    cache[next].spacing = spacing;
    cache[next].c = *out;
    next = (next + 1) % CALIB_CACHE;
    if (used < CALIB_CACHE)
        used++;
    pthread_mutex_unlock(&lock);
    return BAC_OK;
}
