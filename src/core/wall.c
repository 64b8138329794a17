/*
 * wall.c: the blob mobility above a no-slip wall (wall.h, docs/model.md section
 * 10) as a mobility kind (mobility.h): pair block, dense 3D and planar
 * assembly, matrix-free product, tracer velocity.
 *
 * One function, wall_blocks(), computes the blocks M_ij for every path (pair,
 * both assemblies, the product), CHUNK pairs at a time, so the paths agree
 * to the last bit. Its callers give it the separations, the effective
 * heights and the damping products b_i b_j. The Swan-Brady coefficients
 * are written without c = z_j'/(z_i' + z_j'): c e_z = (z_j'/a)/R and
 * (1 - c) e_z = (z_i'/a)/R, and every c in A..E comes with an e_z, so a
 * pair costs two square roots and one division (1/r and 1/R from
 * 1/(r R)), no division for c. Its loops have no calls and no branches
 * (selections by ?:; the planar variant is folded in by always_inline),
 * and GCC vectorises them (SSE2). Measured with `bacillaria bench --kernels`
 * (2000 blobs, 2 threads, a shared machine): the 3D assembly took 22-27 ns
 * per pair as a scalar loop, now 9.5-9.9 ns against RPY's 8.9-9.1 (1.05 to
 * 1.1 times RPY's time); planar 7.6-7.7 ns against RPY's 4.65, whose
 * planar loop computes two coefficients where this one computes seven
 * (1.65 times).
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

/* Effective height z' = max(z, a) and damping b = clamp(z/a, 0, 1), as
 * selections (no calls), so that the loops using them vectorise. */
static inline double wall_zeff(const wall_k *k, double z) { return z > k->a ? z : k->a; }

static inline double wall_damp(const wall_k *k, double z)
{
    double q = z * k->ia;
    q = q < 0.0 ? 0.0 : q;
    return q > 1.0 ? 1.0 : q;
}

/* Pairs are computed CHUNK at a time: the caller fills the separations
 * (dx, dy) = (x_i - x_j, y_i - y_j), the effective heights zi, zj and the
 * damping products bb = b_i b_j, and wall_blocks() turns them into the
 * nine entries m[3p + q][t] of each M_ij (p the target's component, q the
 * source's; with planar, a constant at every call, only the x and z ones,
 * for blobs in y = 0) in two loops without calls or branches, which GCC
 * vectorises (-fno-math-errno -fno-trapping-math, as for rpy.c's product):
 * the first the free-space RPY coefficients and the image distance, the
 * second the wall correction and the entries. One loop doing both needed
 * more registers than SSE2 has: split, both assemblies got 1.2x faster.
 *
 * Coincident effective positions (r = 0) get the RPY self mobility; the
 * wall part needs no case of its own there: the pair formula with a blob's
 * own image (e = z, c = 1/2, R = 2H) is the self correction of wall.h. */
#define CHUNK 64

typedef struct {
    double dx[CHUNK], dy[CHUNK], zi[CHUNK], zj[CHUNK], bb[CHUNK]; /* in */
    double c1[CHUNK], c2[CHUNK], iR[CHUNK]; /* between the two loops */
    double m[9][CHUNK];                     /* out */
} wall_chunk;

#if defined(__GNUC__)
#define WALL_INLINE inline __attribute__((always_inline))
#else
#define WALL_INLINE inline
#endif

