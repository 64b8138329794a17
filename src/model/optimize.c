/*
 * optimize.c: the best N_lambda by a coarse scan and golden-section
 * refinement, see optimize.h.
 */
#include "model/optimize.h"

#include <math.h>
#include <stdlib.h>

#include "model/period.h"

typedef struct {
    bac_scene scene;
    int evaluations;
} ctx;

/* eta and U_swim at N_lambda x. */
static bac_status eval(ctx *c, double x, double *eta, double *u, bac_err *err)
{
    bac_scene s = c->scene;
    s.nlambda = x;
    bac_period p;
    bac_status st = bac_period_compute(&s, NULL, &p, err);
    if (st)
        return st;
    c->evaluations++;
    *eta = p.eta;
    *u = p.U_swim;
    bac_period_free(&p);
    return BAC_OK;
}

/* Maximise f = eta (which = 0) or |U_swim| (which = 1) on [a, b]. */
static bac_status golden(ctx *c, int which, double a, double b, double tol, double *xbest,
                         double *fbest, double *ubest, bac_err *err)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a), e1, u1, e2, u2;
    bac_status st;
    if ((st = eval(c, x1, &e1, &u1, err)) || (st = eval(c, x2, &e2, &u2, err)))
        return st;
    double f1 = which ? fabs(u1) : e1, f2 = which ? fabs(u2) : e2;
    while (b - a > tol) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            u2 = u1;
            x1 = b - g * (b - a);
            if ((st = eval(c, x1, &e1, &u1, err)))
                return st;
            f1 = which ? fabs(u1) : e1;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            u1 = u2;
            x2 = a + g * (b - a);
            if ((st = eval(c, x2, &e2, &u2, err)))
                return st;
            f2 = which ? fabs(u2) : e2;
        }
    }
    if (f1 >= f2 && f1 > *fbest) {
        *xbest = x1;
        *fbest = f1;
        *ubest = u1;
    } else if (f2 > *fbest) {
        *xbest = x2;
        *fbest = f2;
        *ubest = u2;
    }
    return BAC_OK;
}

bac_status bac_optimize_nlambda(const bac_scene *base, double lo, double hi, int coarse,
                                double tol, bac_optimum *out, bac_err *err)
{
    if (!(hi > lo) || coarse < 2 || !(tol > 0.0))
        return bac_fail(err, BAC_EINPUT,
                        "optimize: need hi > lo, coarse >= 2, tol > 0 (got %g, %g, %d, %g)", lo,
                        hi, coarse, tol);
    ctx c = {.scene = *base, .evaluations = 0};
    double *x = malloc(3 * (size_t)(coarse + 1) * sizeof *x);
    if (!x)
        return bac_fail(err, BAC_ENOMEM, "optimize: out of memory");
    double *eta = x + coarse + 1, *u = eta + coarse + 1;
    bac_status st = BAC_OK;
    int ie = 0, iu = 0;
    for (int i = 0; i <= coarse && !st; i++) {
        x[i] = lo + (hi - lo) * i / coarse;
        st = eval(&c, x[i], &eta[i], &u[i], err);
        if (!st && eta[i] > eta[ie])
            ie = i;
        if (!st && fabs(u[i]) > fabs(u[iu]))
            iu = i;
    }
    if (!st) {
        out->nlambda_eta_max = x[ie];
        out->eta_max = eta[ie];
        out->nlambda_speed_max = x[iu];
        out->U_swim_at_speed_max = u[iu];
        double fb = eta[ie], ub = u[ie];
        st = golden(&c, 0, x[ie > 0 ? ie - 1 : 0], x[ie < coarse ? ie + 1 : coarse], tol,
                    &out->nlambda_eta_max, &fb, &ub, err);
        out->eta_max = fb;
        double fs = fabs(u[iu]), us = u[iu];
        if (!st)
            st = golden(&c, 1, x[iu > 0 ? iu - 1 : 0], x[iu < coarse ? iu + 1 : coarse], tol,
                        &out->nlambda_speed_max, &fs, &us, err);
        out->U_swim_at_speed_max = us;
    }
    out->evaluations = c.evaluations;
    free(x);
    return st;
}
