/*
 * calibrate.c: cylinder references and the blob-line fit, see calibrate.h.
 */
#include "model/calibrate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/solver.h"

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

bac_status bac_line_friction(const bac_layout *layout, bac_friction *f, bac_err *err)
{
    int nb = layout->blobs_per_rod;
    if (nb < 1 || !(layout->blob_radius > 0.0))
        return bac_fail(err, BAC_EINPUT, "calibrate: need blobs >= 1 and radius > 0");
    double *pos = calloc(6 * (size_t)nb, sizeof *pos);
    if (!pos)
        return bac_fail(err, BAC_ENOMEM, "calibrate: out of memory");
    double *w = pos + 3 * nb; /* zero: a rigid rod */
    for (int i = 0; i < nb; i++)
        pos[3 * i] = (i - 0.5 * (nb - 1)) * layout->blob_spacing;
    bac_solver *s = bac_solver_new((size_t)nb, layout->blob_radius, 1.0, err);
    bac_status st = s ? BAC_OK : BAC_ENOMEM;
    if (s) {
        bac_rigid r;
        st = bac_solver_solve(s, (size_t)nb, pos, w, &r, err);
        if (!st) {
            /* planar path: R over (Ux, Uz, Omy) is what we need */
            f->par = r.R[0 * 6 + 0];
            f->perp = r.R[2 * 6 + 2];
            f->rot = r.R[4 * 6 + 4];
        }
    }
    bac_solver_free(s);
    free(pos);
    return st;
}

/* Residuals ln(f_blob / f_cyl) for (ln a, ln s). */
static bac_status residuals(double p, int nb, double la, double ls, const bac_friction *ref,
                            double r[3], bac_err *err)
{
    bac_layout l = {.blobs_per_rod = nb, .blob_radius = exp(la), .blob_spacing = exp(ls)};
    bac_friction f;
    bac_status st = bac_line_friction(&l, &f, err);
    if (st)
        return st;
    (void)p;
    r[0] = log(f.par / ref->par);
    r[1] = log(f.perp / ref->perp);
    r[2] = log(f.rot / ref->rot);
    return BAC_OK;
}

static double sumsq(const double r[3]) { return r[0] * r[0] + r[1] * r[1] + r[2] * r[2]; }

bac_status bac_calibrate_line(double p, int nb, const bac_layout *guess, bac_calib *out,
                              bac_err *err)
{
    if (!(p > 0.0) || nb < 2)
        return bac_fail(err, BAC_EINPUT,
                        "calibrate: need aspect > 0 and at least 2 blobs (one blob cannot "
                        "resist rotation), got %g, %d",
                        p, nb);
    bac_friction ref = bac_cylinder_friction(p);
    double a0 = 0.4, s0 = (p - 0.8) / (nb - 1);
    if (s0 <= 0.0)
        s0 = p / nb;
    if (guess && guess->blob_radius > 0 && guess->blob_spacing > 0) {
        a0 = guess->blob_radius;
        s0 = guess->blob_spacing;
    }
    double x[2] = {log(a0), log(s0)}, r[3];
    const int np = 2;
    bac_status st = residuals(p, nb, x[0], x[1], &ref, r, err);
    if (st)
        return st;
    double lambda = 1e-3, cost = sumsq(r);
    int it = 0, done = 0;
    for (; it < 100 && !done; it++) {
        /* Jacobian by central differences in log space. */
        double J[3][2] = {{0}}, h = 1e-6;
        for (int j = 0; j < np; j++) {
            double xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]}, rp[3], rm[3];
            xp[j] += h;
            xm[j] -= h;
            if ((st = residuals(p, nb, xp[0], xp[1], &ref, rp, err)) ||
                (st = residuals(p, nb, xm[0], xm[1], &ref, rm, err)))
                return st;
            for (int i = 0; i < 3; i++)
                J[i][j] = (rp[i] - rm[i]) / (2 * h);
        }
        double g[2] = {0, 0}, H[2][2] = {{0, 0}, {0, 0}};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < np; j++) {
                g[j] += J[i][j] * r[i];
                for (int k = 0; k < np; k++)
                    H[j][k] += J[i][j] * J[i][k];
            }
        int improved = 0;
        for (int tries = 0; tries < 30 && !improved; tries++) {
            double A00 = H[0][0] * (1 + lambda), A11 = H[1][1] * (1 + lambda);
            double A01 = H[0][1];
            double det = A00 * A11 - A01 * A01;
            double dx0 = -(A11 * g[0] - A01 * g[1]) / det;
            double dx1 = -(A00 * g[1] - A01 * g[0]) / det;
            /* keep steps moderate and the blob line inside the rod */
            double sc = fmax(fabs(dx0), fabs(dx1)) > 0.5 ? 0.5 / fmax(fabs(dx0), fabs(dx1)) : 1.0;
            double xn[2] = {x[0] + sc * dx0, x[1] + sc * dx1}, rn[3];
            if ((nb - 1) * exp(xn[1]) > p)
                xn[1] = log(p / (nb - 1));
            if ((st = residuals(p, nb, xn[0], xn[1], &ref, rn, err)))
                return st;
            double cn = sumsq(rn);
            if (cn < cost) {
                improved = 1;
                double dc = cost - cn;
                x[0] = xn[0];
                x[1] = xn[1];
                memcpy(r, rn, sizeof rn);
                cost = cn;
                lambda = fmax(lambda / 10, 1e-12);
                done = dc < 1e-16 * (1 + cost);
            } else {
                lambda *= 10;
            }
        }
        if (!improved)
            break;
    }
    if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(cost))
        return bac_fail(err, BAC_ENUM, "calibrate: the fit diverged (aspect %g, %d blobs)", p,
                        nb);
    out->aspect = p;
    out->layout.blobs_per_rod = nb;
    out->layout.blob_radius = exp(x[0]);
    out->layout.blob_spacing = exp(x[1]);
    out->err_par = expm1(r[0]);
    out->err_perp = expm1(r[1]);
    out->err_rot = expm1(r[2]);
    out->iterations = it;
    return BAC_OK;
}

double bac_calib_max_error(const bac_calib *c)
{
    return fmax(fabs(c->err_par), fmax(fabs(c->err_perp), fabs(c->err_rot)));
}

bac_status bac_calibrate_default(double p, bac_calib *out, bac_err *err)
{
    if (!(p >= BAC_CALIB_P_MIN && p <= BAC_CALIB_P_MAX))
        return bac_fail(err, BAC_EINPUT,
                        "calibrate: aspect %g outside %g..%g, the range of the cylinder "
                        "reference (Tirado et al. 1984)",
                        p, BAC_CALIB_P_MIN, BAC_CALIB_P_MAX);
    int dense = (int)ceil(p / BAC_CALIB_SPACING - 1e-9);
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
