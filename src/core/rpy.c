/*
 * rpy.c: the Rotne-Prager-Yamakawa kernel (rpy.h, docs/model.md section 2) as a
 * mobility kind (mobility.h): pair block, dense 3D and planar assembly,
 * matrix-free product, tracer velocity. Every RPY formula of the program is
 * in this file and nowhere else.
 *
 * The blob-blob formula (block = c1 I + c2 r r^T) is written once, in
 * rpy_coeffs(). It is evaluated in one of three floating-point orders,
 * chosen by a constant at each call site (the compiler folds the choice
 * away), because every path keeps the last bits that tests/test_golden.c
 * recorded: the layout calibration's root finder and CG's stopping test
 * turn a one-ulp change of the kernel into 1e-11 .. 1e-9 changes of printed
 * numbers (measured while writing this: 199 mismatches when the planar
 * assembly took the product's order, 28 when the 3D assembly took the
 * planar one, the CG scene's iteration counts when the product took the
 * planar one). The orders agree to a few ulp (tests/test_mobility.c):
 *   RPY_DIRECT  the 3D assembly and the pair block: 1/(8 pi mu r),
 *               divisions, and branches (that loop does not vectorise, so
 *               only the branch taken is computed);
 *   RPY_SCALED  the planar assembly: (1/(8 pi mu)) / r, both branches
 *               computed and one selected with ?: (blends, no jumps:
 *               measured 4x faster than a loop calling a coefficient
 *               function);
 *   RPY_RECIP   the matrix-free product: one reciprocal 1/r, then only
 *               multiplications, selected by arithmetic so that the chunk
 *               loop vectorises (GCC needs -fno-math-errno
 *               -fno-trapping-math, which the Makefile gives: measured 1.4x
 *               faster solves at 510 blobs).
 * Re-recording the golden numbers would let the three collapse into one.
 *
 * Threads: the assemblies parallelise over columns with OpenMP only for
 * n >= BAC_RPY_PAR_BLOBS: below that the assembly is under a millisecond,
 * and waking OpenMP threads that then spin while OpenBLAS's own threads
 * factorise cost more than it saved (measured: 11 ms instead of 2 ms a
 * sample at 272 blobs). The product parallelises over target blobs from
 * BAC_RPY_APPLY_PAR_BLOBS (at 272 blobs two threads already solve CG 1.8x
 * faster, 44 -> 25 ms). Called from inside a parallel region the loops run
 * on the calling thread, with bitwise the same result. Nothing allocates or
 * prints.
 */
#include "core/rpy.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

#define BAC_RPY_PAR_BLOBS 1024
#define BAC_RPY_APPLY_PAR_BLOBS 256

/* Constants of the kernel for one radius and viscosity. */
typedef struct {
    double self;          /* 1/(6 pi mu a): the self mobility */
    double f8, c8;        /* 1/(8 pi mu) and 8 pi mu */
    double a2, two_a, four_a2, a32;
    double k9, k3;        /* 9/(32 a), 3/(32 a) */
} rpy_k;

static rpy_k rpy_constants(double a, double mu)
{
    rpy_k k = {.self = 1.0 / (6.0 * PI * mu * a), .f8 = 1.0 / (8.0 * PI * mu),
               .c8 = 8.0 * PI * mu, .a2 = a * a, .two_a = 2.0 * a, .four_a2 = 4.0 * a * a,
               .a32 = 32.0 * a, .k9 = 9.0 / (32.0 * a), .k3 = 3.0 / (32.0 * a)};
    return k;
}

enum { RPY_DIRECT, RPY_SCALED, RPY_RECIP };

/* c1, c2 of the block c1 I + c2 r r^T for the squared separation r2:
 *   r2 = 0 : c1 = 1/(6 pi mu a), c2 = 0                 (self)
 *   r > 2a : c1 = (1 + 2a^2/(3r^2))/(8 pi mu r),  c2 = (1 - 2a^2/r^2)/(8 pi mu r^3)
 *   r <= 2a: c1 = (1 - 9r/(32a))/(6 pi mu a),     c2 = 3/(32 a r)/(6 pi mu a)
 * in the floating-point order `order` (a constant at every call). */
