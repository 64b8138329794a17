/*
 * optimize.c: the best N_lambda by a coarse scan, a bracket on the grid and
 * Brent's method, see optimize.h.
 */
#include "study/optimize.h"

#include <math.h>
#include <stdlib.h>

#include "core/bac_clock.h"
#include "period/period.h"

#define CACHE_MAX 256

typedef struct {
    bac_scene scene; /* at the refinement quality */
    int evaluations;
    const bac_optimize_opts *opts; /* its progress callback */
    int ncache;
    double cx[CACHE_MAX], ceta[CACHE_MAX], cu[CACHE_MAX];
} ctx;

/* eta and U_swim of scene s at N_lambda x (one period). */
static bac_status period_at(const bac_scene *s0, double x, double *eta, double *u, bac_err *err)
{
    bac_scene s = *s0;
    s.nlambda = x;
    bac_period p;
    bac_status st = bac_period_compute(&s, NULL, &p, err);
    if (st)
        return st;
    *eta = p.eta;
    *u = p.U_swim;
    bac_period_free(&p);
    return BAC_OK;
}

/* The same at the refinement quality, through the cache. */
static bac_status eval(ctx *c, double x, double *eta, double *u, bac_err *err)
{
    for (int i = 0; i < c->ncache; i++)
        if (c->cx[i] == x) {
            *eta = c->ceta[i];
            *u = c->cu[i];
            return BAC_OK;
        }
    bac_status st = period_at(&c->scene, x, eta, u, err);
    if (st)
        return st;
    c->evaluations++;
    if (c->opts->progress)
        c->opts->progress(c->opts->progress_ctx, 0);
    if (c->ncache < CACHE_MAX) {
        c->cx[c->ncache] = x;
        c->ceta[c->ncache] = *eta;
        c->cu[c->ncache] = *u;
        c->ncache++;
    }
    return BAC_OK;
}

static double objective(int which, double eta, double u)
{
    return which ? fabs(u) : eta;
}

/* Brent's maximisation of f on the bracket a < b < c with f(b) >= f(a),
 * f(c): stops when every point of the bracket is within tol_rel |x| +
 * tol_abs of the best point x. On return *xbest, *fbest, *ubest describe
 * the best point evaluated. (Brent, Algorithms for Minimization without
 * Derivatives, 1973, chapter 5.) */
static bac_status brent(ctx *c, int which, double a, double b, double cc, double fb, double ub,
                        double tol_rel, double tol_abs, double *xbest, double *fbest,
                        double *ubest, bac_err *err)
{
    const double CGOLD = 0.3819660112501051;
    double x = b, w = b, v = b, fx = fb, fw = fb, fv = fb, ux = ub;
    double d = 0.0, e = 0.0;
    double lo = a, hi = cc;
    for (int it = 0; it < 100; it++) {
        double xm = 0.5 * (lo + hi);
        double tol1 = 0.5 * (tol_rel * fabs(x) + tol_abs), tol2 = 2.0 * tol1;
        if (fabs(x - xm) <= tol2 - 0.5 * (hi - lo))
            break;
        int golden = 1;
        if (fabs(e) > tol1) { /* try a parabola through x, w, v (maximum) */
            double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw);
            double p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0.0)
                p = -p;
            q = fabs(q);
            double etemp = e;
            e = d;
            if (!(fabs(p) >= fabs(0.5 * q * etemp) || p <= q * (lo - x) || p >= q * (hi - x))) {
                d = p / q;
                double u = x + d;
                if (u - lo < tol2 || hi - u < tol2)
                    d = xm >= x ? tol1 : -tol1;
                golden = 0;
            }
        }
        if (golden) {
            e = x >= xm ? lo - x : hi - x;
            d = CGOLD * e;
        }
        double u = fabs(d) >= tol1 ? x + d : x + (d >= 0 ? tol1 : -tol1);
        double eu, uu;
        bac_status st = eval(c, u, &eu, &uu, err);
        if (st)
            return st;
        double fu = objective(which, eu, uu);
        if (fu >= fx) {
            if (u >= x)
                lo = x;
            else
                hi = x;
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
            ux = uu;
        } else {
            if (u < x)
                lo = u;
            else
                hi = u;
            if (fu >= fw || w == x) {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if (fu >= fv || v == x || v == w) {
                v = u;
                fv = fu;
            }
        }
    }
    *xbest = x;
    *fbest = fx;
    *ubest = ux;
    return BAC_OK;
}

/* Refine objective `which` from the coarse grid's best index i: bracket on
 * the grid at the refinement quality, then Brent. */
