/*
 * wall.c: the blob mobility above a no-slip wall (wall.h, MODEL.md section
 * 10) as a mobility kind (mobility.h): pair block, dense 3D and planar
 * assembly, matrix-free product, tracer velocity.
 *
 * One block function, wall_block(), computes M_ij for every path (pair,
 * both assemblies, the product), so they agree to the last bit. It takes
 * the effective heights and the damping product b_i b_j, which the callers
 * compute per blob (wall_blob). The Swan-Brady coefficients are written
 * without c = z_j'/(z_i' + z_j'): c e_z = (z_j'/a)/R and (1 - c) e_z =
 * (z_i'/a)/R, and every c in A..E comes with an e_z, so a pair costs two
 * square roots and two divisions (the free-space part and the image), no
 * third for c.
 *
 * Threads: the assemblies parallelise over columns with OpenMP from
 * BAC_WALL_PAR_BLOBS blobs and the product over target blobs from
 * BAC_WALL_APPLY_PAR_BLOBS, the thresholds rpy.c measured for the same
 * loops. Called from inside a parallel region they run on the calling
 * thread. Nothing allocates or prints.
 */
#include "core/wall.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

#define BAC_WALL_PAR_BLOBS 1024
#define BAC_WALL_APPLY_PAR_BLOBS 256

/* Constants of the kernel for one radius and viscosity. */
typedef struct {
    double self;     /* mu_0 = 1/(6 pi mu a) */
    double f8;       /* 1/(8 pi mu) */
    double a, ia, a2, two_a;
    double k9, k3;   /* 9/(32 a), 3/(32 a) */
} wall_k;

static wall_k wall_constants(double a, double mu)
{
    wall_k k = {.self = 1.0 / (6.0 * PI * mu * a), .f8 = 1.0 / (8.0 * PI * mu), .a = a,
                .ia = 1.0 / a, .a2 = a * a, .two_a = 2.0 * a, .k9 = 9.0 / (32.0 * a),
                .k3 = 3.0 / (32.0 * a)};
    return k;
}

/* Effective height z' = max(z, a) and damping b = clamp(z/a, 0, 1). */
static inline void wall_blob(const wall_k *k, double z, double *ze, double *b)
{
    *ze = z > k->a ? z : k->a;
    double q = z * k->ia;
    *b = q < 0.0 ? 0.0 : q > 1.0 ? 1.0 : q;
}

/* M_ij (row-major, m[3p + q]) for target i and source j at horizontal
 * separation (dx, dy) = (x_i - x_j, y_i - y_j), effective heights zi, zj,
 * damping product bb = b_i b_j. Coincident effective positions get the
 * self mobility and the self wall correction. */
static inline void wall_block(const wall_k *k, double dx, double dy, double zi, double zj,
                              double bb, double m[9])
{
    double dz = zi - zj, r2 = dx * dx + dy * dy + dz * dz;
    double r[3] = {dx, dy, dz};
    if (r2 == 0.0) {
        double ih = k->a / zi, ih2 = ih * ih, ih3 = ih2 * ih, ih5 = ih3 * ih2;
        double par = k->self * (1.0 - (9.0 * ih - 2.0 * ih3 + ih5) / 16.0);
        double nor = k->self * (1.0 - (9.0 * ih - 4.0 * ih3 + ih5) / 8.0);
        m[0] = bb * par;
        m[4] = bb * par;
        m[8] = bb * nor;
        m[1] = m[2] = m[3] = m[5] = m[6] = m[7] = 0.0;
        return;
    }
    /* free-space RPY at the effective positions (rpy.h) */
    double c1, c2, rr = sqrt(r2);
    if (rr > k->two_a) {
        double f = k->f8 / rr, q = k->a2 / r2;
        c1 = f * (1.0 + 2.0 * q / 3.0);
        c2 = f * (1.0 - 2.0 * q) / r2;
    } else {
        c1 = k->self * (1.0 - k->k9 * rr);
        c2 = k->self * k->k3 / rr;
    }
    /* the Swan-Brady correction, R in units of a */
    double hi = zi * k->ia, hj = zj * k->ia;
    double ex = dx * k->ia, ey = dy * k->ia, sz = hi + hj;
    double R2 = ex * ex + ey * ey + sz * sz;
    double iR = 1.0 / sqrt(R2), iR2 = iR * iR, iR3 = iR2 * iR, iR5 = iR3 * iR2;
    ex *= iR;
    ey *= iR;
    double ez = sz * iR, ez2 = ez * ez;
    double cj = hj * iR, ci = hi * iR, p = ci * cj; /* c e_z, (1-c) e_z, c(1-c) e_z^2 */
    double A = -0.25 * (3.0 * (1.0 + 2.0 * p) * iR + 2.0 * (1.0 - 3.0 * ez2) * iR3 -
                        2.0 * (1.0 - 5.0 * ez2) * iR5);
    double B = -0.25 * (3.0 * (1.0 - 6.0 * p) * iR - 6.0 * (1.0 - 5.0 * ez2) * iR3 +
                        10.0 * (1.0 - 7.0 * ez2) * iR5);
    double C = 0.5 * (3.0 * cj * (1.0 - 6.0 * ci * ez) * iR +
                      ez * (-6.0 * (1.0 - 5.0 * ez2) * iR3 + 10.0 * (2.0 - 7.0 * ez2) * iR5));
    double D = 0.5 * (3.0 * cj * iR - 10.0 * ez * iR5);
    double E = -(3.0 * cj * cj * iR + 3.0 * ez2 * iR3 + (2.0 - 15.0 * ez2) * iR5);
    double e[3] = {ex, ey, ez};
    double s = bb * k->self, t = bb * c2;
    double u1 = bb * c1 + s * A;
    for (int pp = 0; pp < 3; pp++)
        for (int q = 0; q < 3; q++) {
            double w = B * e[pp] * e[q];
            if (q == 2)
                w += C * e[pp];
            if (pp == 2)
                w += D * e[q];
            m[3 * pp + q] = (pp == q ? u1 : 0.0) + t * r[pp] * r[q] + s * w;
        }
    m[8] += s * E;
}