static inline void rpy_coeffs(const rpy_k *k, int order, double r2, double *c1, double *c2)
{
    if (order == RPY_DIRECT) {
        /* The order of the 3D assembly, which never vectorised: branches,
         * so that only the branch taken is computed. */
        if (r2 == 0.0) {
            *c1 = k->self;
            *c2 = 0.0;
            return;
        }
        double r = sqrt(r2);
        if (r > k->two_a) {
            double f = 1.0 / (k->c8 * r), q = k->a2 / r2;
            *c1 = f * (1.0 + 2.0 * q / 3.0);
            *c2 = f * (1.0 - 2.0 * q) / r2;
        } else {
            *c1 = k->self * (1.0 - 9.0 * r / k->a32);
            *c2 = k->self * 3.0 / (k->a32 * r);
        }
        return;
    }
    if (order == RPY_SCALED) {
        /* Selections by ?:, which the compiler turns into blends; r2 = 0
         * falls in the near branch, which gives the self term there. */
        double r = sqrt(r2);
        double rs = r2 > 0.0 ? r : 1.0, r2s = r2 > 0.0 ? r2 : 1.0;
        double f = k->f8 / rs, q = k->a2 / r2s;
        double fc1 = f * (1.0 + 2.0 * q / 3.0), fc2 = f * (1.0 - 2.0 * q) / r2s;
        double nc1 = k->self * (1.0 - k->k9 * r), nc2 = r2 > 0.0 ? k->self * k->k3 / rs : 0.0;
        int far = r > k->two_a;
        *c1 = far ? fc1 : nc1;
        *c2 = far ? fc2 : nc2;
        return;
    }
    double q2 = r2 + (double)(r2 == 0.0); /* r2 = 0 -> 1: every branch stays finite */
    double r = sqrt(q2), is_zero = (double)(r2 == 0.0);
    double ir = 1.0 / r, ir2 = ir * ir;
    double f = k->f8 * ir, q = k->a2 * ir2;
    double fc1 = f * (1.0 + (2.0 / 3.0) * q), fc2 = f * (1.0 - 2.0 * q) * ir2;
    double nc1 = k->self * (1.0 - k->k9 * r), nc2 = k->self * k->k3 * ir;
    /* selections as arithmetic (exact: the unselected terms are finite and
     * multiplied by 0); branches would stop vectorisation */
    double is_far = (double)(r2 > k->four_a2), not_far = 1.0 - is_far;
    double near = not_far * (1.0 - is_zero);
    *c1 = is_far * fc1 + near * nc1 + not_far * is_zero * k->self;
    *c2 = is_far * fc2 + near * nc2;
}

static void rpy_pair(const bac_mobility *self, const double ri[3], const double rj[3],
                     double a, double mu, double m[9])
{
    (void)self;
    const rpy_k k = rpy_constants(a, mu);
    double r[3] = {ri[0] - rj[0], ri[1] - rj[1], ri[2] - rj[2]}, c1, c2;
    rpy_coeffs(&k, RPY_DIRECT, r[0] * r[0] + r[1] * r[1] + r[2] * r[2], &c1, &c2);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[3 * i + j] = (i == j ? c1 : 0.0) + c2 * r[i] * r[j];
}

static void rpy_assemble(const bac_mobility *self, size_t n, const double *pos, double a,
                         double mu, double *mat, size_t ld)
{
    (void)self;
    const rpy_k kk = rpy_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_RPY_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const rpy_k k = kk; /* a local of the loop: kept in registers */
        const double *rj = pos + 3 * j;
        for (long i = j; i < nn; i++) {
            const double *ri = pos + 3 * i;
            double r[3] = {ri[0] - rj[0], ri[1] - rj[1], ri[2] - rj[2]};
            double c1, c2;
            rpy_coeffs(&k, RPY_DIRECT, r[0] * r[0] + r[1] * r[1] + r[2] * r[2], &c1, &c2);
            for (int q = 0; q < 3; q++) {
                double *col = mat + (size_t)(3 * j + q) * ld + 3 * (size_t)i;
                for (int p = 0; p < 3; p++) {
                    if (i == j && p < q)
                        continue; /* upper triangle of the diagonal block */
                    col[p] = (p == q ? c1 : 0.0) + c2 * r[p] * r[q];
                }
            }
        }
    }
}