static bac_status refine(ctx *c, int which, const double *grid, int n, int i, double tol_rel,
                         double tol_abs, double *xbest, double *fbest, double *ubest,
                         bac_err *err)
{
    bac_status st;
    double e[3], u[3], f[3];
    for (int step = 0; step < n; step++) {
        int lo = i > 0 ? i - 1 : 0, hi = i < n - 1 ? i + 1 : n - 1;
        int idx[3] = {lo, i, hi};
        for (int k = 0; k < 3; k++) {
            if ((st = eval(c, grid[idx[k]], &e[k], &u[k], err)))
                return st;
            f[k] = objective(which, e[k], u[k]);
        }
        if (f[0] > f[1] && lo < i) {
            i = lo; /* the peak lies further down the grid */
            continue;
        }
        if (f[2] > f[1] && hi > i) {
            i = hi;
            continue;
        }
        if (lo == i || hi == i) { /* the best is an end of the range */
            *xbest = grid[i];
            *fbest = f[1];
            *ubest = u[1];
            return BAC_OK;
        }
        return brent(c, which, grid[lo], grid[i], grid[hi], f[1], u[1], tol_rel, tol_abs,
                     xbest, fbest, ubest, err);
    }
    return bac_fail(err, BAC_ENUM, "optimize: no bracket of the maximum found on the grid");
}

void bac_optimize_opts_default(bac_optimize_opts *opts)
{
    *opts = (bac_optimize_opts){.lo = 0.0, .hi = 2.0, .coarse = 20,
                                .coarse_quality = BAC_QUALITY_PREVIEW, .tol_rel = 0.01,
                                .tol_abs = 1e-4, .speed = 1};
}

bac_status bac_optimize(const bac_scene *base, const bac_optimize_opts *o, bac_optimum *out,
                        bac_err *err)
{
    if (!(o->hi > o->lo) || o->coarse < 2 || o->coarse > 10000 || !(o->tol_rel >= 0.0) ||
        !(o->tol_abs >= 0.0) || !(o->tol_rel + o->tol_abs > 0.0) || o->coarse_quality < -1 ||
        o->coarse_quality > BAC_QUALITY_FINE)
        return bac_fail(err, BAC_EINPUT,
                        "optimize: need hi > lo, 2 <= coarse <= 10000, tolerances >= 0 and not "
                        "both 0, a quality (got %g, %g, %d, %g, %g, %d)",
                        o->lo, o->hi, o->coarse, o->tol_rel, o->tol_abs, o->coarse_quality);
    ctx *c = malloc(sizeof *c);
    int n = o->coarse + 1;
    double *x = malloc(3 * (size_t)n * sizeof *x);
    if (!c || !x) {
        free(c);
        free(x);
        return bac_fail(err, BAC_ENOMEM, "optimize: out of memory");
    }
    c->scene = *base;
    c->evaluations = 0;
    c->opts = o;
    c->ncache = 0;
    bac_scene coarse = *base;
    if (o->coarse_quality >= 0)
        coarse.quality = o->coarse_quality;
    int same = coarse.quality == base->quality;
    double *eta = x + n, *u = eta + n;
    bac_status st = BAC_OK;
    int ie = 0, iu = 0, ncoarse = 0;
    double t0 = bac_clock_seconds();
    for (int i = 0; i < n && !st; i++) {
        x[i] = o->lo + (o->hi - o->lo) * i / o->coarse;
        if (same) {
            st = eval(c, x[i], &eta[i], &u[i], err);
        } else {
            st = period_at(&coarse, x[i], &eta[i], &u[i], err);
            ncoarse++;
            if (!st && o->progress)
                o->progress(o->progress_ctx, 1);
        }
        if (!st && eta[i] > eta[ie])
            ie = i;
        if (!st && fabs(u[i]) > fabs(u[iu]))
            iu = i;
    }
    double t1 = bac_clock_seconds();
    out->nlambda_speed_max = out->U_swim_at_speed_max = NAN;
    if (!st) {
        double fb, ub;
        st = refine(c, 0, x, n, ie, o->tol_rel, o->tol_abs, &out->nlambda_eta_max,
                    &out->eta_max, &ub, err);
        if (!st && o->speed) {
            st = refine(c, 1, x, n, iu, o->tol_rel, o->tol_abs, &out->nlambda_speed_max, &fb,
                        &out->U_swim_at_speed_max, err);
        }
    }
    out->coarse_evaluations = ncoarse;
    out->evaluations = c->evaluations + ncoarse;
    out->seconds_coarse = t1 - t0;
    out->seconds_refine = bac_clock_seconds() - t1;
    free(x);
    free(c);
    return st;
}