static void wall_pair(const bac_mobility *self, const double ri[3], const double rj[3],
                      double a, double mu, double m[9])
{
    (void)self;
    const wall_k k = wall_constants(a, mu);
    double zi, zj, bi, bj;
    wall_blob(&k, ri[2], &zi, &bi);
    wall_blob(&k, rj[2], &zj, &bj);
    wall_block(&k, ri[0] - rj[0], ri[1] - rj[1], zi, zj, bi * bj, m);
}

static void wall_assemble(const bac_mobility *self, size_t n, const double *pos, double a,
                          double mu, double *mat, size_t ld)
{
    (void)self;
    const wall_k kk = wall_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_WALL_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const wall_k k = kk; /* a local of the loop: kept in registers */
        const double *rj = pos + 3 * j;
        double zj, bj;
        wall_blob(&k, rj[2], &zj, &bj);
        double *c0 = mat + (size_t)(3 * j) * ld, *c1 = c0 + ld, *c2 = c1 + ld;
        for (long i = j; i < nn; i++) {
            const double *ri = pos + 3 * i;
            double zi, bi, m[9];
            wall_blob(&k, ri[2], &zi, &bi);
            wall_block(&k, ri[0] - rj[0], ri[1] - rj[1], zi, zj, bi * bj, m);
            size_t r = 3 * (size_t)i;
            c0[r] = m[0];
            c0[r + 1] = m[3];
            c0[r + 2] = m[6];
            if (i > j)
                c1[r] = m[1]; /* the upper triangle of the diagonal block is left */
            c1[r + 1] = m[4];
            c1[r + 2] = m[7];
            if (i > j) {
                c2[r] = m[2];
                c2[r + 1] = m[5];
            }
            c2[r + 2] = m[8];
        }
    }
}

static void wall_assemble_planar(const bac_mobility *self, size_t n, const double *pos,
                                 double a, double mu, double *mat, size_t ld)
{
    (void)self;
    const wall_k kk = wall_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_WALL_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const wall_k k = kk;
        double xj = pos[3 * j], zj, bj;
        wall_blob(&k, pos[3 * j + 2], &zj, &bj);
        double *colx = mat + (size_t)(2 * j) * ld, *colz = colx + ld;
        for (long i = j; i < nn; i++) {
            double zi, bi, m[9];
            wall_blob(&k, pos[3 * i + 2], &zi, &bi);
            wall_block(&k, pos[3 * i] - xj, 0.0, zi, zj, bi * bj, m);
            colx[2 * i] = m[0];
            colx[2 * i + 1] = m[6];
            if (i > j)
                colz[2 * i] = m[2];
            colz[2 * i + 1] = m[8];
        }
    }
}

/* Q = M P for ncol of ld interleaved vectors, ncomp 3 (xyz) or 2 (x, z of
 * blobs taken in y = 0), from the blocks. */
static void wall_apply(const bac_mobility *self, size_t n, const double *pos, double a,
                       double mu, int ncomp, int ncol, const double *P, double *Q, size_t ld)
{
    (void)self;
    const wall_k kk = wall_constants(a, mu);
    long nn = (long)n;
    int planar = ncomp == 2;
#pragma omp parallel for schedule(static) if (n >= BAC_WALL_APPLY_PAR_BLOBS)
    for (long i = 0; i < nn; i++) {
        const wall_k k = kk;
        double *q0 = Q + (size_t)(ncomp * i) * ld;
        for (int p = 0; p < ncomp; p++)
            for (int c = 0; c < ncol; c++)
                q0[(size_t)p * ld + (size_t)c] = 0.0;
        double zi, bi;
        wall_blob(&k, pos[3 * i + 2], &zi, &bi);
        for (long j = 0; j < nn; j++) {
            double zj, bj, m[9];
            wall_blob(&k, pos[3 * j + 2], &zj, &bj);
            double dy = planar ? 0.0 : pos[3 * i + 1] - pos[3 * j + 1];
            wall_block(&k, pos[3 * i] - pos[3 * j], dy, zi, zj, bi * bj, m);
            const double *p0 = P + (size_t)(ncomp * j) * ld;
            if (planar) {
                const double *px = p0, *pz = p0 + ld;
                double *qx = q0, *qz = q0 + ld;
                for (int c = 0; c < ncol; c++) {
                    qx[c] += m[0] * px[c] + m[2] * pz[c];
                    qz[c] += m[6] * px[c] + m[8] * pz[c];
                }
            } else {
                const double *px = p0, *py = p0 + ld, *pz = py + ld;
                double *qx = q0, *qy = q0 + ld, *qz = qy + ld;
                for (int c = 0; c < ncol; c++) {
                    qx[c] += m[0] * px[c] + m[1] * py[c] + m[2] * pz[c];
                    qy[c] += m[3] * px[c] + m[4] * py[c] + m[5] * pz[c];
                    qz[c] += m[6] * px[c] + m[7] * py[c] + m[8] * pz[c];
                }
            }
        }
    }
}