static WALL_INLINE void wall_blocks(const wall_k *restrict k, int len, int planar,
                                    wall_chunk *restrict c)
{
    const double self = k->self, f8 = k->f8, a2 = k->a2, ia = k->ia, four_a2 = 4.0 * a2,
                 k9 = k->k9, k3 = k->k3;
#pragma omp simd
    for (int t = 0; t < len; t++) {
        double dx = c->dx[t], dy = planar ? 0.0 : c->dy[t], zi = c->zi[t], zj = c->zj[t];
        double bb = c->bb[t];
        /* free-space RPY (rpy.h) at the effective positions */
        double dz = zi - zj, r2 = dx * dx + dy * dy + dz * dz;
        int zero = r2 == 0.0, far = r2 > four_a2;
        double q2 = zero ? 1.0 : r2; /* every branch stays finite */
        /* the image distance R = |x_i - x_j, y_i - y_j, z_i' + z_j'| / a */
        double hi = zi * ia, hj = zj * ia, sx = dx * ia, sy = dy * ia, sz = hi + hj;
        double RR = sqrt(sx * sx + sy * sy + sz * sz), rr = sqrt(q2);
        double inv = 1.0 / (rr * RR); /* one division for 1/r and 1/R */
        double ir = inv * RR, iR = inv * rr, ir2 = ir * ir;
        double fq = a2 * ir2;
        double fc1 = f8 * ir * (1.0 + (2.0 / 3.0) * fq), fc2 = f8 * ir * (1.0 - 2.0 * fq) * ir2;
        double nc1 = self * (1.0 - k9 * rr), nc2 = self * k3 * ir;
        double c1 = far ? fc1 : zero ? self : nc1;
        double c2 = far ? fc2 : zero ? 0.0 : nc2;
        c->c1[t] = bb * c1;
        c->c2[t] = bb * c2;
        c->iR[t] = iR;
    }
#pragma omp simd
    for (int t = 0; t < len; t++) {
        double dx = c->dx[t], dy = planar ? 0.0 : c->dy[t], zi = c->zi[t], zj = c->zj[t];
        double bb = c->bb[t], iR = c->iR[t], dz = zi - zj;
        double hi = zi * ia, hj = zj * ia, sx = dx * ia, sy = dy * ia, sz = hi + hj;
        /* the Swan-Brady correction: A..E of wall.h divided by R, in
         * Horner form in w = 1/R^2; c e_z = hj/R, (1 - c) e_z = hi/R */
        double w = iR * iR;
        double ex = sx * iR, ey = sy * iR, ez = sz * iR, u2 = ez * ez;
        double cj = hj * iR, ci = hi * iR, p = ci * cj;
        double g3 = 1.0 - 5.0 * u2;
        double A = (-0.75 - 1.5 * p) + w * ((-0.5 + 1.5 * u2) + w * (0.5 * g3));
        double B = (-0.75 + 4.5 * p) + w * (1.5 * g3 + w * (-2.5 + 17.5 * u2));
        double C = 1.5 * cj * (1.0 - 6.0 * ci * ez) +
                   ez * w * (-3.0 * g3 + w * (10.0 - 35.0 * u2));
        double D = 1.5 * cj - 5.0 * ez * w * w;
        double E = -3.0 * cj * cj + w * (-3.0 * u2 + w * (-2.0 + 15.0 * u2));
        /* M = bb [c1 I + c2 r r^T + mu_0 (A I + B ee^T + C ez^T + D ze^T + E zz^T)] */
        double s = bb * self * iR, u = c->c2[t], d = c->c1[t] + s * A;
        double sB = s * B, xz = sB * ez + s * C, zx = sB * ez + s * D;
        c->m[0][t] = d + u * dx * dx + sB * ex * ex;
        c->m[2][t] = u * dx * dz + xz * ex;
        c->m[6][t] = u * dz * dx + zx * ex;
        c->m[8][t] = d + u * dz * dz + (sB * ez + s * (C + D)) * ez + s * E;
        if (!planar) { /* folded away: planar is a constant at every call */
            double uxy = u * dx * dy + sB * ex * ey;
            c->m[1][t] = uxy;
            c->m[3][t] = uxy;
            c->m[4][t] = d + u * dy * dy + sB * ey * ey;
            c->m[5][t] = u * dy * dz + xz * ey;
            c->m[7][t] = u * dz * dy + zx * ey;
        }
    }
}

