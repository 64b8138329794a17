/*
 * track.c: measured motion against the prediction, see track.h.
 */
#include "period/track.h"

#include <math.h>
#include <string.h>

#include "period/instant.h"

/* f at time s by linear interpolation of the rows (t[0] <= s <= t[n-1]). */
static double lerp(int n, const double *t, const double *f, double s)
{
    int j = 0;
    while (j + 2 < n && t[j + 1] < s)
        j++;
    double w = (s - t[j]) / (t[j + 1] - t[j]);
    return f[j] + w * (f[j + 1] - f[j]);
}

bac_status bac_track_compare(const bac_period *p, int n, const double *t, const double *x,
                             const double *z, const double *theta, bac_track_result *out,
                             bac_err *err)
{
    memset(out, 0, sizeof *out);
    if (n < 2)
        return bac_fail(err, BAC_EINPUT, "track: %d rows, need at least 2", n);
    long k0 = (long)ceil(t[0] - 1e-12), k1 = (long)floor(t[n - 1] + 1e-12);
    if (k1 - k0 < 1)
        return bac_fail(err, BAC_EINPUT,
                        "track: the data span t = %g .. %g T, no whole period [k, k + 1]", t[0],
                        t[n - 1]);
    double sx = 0.0, sz = 0.0, st = 0.0;
    for (long k = k0; k < k1; k++) {
        double a = (double)k, b = a + 1.0;
        double th = lerp(n, t, theta, a);
        double dx = lerp(n, t, x, b) - lerp(n, t, x, a), dz = lerp(n, t, z, b) - lerp(n, t, z, a);
        double c = cos(th), s = sin(th);
        /* R(th)^T on (x, z): the inverse of (c x + s z, -s x + c z) */
        sx += c * dx - s * dz;
        sz += s * dx + c * dz;
        st += lerp(n, t, theta, b) - th;
    }
    int m = (int)(k1 - k0);
    out->periods = m;
    out->d_measured[0] = sx / m;
    out->d_measured[1] = sz / m;
    out->dtheta_measured = st / m;
    bac_instant_com(p, 1.0, &out->d_predicted[0], &out->d_predicted[1]);
    out->d_error = hypot(out->d_predicted[0] - out->d_measured[0],
                         out->d_predicted[1] - out->d_measured[1]);
    out->dtheta_error = p->dtheta - out->dtheta_measured;
    return BAC_OK;
}
