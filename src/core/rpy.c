/*
 * rpy.c: RPY blob-blob and blob-point kernels and dense assembly. See rpy.h
 * for the formulas (MODEL.md section 2). The assembly loops write one
 * column block at a time so the inner loop streams through memory. They
 * parallelise over columns with OpenMP only for n >= BAC_RPY_PAR_BLOBS:
 * below that the assembly is under a millisecond, and waking OpenMP threads
 * that then spin while OpenBLAS's own threads factorise cost more than it
 * saved (measured: 11 ms instead of 2 ms a sample at 272 blobs). Called
 * from inside a parallel region (samples in parallel) the loop runs on the
 * calling thread only.
 */
#include "core/rpy.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

#define BAC_RPY_PAR_BLOBS 1024

/* Coefficients c1, c2 so that the block is c1 I + c2 r r^T. */
static void rpy_coeffs(double r2, double a, double mu, double *c1, double *c2)
{
    if (r2 == 0.0) {
        *c1 = 1.0 / (6.0 * PI * mu * a);
        *c2 = 0.0;
        return;
    }
    double r = sqrt(r2);
    if (r > 2.0 * a) {
        double f = 1.0 / (8.0 * PI * mu * r);
        double q = a * a / r2;
        *c1 = f * (1.0 + 2.0 * q / 3.0);
        *c2 = f * (1.0 - 2.0 * q) / r2;
    } else {
        double f = 1.0 / (6.0 * PI * mu * a);
        *c1 = f * (1.0 - 9.0 * r / (32.0 * a));
        *c2 = f * 3.0 / (32.0 * a * r);
    }
}

/* Oseen tensor coefficients between distinct points, self term at r = 0. */
static void stokeslet_coeffs(double r2, double a, double mu, double *c1, double *c2)
{
    if (r2 == 0.0) {
        *c1 = 1.0 / (6.0 * PI * mu * a);
        *c2 = 0.0;
        return;
    }
    double r = sqrt(r2), f = 1.0 / (8.0 * PI * mu * r);
    *c1 = f;
    *c2 = f / r2;
}

typedef void (*coeff_fn)(double, double, double, double *, double *);

void bac_rpy_blob_blob(const double r[3], double a, double mu, double m[9])
{
    double c1, c2;
    rpy_coeffs(r[0] * r[0] + r[1] * r[1] + r[2] * r[2], a, mu, &c1, &c2);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[3 * i + j] = (i == j ? c1 : 0.0) + c2 * r[i] * r[j];
}

void bac_rpy_blob_point(const double d[3], double a, double mu, double m[9])
{
    double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double c1, c2;
    if (d2 < a * a) {
        c1 = 1.0 / (6.0 * PI * mu * a);
        c2 = 0.0;
    } else {
        double dd = sqrt(d2);
        double f = 1.0 / (8.0 * PI * mu * dd);
        double q = a * a / d2;
        c1 = f * (1.0 + q / 3.0);
        c2 = f * (1.0 - q) / d2;
    }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[3 * i + j] = (i == j ? c1 : 0.0) + c2 * d[i] * d[j];
}