/* The tracer velocity (wall.h): free-space blob-point RPY from each source
 * at its effective position with the damped force, minus Blake's image of
 * the regularised source. */
static void wall_velocity(const bac_mobility *self, size_t n, const double *pos,
                          const double *lambda, double a, double mu, const double x[3],
                          double u[3])
{
    (void)self;
    const wall_k k = wall_constants(a, mu);
    const double h = x[2], two_a2_3 = 2.0 * k.a2 / 3.0;
    double u0 = 0.0, u1 = 0.0, u2 = 0.0;
    for (size_t j = 0; j < n; j++) {
        double s, b;
        wall_blob(&k, pos[3 * j + 2], &s, &b);
        double l0 = b * lambda[3 * j], l1 = b * lambda[3 * j + 1], l2 = b * lambda[3 * j + 2];
        double d0 = x[0] - pos[3 * j], d1 = x[1] - pos[3 * j + 1], d2 = h - s;
        /* free space: rpy.h's blob-point formula */
        double r2 = d0 * d0 + d1 * d1 + d2 * d2, c1, c2;
        if (r2 < k.a2) {
            c1 = k.self;
            c2 = 0.0;
        } else {
            double f = k.f8 / sqrt(r2), q = k.a2 / r2;
            c1 = f * (1.0 + q / 3.0);
            c2 = f * (1.0 - q) / r2;
        }
        double dl = c2 * (d0 * l0 + d1 * l1 + d2 * l2);
        double v0 = c1 * l0 + dl * d0, v1 = c1 * l1 + dl * d1, v2 = c1 * l2 + dl * d2;
        /* the image: R from the image point (x_j, y_j, -s), l = J lambda */
        double R0 = d0, R1 = d1, Rz = h + s;
        double R2 = R0 * R0 + R1 * R1 + Rz * Rz;
        double iR = 1.0 / sqrt(R2), iR2 = iR * iR, iR3 = iR2 * iR, iR5 = iR3 * iR2,
               iR7 = iR5 * iR2;
        double m0 = l0, m1 = l1, m2 = -l2; /* J lambda */
        double Rl = R0 * m0 + R1 * m1 + Rz * m2;
        double q = k.a2 * iR2;
        /* S l */
        double sa = (1.0 + q / 3.0) * iR, sb = (1.0 - q) * iR3 * Rl;
        double w0 = sa * m0 + sb * R0, w1 = sa * m1 + sb * R1, w2 = sa * m2 + sb * Rz;
        /* T l */
        double hs = h * s;
        double ta = 2.0 * hs * iR3, tb = 2.0 * (-h * m2 * iR3 - 3.0 * hs * Rl * iR5);
        w0 += ta * m0 + tb * R0;
        w1 += ta * m1 + tb * R1;
        w2 += ta * m2 + tb * Rz + 2.0 * (-m2 * iR - s * Rl * iR3);
        /* (2a^2/3) U l */
        double ua = -3.0 * h * Rz * iR5, ub = -3.0 * h * m2 * iR5 + 15.0 * h * Rz * Rl * iR7;
        double uz = -m2 * iR3 + 3.0 * Rz * Rl * iR5 - 3.0 * h * Rl * iR5;
        w0 += two_a2_3 * (ua * m0 + ub * R0);
        w1 += two_a2_3 * (ua * m1 + ub * R1);
        w2 += two_a2_3 * (ua * m2 + ub * Rz + uz);
        u0 += v0 - k.f8 * w0;
        u1 += v1 - k.f8 * w1;
        u2 += v2 - k.f8 * w2;
    }
    u[0] = u0;
    u[1] = u1;
    u[2] = u2;
}

const bac_mobility bac_mobility_wall = {
    .name = "wall",
    .help = "RPY above a no-slip wall at z = 0 (Swan-Brady), damped below z = a",
    .flags = BAC_MOB_KEEPS_PLANE_Y0 | BAC_MOB_MATRIX_FREE,
    .pair = wall_pair,
    .assemble = wall_assemble,
    .assemble_planar = wall_assemble_planar,
    .apply = wall_apply,
    .velocity = wall_velocity,
};
