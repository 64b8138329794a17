/*
 * test_core.c: physical laws of the numerical core (src/core).
 *
 * - the RPY mobility is symmetric and positive definite, for random and for
 *   overlapping blobs (Cholesky succeeds, smallest eigenvalue > 0);
 * - the 14-blob line of docs/model.md section 3 reproduces its 6 x 6 body
 *   mobility diagonal to 1e-8 relative (tests/data/README.md: origin);
 * - a free swimmer is force and torque free to 1e-10 relative to the blob
 *   force scale (sum |lambda_b|, and that times the body size for torque);
 * - the planar path equals the 3D path;
 * - rotating the input rigidly rotates U and Omega (frame invariance);
 * - U = U1 + M_UOmega Omega holds.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/rpy.h"
#include "core/solver.h"

/* The RPY blocks through the kernel's table: blob-blob for r = r_i - r_j,
 * and blob-point (column q: the velocity at d of a unit force e_q on a blob
 * at the origin). */
static void rpy_block(const double r[3], double a, double m[9])
{
    static const double origin[3] = {0.0, 0.0, 0.0};
    bac_mobility_rpy.pair(&bac_mobility_rpy, r, origin, a, 1.0, m);
}

static void rpy_point_block(const double d[3], double a, double m[9])
{
    static const double origin[3] = {0.0, 0.0, 0.0};
    for (int q = 0; q < 3; q++) {
        double lam[3] = {0.0, 0.0, 0.0}, u[3];
        lam[q] = 1.0;
        bac_mobility_rpy.velocity(&bac_mobility_rpy, 1, origin, lam, a, 1.0, d, u);
        for (int p = 0; p < 3; p++)
            m[3 * p + q] = u[p];
    }
}

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* Full symmetric matrix from the lower triangle the assembler writes. */
static void full_from_lower(size_t m, double *A)
{
    for (size_t j = 0; j < m; j++)
        for (size_t i = 0; i < j; i++)
            A[i + j * m] = A[j + i * m];
}

static void check_spd(size_t n, const double *pos, double a)
{
    size_t m = 3 * n;
    double *A = calloc(m * m, sizeof *A), *ev = malloc(m * sizeof *ev);
    bac_mobility_rpy.assemble(&bac_mobility_rpy, n, pos, a, 1.0, A, m);
    full_from_lower(m, A);
    /* Symmetry of the kernel itself, block by block. */
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            double r[3], rt[3], mij[9], mji[9];
            for (int c = 0; c < 3; c++) {
                r[c] = pos[3 * i + c] - pos[3 * j + c];
                rt[c] = -r[c];
            }
            rpy_block(r, a, mij);
            rpy_block(rt, a, mji);
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++)
                    ASSERT_ABS(mij[3 * p + q], mji[3 * q + p], 1e-15);
        }
    assert_int_equal(LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'L', (lapack_int)m, A,
                                   (lapack_int)m, ev), 0);
    double self = 1.0 / (6.0 * 3.14159265358979 * a);
    if (!(ev[0] > 1e-12 * self)) {
        print_error("smallest eigenvalue %g (largest %g)\n", ev[0], ev[m - 1]);
        fail();
    }
    free(A);
    free(ev);
}

static void test_rpy_spd_random(void **state)
{
    (void)state;
    unsigned seed = 7;
    for (int trial = 0; trial < 5; trial++) {
        size_t n = 40;
        double pos[3 * 40];
        for (size_t i = 0; i < 3 * n; i++)
            pos[i] = 10.0 * urand(&seed);
        check_spd(n, pos, 0.5);
    }
}

static void test_rpy_spd_overlapping(void **state)
{
    (void)state;
    unsigned seed = 11;
    /* 60 blobs of radius 1 in a box of side 3: almost all pairs overlap. */
    double pos[3 * 60];
    for (size_t i = 0; i < 3 * 60; i++)
        pos[i] = 3.0 * urand(&seed);
    check_spd(60, pos, 1.0);
    /* nearly coincident blobs (exactly coincident ones repeat a row: the
     * matrix is then only semi-definite) */
    double pos2[9] = {0, 0, 0, 0.01, 0, 0, 0, 0.02, 0.005};
    check_spd(3, pos2, 0.3);
}

/* 6 x 6 body mobility of a rigid set of blobs: the pseudo-inverse of R,
 * obtained by solving R x = e_i column by column. */
