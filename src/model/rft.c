/*
 * rft.c: resistive force theory for subproblem 1, see rft.h.
 */
#include "model/rft.h"

#include <math.h>
#include <stdlib.h>

#include "model/colony.h"

bac_status bac_rft_u1(const bac_scene *scene, int K, double ratio, const double *theta,
                      double *U1x, double *U1z, double *U1_rft, bac_err *err)
{
    bac_status st = bac_scene_require_colony(scene, "rft", err);
    if (st)
        return st;
    bac_colony col;
    if ((st = bac_colony_init(&col, scene, err)))
        return st;
    if (K < 1 || !(ratio > 0.0))
        return bac_fail(err, BAC_EINPUT, "rft: need samples >= 1 and a drag ratio > 0, got %d, %g",
                        K, ratio);
    int N = scene->nrods;
    double *x = malloc(2 * (size_t)N * sizeof *x);
    if (!x)
        return bac_fail(err, BAC_ENOMEM, "rft: out of memory");
    double *v = x + N;
    double ez[2] = {0, 0}, Ub[2] = {0, 0};
    for (int k = 0; k < K; k++) {
        double t = (double)k / K;
        bac_colony_rods(&col, t, x, v);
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
            U1x[k] = ux / N;
        if (U1z)
            U1z[k] = uz / N;
        double th = theta ? theta[k] : 0.0, c = cos(th), s = sin(th);
        Ub[0] += (c * ux + s * uz) / K;
        Ub[1] += (-s * ux + c * uz) / K;
        ez[0] += s / K;
        ez[1] += c / K;
    }
    free(x);
    double nz = hypot(ez[0], ez[1]);
    double u = (Ub[0] * ez[0] + Ub[1] * ez[1]) / nz / N;
    if (!isfinite(u))
        return bac_fail(err, BAC_ENUM, "rft: non-finite velocity");
    if (U1_rft)
        *U1_rft = u;
    return BAC_OK;
}
