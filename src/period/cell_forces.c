/*
 * cell_forces.c: the forces between cells, see cell_forces.h.
 */
#include "period/cell_forces.h"

#include <math.h>
#include <stdlib.h>

/* The forces between cells from the rods' loads, output units.
 * A free body's loads sum to 0, and S_n is the sum over rods m <= n; a
 * held one's do not (the anchor at rod 1 takes the rest): S_n is then
 * minus the sum over the rods above n, the bottom sum less the total. */
bac_status bac_period_interface_forces(const bac_body *body, int K, const double *loads,
                                       double L, bac_period *out, bac_err *err)
{
    const int N = body->scene.nrods, I = N - 1;
    const bac_constraint *con = bac_body_constraint(body);
    const int held = con && !(con->flags & BAC_CON_FORCE_FREE);
    double *S = malloc(3 * (size_t)K * (size_t)I * sizeof *S);
    if (!S)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for the forces between cells");
    out->S_x = S;
    out->S_z = S + (size_t)K * I;
    out->S_M = S + 2 * (size_t)K * I;
    out->forces = 1;
    double x[1000], sum2 = 0.0;
    for (int k = 0; k < K; k++) {
        const double *ld = loads + 3 * (size_t)N * k;
        bac_body_rods(body, (double)k / K, x, NULL);
        /* the totals a held body's anchor takes (0 and unused when free) */
        double tx = 0.0, tz = 0.0, ta = 0.0;
        for (int n = 0; held && n < N; n++) {
            double z = body->rod_z0 + n, fx = ld[3 * n], fz = ld[3 * n + 1];
            tx += fx;
            tz += fz;
            ta += ld[3 * n + 2] + z * fx - x[n] * fz;
        }
        double sx = 0.0, sz = 0.0, a = 0.0; /* a: sum of T_m + (r_m x F_m)_y */
        for (int n = 0; n < N; n++) {
            double z = body->rod_z0 + n, fx = ld[3 * n], fz = ld[3 * n + 1];
            sx += fx;
            sz += fz;
            a += ld[3 * n + 2] + z * fx - x[n] * fz;
            if (n == N - 1)
                break;
            double bx = held ? sx - tx : sx, bz = held ? sz - tz : sz, ba = held ? a - ta : a;
            /* about the contact point c_n of rods n and n+1: the moment
             * sum (r_m - c_n) x F_m = a - c_n x S_n */
            double cx = 0.5 * (x[n] + x[n + 1]), cz = z + 0.5;
            size_t i = (size_t)k * I + n;
            out->S_x[i] = bx / (L * L);
            out->S_z[i] = bz / (L * L);
            out->S_M[i] = (ba - (cz * bx - cx * bz)) / (L * L * L);
            sum2 += out->S_x[i] * out->S_x[i];
            if (fabs(out->S_x[i]) > out->S_max) {
                out->S_max = fabs(out->S_x[i]);
                out->S_max_interface = n + 1;
                out->t_S_max = (double)k / K;
            }
        }
        if (!held)
            out->S_N_max = fmax(out->S_N_max, hypot(sx, sz) / (L * L));
    }
    out->S_rms = sqrt(sum2 / ((double)K * I));
    return BAC_OK;
}