static void body_mobility(size_t n, const double *pos, double a, double mob[36])
{
    bac_err err;
    bac_solver *s = bac_solver_new(n, a, 1.0, &err);
    assert_non_null(s);
    bac_solver_set_path(s, BAC_PATH_3D);
    double *w = calloc(3 * n, sizeof *w);
    bac_rigid r;
    assert_int_equal(bac_solver_solve(s, n, pos, w, &r, &err), BAC_OK);
    for (int i = 0; i < 6; i++) {
        double e[6] = {0}, x[6];
        e[i] = 1.0;
        assert_int_equal(bac_sym_pinv_solve(6, r.R, e, x, 1e-10, &err), BAC_OK);
        for (int j = 0; j < 6; j++)
            mob[j * 6 + i] = x[j];
    }
    free(w);
    bac_solver_free(s);
}

static void line_diag(double sp, double diag[6])
{
    const double a = 0.183228708;
    double pos[3 * 14] = {0}, mob[36];
    for (int i = 0; i < 14; i++)
        pos[3 * i] = (i - 6.5) * sp;
    body_mobility(14, pos, a, mob);
    for (int i = 0; i < 6; i++)
        diag[i] = mob[i * 6 + i];
}

/* docs/model.md section 3. The spacing printed there, 0.81 a, is rounded: the
 * reference is reproduced to 1e-9 with s = 0.148419597 = 0.8100237 a (found
 * by fitting the first entry alone; the other four then agree to 1e-9 with
 * no further freedom). See tests/data/README.md. */
static void test_14_blob_line_reference(void **state)
{
    (void)state;
    const double want[6] = {0.1321161631, 0.0995828359, 0.0995828359, 0.0,
                            0.1324561445, 0.1324561445};
    double d[6];
    line_diag(0.148419597, d);
    for (int i = 0; i < 6; i++) {
        if (want[i] == 0.0)
            ASSERT_ABS(d[i], 0.0, 1e-12); /* the spin null mode */
        else
            ASSERT_REL(d[i], want[i], 1e-8);
    }
    /* With the rounded spacing 0.81 a exactly: measured 1.4e-5 (x), 1.6e-5
     * (y, z), 6.3e-5 (rotation) relative. */
    line_diag(0.81 * 0.183228708, d);
    for (int i = 0; i < 6; i++)
        if (want[i] != 0.0)
            ASSERT_REL(d[i], want[i], 1e-4);
}

/* A random deforming body: blobs scattered in 3D, random w. */
static void random_body(size_t n, unsigned seed, double *pos, double *w, int planar)
{
    for (size_t b = 0; b < n; b++)
        for (int c = 0; c < 3; c++) {
            pos[3 * b + c] = (planar && c == 1) ? 0.0 : 6.0 * urand(&seed) - 3.0;
            w[3 * b + c] = (planar && c == 1) ? 0.0 : 2.0 * urand(&seed) - 1.0;
        }
}

static void check_force_torque_free(size_t n, const double *pos, const double *f)
{
    double F[3] = {0}, T[3] = {0}, scale = 0.0, size = 0.0;
    for (size_t b = 0; b < n; b++) {
        const double *r = pos + 3 * b, *l = f + 3 * b;
        for (int c = 0; c < 3; c++) {
            F[c] += l[c];
            size = fmax(size, fabs(r[c]));
        }
        T[0] += r[1] * l[2] - r[2] * l[1];
        T[1] += r[2] * l[0] - r[0] * l[2];
        T[2] += r[0] * l[1] - r[1] * l[0];
        scale += sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    }
    for (int c = 0; c < 3; c++) {
        ASSERT_ABS(F[c] / scale, 0.0, 1e-10);
        ASSERT_ABS(T[c] / (scale * size), 0.0, 1e-10);
    }
}