static void assemble3(coeff_fn coeffs, size_t n, const double *pos, double a, double mu,
                      double *mat, size_t ld)
{
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_RPY_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const double *rj = pos + 3 * j;
        for (long i = j; i < nn; i++) {
            const double *ri = pos + 3 * i;
            double r[3] = {ri[0] - rj[0], ri[1] - rj[1], ri[2] - rj[2]};
            double c1, c2;
            coeffs(r[0] * r[0] + r[1] * r[1] + r[2] * r[2], a, mu, &c1, &c2);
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

static void assemble2(coeff_fn coeffs, size_t n, const double *pos, double a, double mu,
                      double *mat, size_t ld)
{
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_RPY_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        double xj = pos[3 * j], zj = pos[3 * j + 2];
        double *colx = mat + (size_t)(2 * j) * ld;
        double *colz = colx + ld;
        double c1, c2;
        coeffs(0.0, a, mu, &c1, &c2);
        colx[2 * j] = c1;
        colx[2 * j + 1] = 0.0;
        colz[2 * j + 1] = c1;
        for (long i = j + 1; i < nn; i++) {
            double rx = pos[3 * i] - xj, rz = pos[3 * i + 2] - zj;
            coeffs(rx * rx + rz * rz, a, mu, &c1, &c2);
            double xz = c2 * rx * rz;
            colx[2 * i] = c1 + c2 * rx * rx;
            colx[2 * i + 1] = xz;
            colz[2 * i] = xz;
            colz[2 * i + 1] = c1 + c2 * rz * rz;
        }
    }
}

void bac_rpy_assemble(size_t n, const double *pos, double a, double mu, double *mat,
                      size_t ld)
{
    assemble3(rpy_coeffs, n, pos, a, mu, mat, ld);
}

/* The planar RPY assembly written for the vectoriser: both branches of the
 * kernel computed and selected without a branch, no call in the inner loop
 * (measured 4x faster than assemble2 with its coefficient function). */
static void assemble2_rpy(size_t n, const double *pos, double a, double mu, double *mat,
                          size_t ld)
{
    long nn = (long)n;
    const double self = 1.0 / (6.0 * PI * mu * a), f8 = 1.0 / (8.0 * PI * mu);
    const double two_a = 2.0 * a, a2 = a * a, k9 = 9.0 / (32.0 * a), k3 = 3.0 / (32.0 * a);
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_RPY_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const double xj = pos[3 * j], zj = pos[3 * j + 2];
        double *restrict colx = mat + (size_t)(2 * j) * ld;
        double *restrict colz = colx + ld;
        colx[2 * j] = self;
        colx[2 * j + 1] = 0.0;
        colz[2 * j + 1] = self;
        for (long i = j + 1; i < nn; i++) {
            double rx = pos[3 * i] - xj, rz = pos[3 * i + 2] - zj;
            double r2 = rx * rx + rz * rz;
            double r = sqrt(r2);
            double rs = r2 > 0.0 ? r : 1.0, r2s = r2 > 0.0 ? r2 : 1.0;
            double f = f8 / rs, q = a2 / r2s;
            double c1f = f * (1.0 + 2.0 * q / 3.0), c2f = f * (1.0 - 2.0 * q) / r2s;
            double c1n = self * (1.0 - k9 * r), c2n = r2 > 0.0 ? self * k3 / rs : 0.0;
            int far = r > two_a;
            double c1 = far ? c1f : c1n, c2 = far ? c2f : c2n;
            double xz = c2 * rx * rz;
            colx[2 * i] = c1 + c2 * rx * rx;
            colx[2 * i + 1] = xz;
            colz[2 * i] = xz;
            colz[2 * i + 1] = c1 + c2 * rz * rz;
        }
    }
}

void bac_rpy_assemble_planar(size_t n, const double *pos, double a, double mu, double *mat,
                             size_t ld)
{
    assemble2_rpy(n, pos, a, mu, mat, ld);
}

void bac_mobility_assemble(bac_kernel kernel, int planar, size_t n, const double *pos,
                           double a, double mu, double *mat, size_t ld)
{
    coeff_fn f = kernel == BAC_KERNEL_STOKESLET ? stokeslet_coeffs : rpy_coeffs;
    if (planar && kernel == BAC_KERNEL_RPY)
        assemble2_rpy(n, pos, a, mu, mat, ld);
    else if (planar)
        assemble2(f, n, pos, a, mu, mat, ld);
    else
        assemble3(f, n, pos, a, mu, mat, ld);
}

void bac_rpy_velocity(size_t n, const double *pos, const double *lambda,
                      double a, double mu, const double x[3], double u[3])
{
    u[0] = u[1] = u[2] = 0.0;
    for (size_t j = 0; j < n; j++) {
        double d[3] = {x[0] - pos[3 * j], x[1] - pos[3 * j + 1],
                       x[2] - pos[3 * j + 2]};
        double m[9];
        bac_rpy_blob_point(d, a, mu, m);
        const double *l = lambda + 3 * j;
        for (int p = 0; p < 3; p++)
            u[p] += m[3 * p] * l[0] + m[3 * p + 1] * l[1] + m[3 * p + 2] * l[2];
    }
}