/* The planar assembly written for the vectoriser: no call and no branch in
 * the inner loop (measured 4x faster than a loop calling a coefficient
 * function). */
static void rpy_assemble_planar(const bac_mobility *self, size_t n, const double *pos,
                                double a, double mu, double *mat, size_t ld)
{
    (void)self;
    const rpy_k kk = rpy_constants(a, mu);
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_RPY_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const rpy_k k = kk; /* a local of the loop: kept in registers */
        const double xj = pos[3 * j], zj = pos[3 * j + 2];
        double *restrict colx = mat + (size_t)(2 * j) * ld;
        double *restrict colz = colx + ld;
        colx[2 * j] = k.self;
        colx[2 * j + 1] = 0.0;
        colz[2 * j + 1] = k.self;
        for (long i = j + 1; i < nn; i++) {
            double rx = pos[3 * i] - xj, rz = pos[3 * i + 2] - zj, c1, c2;
            rpy_coeffs(&k, RPY_SCALED, rx * rx + rz * rz, &c1, &c2);
            double xz = c2 * rx * rz;
            colx[2 * i] = c1 + c2 * rx * rx;
            colx[2 * i + 1] = xz;
            colz[2 * i] = xz;
            colz[2 * i + 1] = c1 + c2 * rz * rz;
        }
    }
}

/* The product takes source blobs CHUNK at a time: a first loop turns
 * separations into c1, c2 (several pairs per instruction), a second applies
 * them to every vector. Without vectorisation the chunking still saves 10%.
 * The pair i == i (and coincident distinct blobs) gets the self mobility. */
#define CHUNK 64

/* Q = M P on ncol of ld interleaved vectors, planar. */
static void apply_planar(const rpy_k *kk, size_t n, const double *pos, size_t ld, int ncol,
                         const double *restrict P, double *restrict Q)
{
    long nn = (long)n;
#pragma omp parallel for schedule(static) if (n >= BAC_RPY_APPLY_PAR_BLOBS)
    for (long i = 0; i < nn; i++) {
        const rpy_k k = *kk; /* a local of the loop: kept in registers */
        double *restrict qx = Q + (size_t)(2 * i) * ld, *restrict qz = qx + ld;
        for (int c = 0; c < ncol; c++)
            qx[c] = qz[c] = 0.0;
        double xi = pos[3 * i], zi = pos[3 * i + 2];
        double rx[CHUNK], rz[CHUNK], r2[CHUNK], c1[CHUNK], c2[CHUNK];
        for (long j0 = 0; j0 < nn; j0 += CHUNK) {
            int len = nn - j0 < CHUNK ? (int)(nn - j0) : CHUNK;
            const double *pj = pos + 3 * j0;
            for (int j = 0; j < len; j++) {
                rx[j] = xi - pj[3 * j];
                rz[j] = zi - pj[3 * j + 2];
                r2[j] = rx[j] * rx[j] + rz[j] * rz[j];
            }
#pragma omp simd
            for (int j = 0; j < len; j++)
                rpy_coeffs(&k, RPY_RECIP, r2[j], &c1[j], &c2[j]);
            for (int j = 0; j < len; j++) {
                const double *px = P + (size_t)(2 * (j0 + j)) * ld, *pz = px + ld;
                double a1 = c1[j], a2 = c2[j], ux = rx[j], uz = rz[j];
#pragma omp simd
                for (int c = 0; c < ncol; c++) {
                    double d = a2 * (ux * px[c] + uz * pz[c]);
                    qx[c] += a1 * px[c] + d * ux;
                    qz[c] += a1 * pz[c] + d * uz;
                }
            }
        }
    }
}