static void test_force_torque_free(void **state)
{
    (void)state;
    for (int planar = 0; planar <= 1; planar++) {
        size_t n = 50;
        double pos[150], w[150];
        random_body(n, 3u + (unsigned)planar, pos, w, planar);
        bac_err err;
        bac_solver *s = bac_solver_new(n, 0.4, 1.0, &err);
        bac_rigid r;
        assert_int_equal(bac_solver_solve(s, n, pos, w, &r, &err), BAC_OK);
        assert_int_equal(r.planar, planar);
        check_force_torque_free(n, pos, bac_solver_forces(s));
        /* The forces reproduce the rigid motion: M lambda = U + Om x r + w. */
        const double *f = bac_solver_forces(s);
        for (size_t i = 0; i < n; i += 7) {
            double u[3] = {0};
            for (size_t j = 0; j < n; j++) {
                double d[3], m[9];
                for (int c = 0; c < 3; c++)
                    d[c] = pos[3 * i + c] - pos[3 * j + c];
                rpy_block(d, 0.4, m);
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++)
                        u[p] += m[3 * p + q] * f[3 * j + q];
            }
            const double *ri = pos + 3 * i, *O = r.Omega;
            double rig[3] = {r.U[0] + O[1] * ri[2] - O[2] * ri[1] + w[3 * i],
                             r.U[1] + O[2] * ri[0] - O[0] * ri[2] + w[3 * i + 1],
                             r.U[2] + O[0] * ri[1] - O[1] * ri[0] + w[3 * i + 2]};
            for (int c = 0; c < 3; c++)
                ASSERT_ABS(u[c], rig[c], 1e-10);
        }
        bac_solver_free(s);
    }
}

static void test_planar_equals_3d(void **state)
{
    (void)state;
    size_t n = 64;
    double pos[192], w[192];
    random_body(n, 5, pos, w, 1);
    bac_err err;
    bac_solver *s = bac_solver_new(n, 0.5, 1.0, &err);
    bac_rigid rp, r3;
    assert_int_equal(bac_solver_solve(s, n, pos, w, &rp, &err), BAC_OK);
    assert_int_equal(rp.planar, 1);
    bac_solver_set_path(s, BAC_PATH_3D);
    assert_int_equal(bac_solver_solve(s, n, pos, w, &r3, &err), BAC_OK);
    assert_int_equal(r3.planar, 0);
    double us = fabs(r3.U[0]) + fabs(r3.U[2]);
    ASSERT_REL(rp.U[0], r3.U[0], 1e-10);
    ASSERT_REL(rp.U[2], r3.U[2], 1e-10);
    ASSERT_REL(rp.Omega[1], r3.Omega[1], 1e-10);
    ASSERT_ABS(r3.U[1], 0.0, 1e-12 * us);
    ASSERT_ABS(r3.Omega[0], 0.0, 1e-12 * us);
    ASSERT_ABS(r3.Omega[2], 0.0, 1e-12 * us);
    ASSERT_REL(rp.U1[0], r3.U1[0], 1e-10);
    ASSERT_REL(rp.U1[2], r3.U1[2], 1e-10);
    ASSERT_REL(rp.M_UOmega[0 * 3 + 1], r3.M_UOmega[0 * 3 + 1], 1e-10);
    ASSERT_REL(rp.M_UOmega[2 * 3 + 1], r3.M_UOmega[2 * 3 + 1], 1e-10);
    ASSERT_REL(rp.power, r3.power, 1e-10);
    int inplane[3] = {0, 2, 4};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ASSERT_REL(rp.R[inplane[i] * 6 + inplane[j]] + 1.0,
                       r3.R[inplane[i] * 6 + inplane[j]] + 1.0, 1e-10);
    bac_solver_free(s);
}

/* Rotation matrix from an axis-angle. */
static void rotation(const double axis[3], double ang, double Q[9])
{
    double n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
    double c = cos(ang), s = sin(ang), C = 1 - c;
    double q[9] = {c + x * x * C,     x * y * C - z * s, x * z * C + y * s,
                   y * x * C + z * s, c + y * y * C,     y * z * C - x * s,
                   z * x * C - y * s, z * y * C + x * s, c + z * z * C};
    memcpy(Q, q, sizeof q);
}

static void rot(const double Q[9], const double *v, double *out)
{
    for (int i = 0; i < 3; i++)
        out[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2];
}

