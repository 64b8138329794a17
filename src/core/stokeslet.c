/*
 * stokeslet.c: the singular Stokeslet as a mobility kind (mobility.h), there
 * to show what happens without regularisation (docs/model.md section 2, the
 * stability study of `bacillaria bench --stability`).
 *
 * Pair block: the Oseen tensor (I + rr)/(8 pi mu r) between distinct blobs
 * (r = r_i - r_j, rr = r r^T / r^2), the RPY self term I/(6 pi mu a) on the
 * diagonal and for coincident blobs. The matrix loses positive definiteness
 * once blobs come closer than about 2a, and Cholesky then fails; so no
 * BAC_MOB_ALWAYS_SPD, and no matrix-free product (the iterative solver
 * refuses the kernel). Dense assembly: the generic one from the pair block
 * (mobility.c). The block's off-diagonal entries are computed as
 * c2 r_p r_q with p < q and mirrored, so the planar matrix is bitwise the
 * one this program always assembled.
 *
 * Tracer velocity: the Oseen tensor of each blob's point force, capped at the
 * self mobility I/(6 pi mu a) inside the blob (d < a) so it stays finite.
 * Nothing allocates or prints.
 */
#include <math.h>

#include "core/mobility.h"

static const double PI = 3.14159265358979323846;

static void stokeslet_pair(const bac_mobility *self, const double ri[3], const double rj[3],
                           double a, double mu, double m[9])
{
    (void)self;
    double r[3] = {ri[0] - rj[0], ri[1] - rj[1], ri[2] - rj[2]};
    double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2], c1, c2;
    if (r2 == 0.0) {
        c1 = 1.0 / (6.0 * PI * mu * a);
        c2 = 0.0;
    } else {
        double rr = sqrt(r2), f = 1.0 / (8.0 * PI * mu * rr);
        c1 = f;
        c2 = f / r2;
    }
    for (int p = 0; p < 3; p++)
        for (int q = p; q < 3; q++)
            m[3 * p + q] = m[3 * q + p] = (p == q ? c1 : 0.0) + c2 * r[p] * r[q];
}

static void stokeslet_velocity(const bac_mobility *self, size_t n, const double *pos,
                               const double *lambda, double a, double mu, const double x[3],
                               double u[3])
{
    (void)self;
    double u0 = 0.0, u1 = 0.0, u2 = 0.0;
    for (size_t j = 0; j < n; j++) {
        double d0 = x[0] - pos[3 * j], d1 = x[1] - pos[3 * j + 1], d2 = x[2] - pos[3 * j + 2];
        const double *l = lambda + 3 * j;
        double r2 = d0 * d0 + d1 * d1 + d2 * d2, c1, c2;
        if (r2 < a * a) {
            c1 = 1.0 / (6.0 * PI * mu * a);
            c2 = 0.0;
        } else {
            c1 = 1.0 / (8.0 * PI * mu * sqrt(r2));
            c2 = c1 / r2;
        }
        double dl = c2 * (d0 * l[0] + d1 * l[1] + d2 * l[2]);
        u0 += c1 * l[0] + dl * d0;
        u1 += c1 * l[1] + dl * d1;
        u2 += c1 * l[2] + dl * d2;
    }
    u[0] = u0;
    u[1] = u1;
    u[2] = u2;
}

const bac_mobility bac_mobility_stokeslet = {
    .name = "stokeslet",
    .help = "singular Oseen tensor, unregularised: not positive definite for close blobs",
    .flags = BAC_MOB_TRANSLATION_INVARIANT | BAC_MOB_KEEPS_PLANE_Y0,
    .pair = stokeslet_pair,
    .assemble = bac_mobility_assemble_pairs,
    .assemble_planar = bac_mobility_assemble_planar_pairs,
    .apply = NULL,
    .velocity = stokeslet_velocity,
};
