/*
 * rft.c: resistive force theory for subproblem 1, see rft.h.
 */
#include "period/rft.h"

#include <math.h>
#include <stdlib.h>

#include "model/body.h"
#include "model/frame.h"

bac_status bac_rft_u1(const bac_scene *scene, int K, double ratio, const double *theta,
                      double *U1x, double *U1z, double *U1_rft, bac_err *err)
{
    bac_status st = bac_scene_require(scene, BAC_KIND_RODS, "rft", err);
    if (st)
        return st;
    if (K < 1 || !(ratio > 0.0))
        return bac_fail(err, BAC_EINPUT, "rft: need samples >= 1 and a drag ratio > 0, got %d, %g",
                        K, ratio);
    bac_body body;
    if ((st = bac_body_init(&body, scene, err)))
        return st;
    const int N = scene->nrods;
    const double Lc = bac_body_length(&body);
    double *x = malloc(2 * (size_t)N * sizeof *x);
    if (!x) {
        bac_body_free(&body);
        return bac_fail(err, BAC_ENOMEM, "rft: out of memory");
    }
    double *v = x + N;
    double Ub[2] = {0, 0};
    for (int k = 0; k < K; k++) {
        double t = (double)k / K;
        bac_body_rods(&body, t, x, v);
        /* A U1 = -b with A = sum ds D_n, b = sum ds D_n (v_n, 0), D_n the
         * drag tensor par t t^T + perp (I - t t^T) (xi_par = 1). */
        double A[3] = {0, 0, 0}, b[2] = {0, 0}; /* A: xx, xz, zz */
        for (int n = 0; n < N; n++) {
            int lo = n > 0 ? n - 1 : n, hi = n < N - 1 ? n + 1 : n;
            double tx = x[hi] - x[lo], tz = (double)(hi - lo); /* z'_n spacing h = 1 */
            double len = hypot(tx, tz);
            tx /= len;
            tz /= len;
            double ds = 0.0;
            if (n > 0)
                ds += 0.5 * hypot(x[n] - x[n - 1], 1.0);
            if (n < N - 1)
                ds += 0.5 * hypot(x[n + 1] - x[n], 1.0);
            double dxx = tx * tx + ratio * (1 - tx * tx), dxz = (1 - ratio) * tx * tz,
                   dzz = tz * tz + ratio * (1 - tz * tz);
            A[0] += ds * dxx;
            A[1] += ds * dxz;
            A[2] += ds * dzz;
            b[0] += ds * dxx * v[n];
            b[1] += ds * dxz * v[n];
        }
        double det = A[0] * A[2] - A[1] * A[1];
        double ux = -(A[2] * b[0] - A[1] * b[1]) / det;
        double uz = -(-A[1] * b[0] + A[0] * b[1]) / det;
        if (U1x)
            U1x[k] = ux / Lc;
        if (U1z)
            U1z[k] = uz / Lc;
        double th = theta ? theta[k] : 0.0, c = cos(th), s = sin(th);
        Ub[0] += (c * ux + s * uz) / K;
        Ub[1] += (-s * ux + c * uz) / K;
    }
    free(x);
    bac_body_free(&body);
    double ez[2] = {0.0, 1.0};
    if (theta)
        bac_mean_frame(K, theta, 0.0, ez);
    double u = (Ub[0] * ez[0] + Ub[1] * ez[1]) / Lc;
    if (!isfinite(u))
        return bac_fail(err, BAC_ENUM, "rft: non-finite velocity");
    if (U1_rft)
        *U1_rft = u;
    return BAC_OK;
}