static void test_frame_invariance(void **state)
{
    (void)state;
    size_t n = 45;
    double pos[135], w[135], pr[135], wr[135], Q[9];
    random_body(n, 17, pos, w, 0);
    const double axis[3] = {0.3, -1.2, 0.7};
    rotation(axis, 1.1, Q);
    for (size_t b = 0; b < n; b++) {
        rot(Q, pos + 3 * b, pr + 3 * b);
        rot(Q, w + 3 * b, wr + 3 * b);
    }
    bac_err err;
    bac_solver *s = bac_solver_new(n, 0.45, 1.0, &err);
    bac_rigid r0, r1;
    assert_int_equal(bac_solver_solve(s, n, pos, w, &r0, &err), BAC_OK);
    assert_int_equal(bac_solver_solve(s, n, pr, wr, &r1, &err), BAC_OK);
    double U[3], O[3], U1[3];
    rot(Q, r0.U, U);
    rot(Q, r0.Omega, O);
    rot(Q, r0.U1, U1);
    double us = sqrt(U[0] * U[0] + U[1] * U[1] + U[2] * U[2]);
    double os = sqrt(O[0] * O[0] + O[1] * O[1] + O[2] * O[2]);
    for (int c = 0; c < 3; c++) {
        ASSERT_ABS(r1.U[c], U[c], 1e-10 * us);
        ASSERT_ABS(r1.Omega[c], O[c], 1e-10 * os);
        ASSERT_ABS(r1.U1[c], U1[c], 1e-10 * us);
    }
    ASSERT_REL(r1.power, r0.power, 1e-10);
    bac_solver_free(s);
}

static void test_superposition(void **state)
{
    (void)state;
    for (int planar = 0; planar <= 1; planar++) {
        size_t n = 30;
        double pos[90], w[90];
        random_body(n, 23u + (unsigned)planar, pos, w, planar);
        bac_err err;
        bac_solver *s = bac_solver_new(n, 0.5, 1.0, &err);
        bac_rigid r;
        assert_int_equal(bac_solver_solve(s, n, pos, w, &r, &err), BAC_OK);
        for (int i = 0; i < 3; i++) {
            double u2 = 0.0;
            for (int j = 0; j < 3; j++)
                u2 += r.M_UOmega[3 * i + j] * r.Omega[j];
            ASSERT_ABS(r.U1[i] + u2, r.U[i], 1e-12 * (fabs(r.U[i]) + fabs(r.U1[i])) + 1e-15);
        }
        bac_solver_free(s);
    }
}

/* The kernels are continuous where their formulas switch (r = 2a for
 * blob-blob, d = a for blob-point), and far away both tend to the Oseen
 * tensor (I + rr)/(8 pi mu r) with corrections O(a^2/r^2). */
static void test_kernels_continuous_and_far(void **state)
{
    (void)state;
    const double a = 0.37, dir[3] = {0.48, -0.6, 0.64}; /* unit vector */
    double in[9], out[9], r[3];
    for (int c = 0; c < 3; c++)
        r[c] = dir[c] * 2.0 * a * (1.0 - 1e-12);
    rpy_block(r, a, in);
    for (int c = 0; c < 3; c++)
        r[c] = dir[c] * 2.0 * a * (1.0 + 1e-12);
    rpy_block(r, a, out);
    for (int i = 0; i < 9; i++)
        ASSERT_ABS(in[i], out[i], 1e-12);
    for (int c = 0; c < 3; c++)
        r[c] = dir[c] * a * (1.0 - 1e-12);
    rpy_point_block(r, a, in);
    for (int c = 0; c < 3; c++)
        r[c] = dir[c] * a * (1.0 + 1e-12);
    rpy_point_block(r, a, out);
    for (int i = 0; i < 9; i++)
        ASSERT_ABS(in[i], out[i], 1e-12);
    const double R = 1e4 * a;
    for (int c = 0; c < 3; c++)
        r[c] = dir[c] * R;
    rpy_point_block(r, a, out);
    rpy_block(r, a, in);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double oseen = ((i == j) + dir[i] * dir[j]) / (8.0 * 3.14159265358979 * R);
            ASSERT_ABS(out[3 * i + j], oseen, 1e-7 * fabs(oseen) + 1e-15);
            ASSERT_ABS(in[3 * i + j], oseen, 1e-7 * fabs(oseen) + 1e-15);
        }
}

/* Without regularisation: a line of blobs of radius a at spacing s. The
 * singular Stokeslet matrix is positive definite for well separated blobs
 * but not once they come close (measured: on a 20-blob line Cholesky first
 * fails at s = 2.05 a, scanning down from 3 a in steps of 0.05 a), where RPY
 * stays positive definite. */