/* Q = M P, 3D. */
static void apply_3d(const rpy_k *kk, size_t n, const double *pos, size_t ld, int ncol,
                     const double *restrict P, double *restrict Q)
{
    long nn = (long)n;
#pragma omp parallel for schedule(static) if (n >= BAC_RPY_APPLY_PAR_BLOBS)
    for (long i = 0; i < nn; i++) {
        const rpy_k k = *kk; /* a local of the loop: kept in registers */
        double *restrict qx = Q + (size_t)(3 * i) * ld, *restrict qy = qx + ld,
                         *restrict qz = qy + ld;
        for (int c = 0; c < ncol; c++)
            qx[c] = qy[c] = qz[c] = 0.0;
        const double *ri = pos + 3 * i;
        double rx[CHUNK], ry[CHUNK], rz[CHUNK], r2[CHUNK], c1[CHUNK], c2[CHUNK];
        for (long j0 = 0; j0 < nn; j0 += CHUNK) {
            int len = nn - j0 < CHUNK ? (int)(nn - j0) : CHUNK;
            const double *pj = pos + 3 * j0;
            for (int j = 0; j < len; j++) {
                rx[j] = ri[0] - pj[3 * j];
                ry[j] = ri[1] - pj[3 * j + 1];
                rz[j] = ri[2] - pj[3 * j + 2];
                r2[j] = rx[j] * rx[j] + ry[j] * ry[j] + rz[j] * rz[j];
            }
#pragma omp simd
            for (int j = 0; j < len; j++)
                rpy_coeffs(&k, RPY_RECIP, r2[j], &c1[j], &c2[j]);
            for (int j = 0; j < len; j++) {
                const double *px = P + (size_t)(3 * (j0 + j)) * ld, *py = px + ld,
                             *pz = py + ld;
                double a1 = c1[j], a2 = c2[j], ux = rx[j], uy = ry[j], uz = rz[j];
#pragma omp simd
                for (int c = 0; c < ncol; c++) {
                    double d = a2 * (ux * px[c] + uy * py[c] + uz * pz[c]);
                    qx[c] += a1 * px[c] + d * ux;
                    qy[c] += a1 * py[c] + d * uy;
                    qz[c] += a1 * pz[c] + d * uz;
                }
            }
        }
    }
}

static void rpy_apply(const bac_mobility *self, size_t n, const double *pos, double a,
                      double mu, int ncomp, int ncol, const double *P, double *Q, size_t ld)
{
    (void)self;
    const rpy_k k = rpy_constants(a, mu);
    if (ncomp == 2)
        apply_planar(&k, n, pos, ld, ncol, P, Q);
    else
        apply_3d(&k, n, pos, ld, ncol, P, Q);
}

/* Tracer (radius 0) at distance d from a blob:
 *   d >= a : 1/(8 pi mu d) [ (1 + a^2/(3d^2)) I + (1 - a^2/d^2) dd ]
 *   d <  a : I / (6 pi mu a)
 * summed over blobs without forming the 3x3 block (u += c1 lambda + c2 d
 * (d . lambda)), so the blob loop vectorises. */
static void rpy_velocity(const bac_mobility *self, size_t n, const double *pos,
                         const double *lambda, double a, double mu, const double x[3],
                         double u[3])
{
    (void)self;
    double selfm = 1.0 / (6.0 * PI * mu * a), a2 = a * a;
    double u0 = 0.0, u1 = 0.0, u2 = 0.0;
    for (size_t j = 0; j < n; j++) {
        double d0 = x[0] - pos[3 * j], d1 = x[1] - pos[3 * j + 1], d2 = x[2] - pos[3 * j + 2];
        const double *l = lambda + 3 * j;
        double r2 = d0 * d0 + d1 * d1 + d2 * d2;
        double c1, c2;
        if (r2 < a2) {
            c1 = selfm;
            c2 = 0.0;
        } else {
            double f = 1.0 / (8.0 * PI * mu * sqrt(r2));
            double q = a2 / r2;
            c1 = f * (1.0 + q / 3.0);
            c2 = f * (1.0 - q) / r2;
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

const bac_mobility bac_mobility_rpy = {
    .name = "rpy",
    .help = "Rotne-Prager-Yamakawa, regularised: positive definite for any blobs (the model)",
    .flags = BAC_MOB_TRANSLATION_INVARIANT | BAC_MOB_KEEPS_PLANE_Y0 | BAC_MOB_ALWAYS_SPD |
             BAC_MOB_MATRIX_FREE,
    .pair = rpy_pair,
    .assemble = rpy_assemble,
    .assemble_planar = rpy_assemble_planar,
    .apply = rpy_apply,
    .velocity = rpy_velocity,
};