static void wall_pair(const bac_mobility *self, const double ri[3], const double rj[3],
                      double a, double mu, double m[9])
{
    (void)self;
    const wall_k k = wall_constants(a, mu);
    wall_chunk c;
    c.dx[0] = ri[0] - rj[0];
    c.dy[0] = ri[1] - rj[1];
    c.zi[0] = wall_zeff(&k, ri[2]);
    c.zj[0] = wall_zeff(&k, rj[2]);
    c.bb[0] = wall_damp(&k, ri[2]) * wall_damp(&k, rj[2]);
    wall_blocks(&k, 1, 0, &c);
    for (int e = 0; e < 9; e++)
        m[e] = c.m[e][0];
}

/* Column block j of the lower triangle, rows i >= j: ncomp 3 (xyz, rows
 * 3i + p of columns 3j + q) or 2 (x, z of blobs in y = 0, rows 2i + p). */
static void assemble_column(const wall_k *k, long n, long j, const double *pos, int ncomp,
                            double *mat, size_t ld)
{
    wall_chunk c;
    const double xj = pos[3 * j], yj = ncomp == 3 ? pos[3 * j + 1] : 0.0;
    const double zj = wall_zeff(k, pos[3 * j + 2]), bj = wall_damp(k, pos[3 * j + 2]);
    double *col[3];
    for (int q = 0; q < ncomp; q++)
        col[q] = mat + (size_t)(ncomp * j + q) * ld;
    static const int comp3[3] = {0, 1, 2}, comp2[2] = {0, 2};
    const int *comp = ncomp == 3 ? comp3 : comp2;
    for (long i0 = j; i0 < n; i0 += CHUNK) {
        int len = n - i0 < CHUNK ? (int)(n - i0) : CHUNK;
        const double *pi = pos + 3 * i0;
        for (int t = 0; t < len; t++) {
            c.dx[t] = pi[3 * t] - xj;
            c.dy[t] = ncomp == 3 ? pi[3 * t + 1] - yj : 0.0;
            c.zi[t] = wall_zeff(k, pi[3 * t + 2]);
            c.zj[t] = zj;
            c.bb[t] = wall_damp(k, pi[3 * t + 2]) * bj;
        }
        if (ncomp == 3)
            wall_blocks(k, len, 0, &c);
        else
            wall_blocks(k, len, 1, &c);
        for (int q = 0; q < ncomp; q++) {
            const double *mq[3] = {c.m[3 * comp[0] + comp[q]], c.m[3 * comp[1] + comp[q]],
                                   ncomp == 3 ? c.m[3 * comp[2] + comp[q]] : NULL};
            double *out = col[q] + (size_t)ncomp * (size_t)i0;
            int t0 = 0;
            if (i0 == j) { /* the diagonal block: its lower triangle */
                for (int p = q; p < ncomp; p++)
                    out[p] = mq[p][0];
                t0 = 1;
            }
            if (ncomp == 3)
                for (int t = t0; t < len; t++) {
                    out[3 * t] = mq[0][t];
                    out[3 * t + 1] = mq[1][t];
                    out[3 * t + 2] = mq[2][t];
                }
            else
                for (int t = t0; t < len; t++) {
                    out[2 * t] = mq[0][t];
                    out[2 * t + 1] = mq[1][t];
                }
        }
    }
}

static void wall_assemble(const bac_mobility *self, size_t n, const double *pos, double a,
                          double mu, double *mat, size_t ld)
{
    (void)self;
    const wall_k k = wall_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_WALL_PAR_BLOBS)
    for (long j = 0; j < nn; j++)
        assemble_column(&k, nn, j, pos, 3, mat, ld);
}

static void wall_assemble_planar(const bac_mobility *self, size_t n, const double *pos,
                                 double a, double mu, double *mat, size_t ld)
{
    (void)self;
    const wall_k k = wall_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_WALL_PAR_BLOBS)
    for (long j = 0; j < nn; j++)
        assemble_column(&k, nn, j, pos, 2, mat, ld);
}