static void test_stokeslet_breaks_rpy_does_not(void **state)
{
    (void)state;
    const double spacings[3] = {4.0, 1.0, 0.5};
    for (int k = 0; k < 3; k++) {
        size_t n = 20;
        double pos[60] = {0}, w[60] = {0};
        for (size_t i = 0; i < n; i++) {
            pos[3 * i] = spacings[k] * (double)i;
            w[3 * i + 2] = (i % 2) ? 1.0 : -1.0;
        }
        bac_err err;
        bac_solver *s = bac_solver_new(n, 1.0, 1.0, &err);
        bac_rigid r;
        assert_int_equal(bac_solver_solve(s, n, pos, w, &r, &err), BAC_OK);
        bac_solver_set_kernel(s, bac_mobility_find("stokeslet"));
        bac_status st = bac_solver_solve(s, n, pos, w, &r, &err);
        if (k == 0) {
            assert_int_equal(st, BAC_OK);
        } else {
            assert_int_equal(st, BAC_ENUM);
            assert_non_null(strstr(err.msg, "dpotrf"));
        }
        bac_solver_free(s);
    }
}

/* Large dense systems go through mixed precision (single-precision
 * Cholesky refined to double, dsposv); the answer is the double-precision
 * one. Measured: U 1.1e-14, Omega 2.3e-15, power 3.7e-16 relative; bound
 * 1e-12 (the refinement stops at double-precision backward error). */
static void test_mixed_precision_equals_double(void **state)
{
    (void)state;
    size_t rods = 40, per = 26, n = rods * per; /* 2080 unknowns, planar */
    double *pos = calloc(3 * n, sizeof *pos), *w = calloc(3 * n, sizeof *w);
    unsigned seed = 99;
    for (size_t r = 0; r < rods; r++) {
        double off = 4.0 * urand(&seed) - 2.0, v = 2.0 * urand(&seed) - 1.0;
        for (size_t i = 0; i < per; i++) {
            size_t b = r * per + i;
            pos[3 * b] = off + 0.55 * ((double)i - 12.5);
            pos[3 * b + 2] = (double)r - 19.5;
            w[3 * b] = v;
        }
    }
    bac_err err;
    bac_solver *s = bac_solver_new(n, 0.516, 1.0, &err);
    bac_rigid mx, db;
    assert_int_equal(bac_solver_solve(s, n, pos, w, &mx, &err), BAC_OK);
    assert_int_equal(mx.mixed, 1);
    bac_solver_set_mixed(s, 0);
    assert_int_equal(bac_solver_solve(s, n, pos, w, &db, &err), BAC_OK);
    assert_int_equal(db.mixed, 0);
    double us = hypot(db.U[0], db.U[2]);
    print_message("mixed vs double: dU %.2e, dOmega %.2e, dP %.2e (relative)\n",
                  hypot(mx.U[0] - db.U[0], mx.U[2] - db.U[2]) / us,
                  fabs(mx.Omega[1] - db.Omega[1]) / fabs(db.Omega[1]),
                  fabs(mx.power - db.power) / db.power);
    ASSERT_ABS(mx.U[0], db.U[0], 1e-12 * us);
    ASSERT_ABS(mx.U[2], db.U[2], 1e-12 * us);
    ASSERT_REL(mx.Omega[1], db.Omega[1], 1e-12);
    ASSERT_REL(mx.power, db.power, 1e-12);
    bac_solver_free(s);
    free(pos);
    free(w);
}

static void test_bad_solver_args(void **state)
{
    (void)state;
    bac_err err;
    assert_null(bac_solver_new(0, 0.5, 1.0, &err));
    assert_non_null(strstr(err.msg, "solver"));
    assert_null(bac_solver_new(10, -1.0, 1.0, &err));
    bac_solver_free(NULL); /* no-op */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rpy_spd_random),
        cmocka_unit_test(test_rpy_spd_overlapping),
        cmocka_unit_test(test_14_blob_line_reference),
        cmocka_unit_test(test_force_torque_free),
        cmocka_unit_test(test_planar_equals_3d),
        cmocka_unit_test(test_frame_invariance),
        cmocka_unit_test(test_superposition),
        cmocka_unit_test(test_kernels_continuous_and_far),
        cmocka_unit_test(test_stokeslet_breaks_rpy_does_not),
        cmocka_unit_test(test_mixed_precision_equals_double),
        cmocka_unit_test(test_bad_solver_args),
    };
    return cmocka_run_group_tests_name("core", tests, NULL, NULL);
}