/* Q = M P for ncol of ld interleaved vectors, ncomp 3 (xyz) or 2 (x, z of
 * blobs taken in y = 0): for each target blob, the blocks of CHUNK sources
 * at a time, then applied to every vector. */
static void wall_apply(const bac_mobility *self, size_t n, const double *pos, double a,
                       double mu, int ncomp, int ncol, const double *P, double *Q, size_t ld)
{
    (void)self;
    const wall_k kk = wall_constants(a, mu);
    long nn = (long)n;
    const int planar = ncomp == 2;
#pragma omp parallel for schedule(static) if (n >= BAC_WALL_APPLY_PAR_BLOBS)
    for (long i = 0; i < nn; i++) {
        const wall_k k = kk; /* a local of the loop: kept in registers */
        wall_chunk c;
        double *restrict qx = Q + (size_t)(ncomp * i) * ld;
        double *restrict qy = planar ? NULL : qx + ld;
        double *restrict qz = qx + (size_t)(ncomp - 1) * ld;
        for (int v = 0; v < ncol; v++) {
            qx[v] = qz[v] = 0.0;
            if (!planar)
                qy[v] = 0.0;
        }
        const double xi = pos[3 * i], yi = planar ? 0.0 : pos[3 * i + 1];
        const double zi = wall_zeff(&k, pos[3 * i + 2]), bi = wall_damp(&k, pos[3 * i + 2]);
        for (long j0 = 0; j0 < nn; j0 += CHUNK) {
            int len = nn - j0 < CHUNK ? (int)(nn - j0) : CHUNK;
            const double *pj = pos + 3 * j0;
            for (int t = 0; t < len; t++) {
                c.dx[t] = xi - pj[3 * t];
                c.dy[t] = planar ? 0.0 : yi - pj[3 * t + 1];
                c.zi[t] = zi;
                c.zj[t] = wall_zeff(&k, pj[3 * t + 2]);
                c.bb[t] = bi * wall_damp(&k, pj[3 * t + 2]);
            }
            if (planar)
                wall_blocks(&k, len, 1, &c);
            else
                wall_blocks(&k, len, 0, &c);
            for (int t = 0; t < len; t++) {
                const double *px = P + (size_t)(ncomp * (j0 + t)) * ld;
                const double *pz = px + (size_t)(ncomp - 1) * ld;
                if (planar) {
                    double mxx = c.m[0][t], mxz = c.m[2][t], mzx = c.m[6][t], mzz = c.m[8][t];
#pragma omp simd
                    for (int v = 0; v < ncol; v++) {
                        qx[v] += mxx * px[v] + mxz * pz[v];
                        qz[v] += mzx * px[v] + mzz * pz[v];
                    }
                } else {
                    const double *py = px + ld;
                    double m0 = c.m[0][t], m1 = c.m[1][t], m2 = c.m[2][t], m3 = c.m[3][t],
                           m4 = c.m[4][t], m5 = c.m[5][t], m6 = c.m[6][t], m7 = c.m[7][t],
                           m8 = c.m[8][t];
#pragma omp simd
                    for (int v = 0; v < ncol; v++) {
                        qx[v] += m0 * px[v] + m1 * py[v] + m2 * pz[v];
                        qy[v] += m3 * px[v] + m4 * py[v] + m5 * pz[v];
                        qz[v] += m6 * px[v] + m7 * py[v] + m8 * pz[v];
                    }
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
        double s = wall_zeff(&k, pos[3 * j + 2]), b = wall_damp(&k, pos[3 * j + 2]);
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
    .flags = BAC_MOB_KEEPS_PLANE_Y0 | BAC_MOB_MATRIX_FREE | BAC_MOB_HALF_SPACE,
    .pair = wall_pair,
    .assemble = wall_assemble,
    .assemble_planar = wall_assemble_planar,
    .apply = wall_apply,
    .velocity = wall_velocity,
};
